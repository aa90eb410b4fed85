// The centerline tree on a Y (paper 3.4-3.5): one bifurcation, three branches,
// two paths; pruning, cap connection, thinning, both link rules, errors.
#include "CenterlineExtraction.h"
#include "Errors.h"
#include "IsobarLevels.h"
#include "MarchingTetrahedra.h"
#include "TestingMacros.h"
#include "TreeBuilding.h"
#include "Isobars/SyntheticVesselMesh.h"

#include <algorithm>

namespace {

int CountBifurcations(const fc::CenterlineTree& tree)
{
  int n = 0;
  for (const auto& node : tree.Nodes) n += node.Children.size() >= 2;
  return n;
}

int CheckY(const fctest::SyntheticVessel& y, const fc::CenterlineParameters& parameters, const char* label)
{
  const fc::CenterlineResult result = fc::ExtractCenterline(y.Mesh, y.Pressure, parameters);
  // Near the bifurcation the isobars span both branches, so their centers
  // sit in the crotch, off every axis segment: measured apart.
  const Eigen::Vector3d junction = y.Junction;
  double mean = 0, max = 0, maxNearJunction = 0;
  int points = 0;
  for (const auto& branch : result.Branches)
    for (const auto& p : branch.Points)
    {
      const double e = y.AxisDistance(p);
      mean += e;
      ++points;
      if ((p - junction).norm() > 2 * y.Radius) max = std::max(max, e);
      else maxNearJunction = std::max(maxNearJunction, e);
    }
  std::printf("%s: %zu branches, error mean %.2f %% R, max %.2f %% R (%.2f %% R within 2 R of the junction)\n", label,
    result.Branches.size(), 100 * mean / points / y.Radius, 100 * max / y.Radius, 100 * maxNearJunction / y.Radius);
  FC_CHECK(result.Branches.size() == 3);
  FC_CHECK(result.Branches[0].ParentId == -1 && result.Branches[0].ChildIds.size() == 2);
  for (int child : result.Branches[0].ChildIds)
  {
    const fc::CenterlineBranch& b = result.Branches[child];
    FC_CHECK(b.ParentId == 0);
    FC_CHECK((b.Points.front() - result.Branches[0].Points.back()).norm() < 1e-9);
    FC_CHECK_NEAR(b.Abscissa.front(), result.Branches[0].Abscissa.back(), 1e-9);
    FC_CHECK(b.Points.size() == b.Pressure.size() && b.Points.size() == b.EquivalentRadius.size() &&
      b.Points.size() == b.Abscissa.size() && b.Radius.empty());
  }
  FC_CHECK(result.PathToOutlet(fc::FirstOutletId).size() == 2);
  FC_CHECK(result.PathToOutlet(fc::FirstOutletId + 1).size() == 2);
  FC_CHECK((result.PathPoints(fc::FirstOutletId).back() - y.Mesh.Boundaries[1].Center).norm() < 1e-9);
  FC_CHECK((result.PathPoints(fc::FirstOutletId + 1).back() - y.Mesh.Boundaries[2].Center).norm() < 1e-9);
  FC_CHECK((result.Branches[0].Points.front() - y.Mesh.Boundaries[0].Center).norm() < 1e-9);
  // Pressure falls downstream along each path.
  for (const auto& branch : result.Branches)
    FC_CHECK(branch.Pressure.front() >= branch.Pressure.back());
  FC_CHECK(mean / points < 0.1 * y.Radius);
  FC_CHECK(max < 0.2 * y.Radius);
  FC_CHECK(maxNearJunction < 1.0 * y.Radius);
  return EXIT_SUCCESS;
}

} // namespace

