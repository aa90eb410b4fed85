#include "CenterlineExtraction.h"

#include "ArcLengthLevels.h"
#include "Errors.h"
#include "IsobarLevels.h"
#include "MarchingTetrahedra.h"
#include "PressureSampleTetrahedralization.h"
#include "TreeBuilding.h"

#include <algorithm>
#include <iterator>
#include <cmath>
#include <limits>
#include <cmath>
#include <string>

namespace fc {

void ValidateCenterlineParameters(const CenterlineParameters& p)
{
  if (p.NumberOfLevels != 0 && (p.NumberOfLevels < 2 || p.NumberOfLevels > 100000))
  {
    throw InputError("centerline: the number of pressure levels must be 0 (automatic) or in [2, 100000], got " +
      std::to_string(p.NumberOfLevels));
  }
  if (!(std::isfinite(p.ArcLengthStepFactor) && p.ArcLengthStepFactor > 0 && p.ArcLengthStepFactor <= 10))
  {
    throw InputError("centerline: the arc-length step factor must be in (0, 10] radii, got " +
      std::to_string(p.ArcLengthStepFactor));
  }
  if (!(p.MinimumTetrahedronQuality >= 0 && p.MinimumTetrahedronQuality < 1))
  {
    throw InputError("centerline: the minimum tetrahedron quality q' must be in [0, 1), got " +
      std::to_string(p.MinimumTetrahedronQuality));
  }
  ValidateTreeParameters(p.Tree);
  SampleCatmullRom({ Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones() }, p.Spline); // throws on bad sampling
}

CenterlineResult TreeToCenterline(const CenterlineTree& tree, const BoundaryList& boundaries,
  const SplineParameters& parameters)
{
  CenterlineResult result;
  result.Boundaries = boundaries;
  const std::vector<TreeBranch> branches = SplitIntoBranches(tree);
  for (size_t b = 0; b < branches.size(); ++b)
  {
    const TreeBranch& branch = branches[b];
    // Coincident consecutive nodes carry nothing and break the knot spacing.
    std::vector<Eigen::Vector3d> points;
    std::vector<double> pressure, radius;
    for (int n : branch.Nodes)
    {
      const CenterlineTreeNode& node = tree.Nodes[n];
      if (!points.empty() && (node.Position - points.back()).norm() <= 1e-9 * (1 + node.Position.norm()))
      {
        continue;
      }
      points.push_back(node.Position);
      pressure.push_back(node.Pressure);
      radius.push_back(node.Radius);
    }
    CenterlineBranch out;
    out.Id = static_cast<int>(b);
    out.ParentId = branch.Parent;
    out.ChildIds = branch.Children;
    out.EndBoundaryId = branch.EndBoundaryId >= FirstOutletId ? branch.EndBoundaryId : -1;
    double abscissa = branch.Parent >= 0 && !result.Branches[branch.Parent].Abscissa.empty()
      ? result.Branches[branch.Parent].Abscissa.back() : 0.0;
    for (const SplineSample& sample : SampleCatmullRom(points, parameters))
    {
      const int i = sample.Segment;
      const int j = std::min(i + 1, static_cast<int>(points.size()) - 1);
      if (!out.Points.empty())
      {
        abscissa += (sample.Point - out.Points.back()).norm();
      }
      out.Points.push_back(sample.Point);
      out.Pressure.push_back(pressure[i] + sample.T * (pressure[j] - pressure[i]));
      out.EquivalentRadius.push_back(radius[i] + sample.T * (radius[j] - radius[i]));
      out.Abscissa.push_back(abscissa);
    }
    result.Branches.push_back(std::move(out));
  }
  return result;
}

namespace {

CenterlineTree TreeForLevels(const TetMesh& mesh, const std::vector<double>& pressure, const std::vector<double>& levels,
  const std::vector<double>& highest, const std::vector<double>& mean, const CenterlineParameters& parameters,
  const Progress& progress, IsobarSet& isobars)
{
  // The mesh's faces, found by the first pass, serve the next ones.
  // The isobars are replaced only once a tree is built from them: a pass
  // that reaches no outlet leaves the last good pass's tree and isobars.
  IsobarSet cut = ExtractIsobars(mesh, pressure, levels, progress, isobars.MeshFaces);
  CenterlineTree tree = BuildCenterlineTree(cut, mesh.Boundaries, highest, mean, parameters.Tree, &mesh, &pressure);
  isobars = std::move(cut);
  return tree;
}

// Two ascending level lists as one, levels closer than `gap` to the one
// before them dropped.
std::vector<double> MergeLevels(const std::vector<double>& a, const std::vector<double>& b, double gap)
{
  std::vector<double> merged, levels;
  std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(merged));
  for (double level : merged)
  {
    if (levels.empty() || level > levels.back() + gap)
    {
      levels.push_back(level);
    }
  }
  return levels;
}

} // namespace

CenterlineResult ExtractCenterline(const TetMesh& lumen, const std::vector<double>& pressure,
  const CenterlineParameters& parameters, const Progress& progress)
{
  return ExtractCenterlineDetails(lumen, pressure, parameters, progress).Centerline;
}

CenterlineExtractionDetails ExtractCenterlineDetails(const TetMesh& lumen, const std::vector<double>& pressure,
  const CenterlineParameters& parameters, const Progress& progress)
{
  CenterlineExtractionDetails details;
  ValidateCenterlineParameters(parameters);
  if (static_cast<int>(pressure.size()) != lumen.NumberOfPoints())
  {
    throw InputError("centerline: the pressure array has " + std::to_string(pressure.size()) +
      " values but the mesh has " + std::to_string(lumen.NumberOfPoints()) + " points");
  }
  if (lumen.NumberOfTetrahedra() == 0)
  {
    throw InputError("centerline: the lumen mesh has no tetrahedra");
  }
  progress.Report("Extracting isobars", 0.0);
  TetMesh retetrahedralized;
  if (parameters.RetetrahedralizeSamples)
  {
    retetrahedralized = RetetrahedralizePressureSamples(lumen, parameters.MinimumTetrahedronQuality, progress);
    retetrahedralized.Faces = lumen.Faces;
    retetrahedralized.FaceBoundaryIds = lumen.FaceBoundaryIds;
  }
  const TetMesh& mesh = parameters.RetetrahedralizeSamples ? retetrahedralized : lumen;

  std::vector<double> highest, mean;
  BoundaryPressures(lumen, pressure, highest, mean);
  // Levels span the inlet's mean pressure down to the lowest outlet mean, not
  // the extremes of the field: a plug inflow meeting the no-slip wall makes the
  // pressure singular on the inlet rim, and levels placed in that spike would
  // cut small rings around the rim instead of cross-sections (the paper too
  // drops Pmax and Pmin "due to too little data").
  const auto range = std::minmax_element(pressure.begin(), pressure.end());
  double pmin = *range.first, pmax = *range.second;
  if (!mean.empty() && std::isfinite(mean[0]))
  {
    pmax = std::min(pmax, mean[0]);
    double lowestOutlet = std::numeric_limits<double>::infinity();
    for (size_t k = 1; k < mean.size(); ++k)
    {
      if (std::isfinite(mean[k]))
      {
        lowestOutlet = std::min(lowestOutlet, mean[k]);
      }
    }
    if (std::isfinite(lowestOutlet) && lowestOutlet < pmax)
    {
      pmin = std::max(pmin, lowestOutlet);
    }
  }

  const int n = parameters.NumberOfLevels > 0 ? parameters.NumberOfLevels : DefaultNumberOfLevels(lumen);
  CenterlineTree& tree = details.Tree;
  const std::vector<double> uniform = UniformPressureLevels(pmin, pmax, n);
  if (parameters.Placement == LevelPlacement::Uniform)
  {
    tree = TreeForLevels(mesh, pressure, uniform, highest, mean, parameters, progress, details.Isobars);
  }
  else
  {
    // The measuring pass must reach every outlet. Levels even in pressure
    // crowd into a stenosis and can leave the wide vessel beside it with gaps
    // wider than R' (the CLI's 70 % stenosis phantom on its own caps): then
    // levels even in lumen volume join them. Only then: on the noisy Y they
    // would move the centerline from 2.2 to 3.0 % of R (measured).
    try
    {
      tree = TreeForLevels(mesh, pressure, uniform, highest, mean, parameters, progress, details.Isobars);
    }
    catch (const ComputeError&)
    {
      const std::vector<double> byVolume = EqualVolumePressureLevels(lumen, pressure, pmin, pmax, n);
      const std::vector<double> levels = MergeLevels(uniform, byVolume, 1e-9 * (pmax - pmin));
      tree = TreeForLevels(mesh, pressure, levels, highest, mean, parameters, progress, details.Isobars);
    }
  }
  if (parameters.Placement == LevelPlacement::ArcLength)
  {
    progress.Report("Extracting isobars", 0.5, "arc-length levels");
    const std::vector<double> levels = ArcLengthPressureLevels(tree, parameters.ArcLengthStepFactor, pmin, pmax);
    if (levels.size() >= 2)
    {
      // The measuring pass reached every outlet. Should the arc-length levels
      // leave a gap wider than R' somewhere (a coarse mesh in a wide trunk
      // left an outlet 7 mm past the last linked center), the first pass's
      // levels join them; failing that, the first pass's tree and isobars
      // stand (TreeForLevels leaves them as they were).
      try
      {
        tree = TreeForLevels(mesh, pressure, levels, highest, mean, parameters, progress, details.Isobars);
      }
      catch (const ComputeError&)
      {
        const std::vector<double> merged = MergeLevels(levels, details.Isobars.Levels, 1e-9 * (pmax - pmin));
        progress.Report("Extracting isobars", 0.7, "arc-length levels left an outlet unreached; adding the first pass's levels");
        try
        {
          tree = TreeForLevels(mesh, pressure, merged, highest, mean, parameters, progress, details.Isobars);
        }
        catch (const ComputeError&)
        {
          progress.Report("Extracting isobars", 0.8, "the first pass's levels only");
        }
      }
    }
  }
  progress.Report("Fitting splines", 0.9);
  details.Centerline = TreeToCenterline(tree, lumen.Boundaries, parameters.Spline);
  progress.Report("Fitting splines", 1.0);
  return details;
}

} // namespace fc