int TestCenterlineTree()
{
  const fctest::SyntheticVessel y = fctest::VoxelY(2.0, 12.0, 12.0, 35.0, 0.4);
  std::printf("Y mesh: %d points, %d tets, %zu faces\n", y.Mesh.NumberOfPoints(), y.Mesh.NumberOfTetrahedra(), y.Mesh.Faces.size());
  FC_CHECK(y.Mesh.BoundaryArea(fc::InletId) > 0 && y.Mesh.BoundaryArea(fc::FirstOutletId) > 0 &&
    y.Mesh.BoundaryArea(fc::FirstOutletId + 1) > 0);

  fc::CenterlineParameters parameters;
  if (CheckY(y, parameters, "Y, defaults (arc-length levels)") != EXIT_SUCCESS) return EXIT_FAILURE;
  parameters.Tree.Link = fc::TreeLinkRule::Connectivity;
  if (CheckY(y, parameters, "Y, connectivity link") != EXIT_SUCCESS) return EXIT_FAILURE;
  parameters = fc::CenterlineParameters();
  parameters.Placement = fc::LevelPlacement::Uniform;
  if (CheckY(y, parameters, "Y, uniform levels (paper)") != EXIT_SUCCESS) return EXIT_FAILURE;
  fctest::SyntheticVessel noisy = y;
  fctest::AddPressureNoise(noisy, 0.1 * y.Radius);
  if (CheckY(noisy, fc::CenterlineParameters(), "Y, noise +-0.1 R") != EXIT_SUCCESS) return EXIT_FAILURE;
  parameters = fc::CenterlineParameters();
  parameters.Tree.Link = fc::TreeLinkRule::Connectivity;
  if (CheckY(noisy, parameters, "Y, noise +-0.1 R, connectivity link") != EXIT_SUCCESS) return EXIT_FAILURE;

  // Step by step: the raw tree has one bifurcation; pruning keeps both outlets.
  const std::vector<double> levels = fc::UniformPressureLevels(
    *std::min_element(y.Pressure.begin(), y.Pressure.end()), 0, 40);
  const fc::IsobarSet isobars = fc::ExtractIsobars(y.Mesh, y.Pressure, levels);
  fc::TreeParameters treeParameters;
  fc::CenterlineTree tree = fc::BuildIsobarTree(isobars, y.Mesh.Boundaries, treeParameters);
  FC_CHECK(tree.Root >= 0);
  FC_CHECK(CountBifurcations(tree) == 1);
  std::vector<double> highest, mean;
  fc::BoundaryPressures(y.Mesh, y.Pressure, highest, mean);
  FC_CHECK_NEAR(mean[0], 0, 1e-9);
  fc::PruneToOutlets(tree, isobars, y.Mesh.Boundaries, highest, treeParameters);
  const size_t beforeCaps = tree.Nodes.size();
  fc::ConnectToCaps(tree, y.Mesh.Boundaries, mean);
  FC_CHECK(tree.Nodes.size() == beforeCaps + 3);
  const size_t beforeThinning = tree.Nodes.size();
  fc::ThinTree(tree, treeParameters);
  FC_CHECK(tree.Nodes.size() <= beforeThinning);
  FC_CHECK(CountBifurcations(tree) == 1);
  FC_CHECK(tree.Nodes[tree.Root].BoundaryId == fc::InletId);
  const std::vector<fc::TreeBranch> branches = fc::SplitIntoBranches(tree);
  FC_CHECK(branches.size() == 3);
  FC_CHECK(branches[1].Nodes.front() == branches[0].Nodes.back() && branches[2].Nodes.front() == branches[0].Nodes.back());

  // Thinning with a large Thres2 keeps the root, the branch point and the leaves.
  fc::TreeParameters coarse = treeParameters;
  coarse.ThinningDistanceFactor = 5;
  fc::ThinTree(tree, coarse);
  FC_CHECK(CountBifurcations(tree) == 1);
  FC_CHECK(fc::SplitIntoBranches(tree).size() == 3);
  for (const auto& branch : fc::SplitIntoBranches(tree)) FC_CHECK(branch.Nodes.size() >= 2);

  // A spurious side branch (a piece glued on beside the trunk) is pruned.
  fc::IsobarSet spurious = isobars;
  fc::IsobarPiece extra = spurious.Pieces.back();
  extra.AreaCentroid += Eigen::Vector3d(0, 2.5, -4);
  extra.Level = static_cast<int>(levels.size()) - 8;
  extra.Pressure = levels[extra.Level];
  spurious.Pieces.push_back(extra);
  fc::CenterlineTree pruned = fc::BuildCenterlineTree(spurious, y.Mesh.Boundaries, highest, mean, treeParameters);
  FC_CHECK(fc::SplitIntoBranches(pruned).size() == 3);

  // Beside a cap cut obliquely the isobars that meet the cap are dropped
  // (IsobarPiece::CrossSection), and on a rough wall small patches in the
  // corner between cap and wall remain: simulated on outlet 1, whose last 1.5
  // cap radii of pieces are replaced by patches 0.15 cap radii wide,
  // 0.7 R toward the wall. They are no cross-sections (CapPocketRadiusFactor):
  // the path runs straight to the cap centre; kept, the path follows them.
  {
    const fc::Boundary& outlet = y.Mesh.Boundaries[1];
    fc::IsobarSet pockets = isobars;
    const Eigen::Vector3d aside = (outlet.Normal.unitOrthogonal()).normalized();
    std::vector<fc::IsobarPiece> added;
    for (fc::IsobarPiece& piece : pockets.Pieces)
    {
      if ((piece.ProjectedCentroid - outlet.Center).norm() >= 1.5 * outlet.Radius || piece.Level == 0) continue;
      piece.CrossSection = false;
      fc::IsobarPiece patch = piece;
      patch.CrossSection = true;
      patch.EquivalentRadius = 0.15 * outlet.Radius;
      patch.Area = M_PI * patch.EquivalentRadius * patch.EquivalentRadius;
      patch.CellSize = 0.1 * patch.EquivalentRadius;
      patch.AreaCentroid = patch.ProjectedCentroid = patch.MeanTriangleCenter =
        piece.ProjectedCentroid + 0.7 * y.Radius * aside;
      added.push_back(patch);
    }
    FC_CHECK(added.size() >= 2);
    pockets.Pieces.insert(pockets.Pieces.end(), added.begin(), added.end());
    auto farthest = [&](const fc::TreeParameters& p) {
      const fc::CenterlineTree t = fc::BuildCenterlineTree(pockets, y.Mesh.Boundaries, highest, mean, p);
      double worst = 0;
      for (const fc::CenterlineTreeNode& node : t.Nodes)
      {
        if ((node.Position - outlet.Center).norm() < 2 * outlet.Radius) worst = std::max(worst, y.AxisDistance(node.Position));
      }
      return worst;
    };
    fc::TreeParameters keep = treeParameters;
    keep.CapPocketRadiusFactor = 0;
    const double dropped = farthest(treeParameters), kept = farthest(keep);
    std::printf("patches beside an outlet cap: nodes within 2 cap radii %.3f R off the axis (%.3f R when kept)\n",
      dropped / y.Radius, kept / y.Radius);
    FC_CHECK(dropped < 0.1 * y.Radius);
    FC_CHECK(kept > 0.5 * y.Radius);
  }

  // Errors: an outlet no branch reaches, named with its position.
  fc::TetMesh moved = y.Mesh;
  moved.Boundaries[2].Center = Eigen::Vector3d(40, 0, 0);
  bool named = false;
  try
  {
    fc::ExtractCenterline(moved, y.Pressure, fc::CenterlineParameters());
  }
  catch (const fc::ComputeError& e)
  {
    std::printf("expected error: %s\n", e.what());
    named = std::string(e.what()).find("outlet 2 at (40.00, 0.00, 0.00)") != std::string::npos;
  }
  FC_CHECK(named);
  // Parameters out of range.
  fc::CenterlineParameters bad;
  bad.Tree.LinkRadiusFactor = 0;
  FC_CHECK_THROWS(fc::ExtractCenterline(y.Mesh, y.Pressure, bad), fc::InputError);
  bad = fc::CenterlineParameters();
  bad.Tree.ThinningAngleDegrees = 200;
  FC_CHECK_THROWS(fc::ExtractCenterline(y.Mesh, y.Pressure, bad), fc::InputError);
  bad = fc::CenterlineParameters();
  bad.Tree.CapPocketRadiusFactor = 1.5;
  FC_CHECK_THROWS(fc::ExtractCenterline(y.Mesh, y.Pressure, bad), fc::InputError);
  bad = fc::CenterlineParameters();
  bad.NumberOfLevels = 1;
  FC_CHECK_THROWS(fc::ExtractCenterline(y.Mesh, y.Pressure, bad), fc::InputError);
  bad = fc::CenterlineParameters();
  bad.Spline.Samples = 0;
  FC_CHECK_THROWS(fc::ExtractCenterline(y.Mesh, y.Pressure, bad), fc::InputError);
  FC_CHECK_THROWS(fc::ExtractCenterline(y.Mesh, std::vector<double>(3, 0.0), fc::CenterlineParameters()), fc::InputError);
  FC_CHECK_THROWS(fc::ExtractCenterline(y.Mesh, std::vector<double>(y.Pressure.size(), 1.0), fc::CenterlineParameters()), fc::InputError);
  return EXIT_SUCCESS;
}

int main()
{
  return fctest::RunReportingExceptions(TestCenterlineTree);
}
