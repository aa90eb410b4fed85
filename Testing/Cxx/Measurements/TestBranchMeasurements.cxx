// Per-branch and per-bifurcation measurements on centerlines of known shape.
#include "CenterlineMeasurements.h"
#include "Measurements/SyntheticCenterlines.h"
#include "TestingMacros.h"

int main()
{
  // Straight tube: tortuosity 0, no curvature, radii as given.
  {
    const fc::CenterlineResult tube = fctest::StraightTube(40.0, 3.0);
    const fc::BranchMeasurements m = fc::MeasureBranch(tube, 0);
    FC_CHECK_NEAR(m.Length, 40.0, 1e-9);
    FC_CHECK_NEAR(m.ChordLength, 40.0, 1e-9);
    FC_CHECK_NEAR(m.Tortuosity, 0.0, 1e-12);
    FC_CHECK_NEAR(m.MeanCurvature, 0.0, 1e-9);
    FC_CHECK_NEAR(m.MaxCurvature, 0.0, 1e-9);
    FC_CHECK_NEAR(m.MeanTorsion, 0.0, 1e-12);
    FC_CHECK_NEAR(m.MeanEquivalentRadius, 3.0, 1e-12);
    FC_CHECK_NEAR(m.MinRadius, 2.85, 1e-12);
    FC_CHECK_NEAR(m.FitWindowHalfWidth, 2 * 3.0, 1e-12); // two radii by default
    FC_CHECK(m.EndBoundaryId == fc::FirstOutletId && m.EndBoundaryName == "outlet 1");
    FC_CHECK(m.ParentBranchId == -1 && m.ChildBranchIds.empty());
    FC_CHECK((m.EndPoint - Eigen::Vector3d(0, 0, 40)).norm() < 1e-12);
  }
  // Helical branch, vessel radius 2: curvature and torsion means within 5 %.
  {
    fc::CenterlineResult result = fctest::StraightTube(1.0, 2.0);
    result.Branches[0].Points = fctest::Helix(10.0, 4.0, 3.0, 0.2);
    fctest::FillAttributes(result.Branches[0], 2.0, 0.0);
    const fc::BranchMeasurements m = fc::MeasureBranch(result, 0);
    const double kappa = 10.0 / 116.0, tau = 4.0 / 116.0;
    std::printf("helix: mean curvature %.5f (exact %.5f), max %.5f, mean torsion %.5f (exact %.5f)\n",
      m.MeanCurvature, kappa, m.MaxCurvature, m.MeanTorsion, tau);
    FC_CHECK_NEAR(m.MeanCurvature, kappa, 0.05 * kappa);
    FC_CHECK_NEAR(m.MaxCurvature, kappa, 0.05 * kappa);
    FC_CHECK_NEAR(m.MeanTorsion, tau, 0.05 * tau);
    // Length of 3 turns: 6 pi sqrt(116); chord is the axis rise 6 pi * 4.
    FC_CHECK_NEAR(m.Length, 6 * fctest::Pi * std::sqrt(116.0), 1e-2); // polyline chords
    FC_CHECK_NEAR(m.Tortuosity, std::sqrt(116.0) / 4.0 - 1.0, 1e-4);
  }
  // Half circle of radius 20: tortuosity pi/2 - 1, curvature 1/20, torsion 0.
  {
    fc::CenterlineResult result = fctest::StraightTube(1.0, 2.0);
    result.Branches[0].Points = fctest::CircleArc(20.0, fctest::Pi, 0.25);
    fctest::FillAttributes(result.Branches[0], 2.0, 0.0);
    const fc::BranchMeasurements m = fc::MeasureBranch(result, 0);
    FC_CHECK_NEAR(m.Tortuosity, fctest::Pi / 2 - 1, 1e-4);
    FC_CHECK_NEAR(m.MeanCurvature, 0.05, 0.05 * 0.05);
    FC_CHECK_NEAR(m.MeanTorsion, 0.0, 1e-6);
  }
  // Y tree with daughters at +/- 30 degrees: daughter-parent 30, between daughters 60.
  {
    const fc::CenterlineResult tree = fctest::YTree(30.0);
    const fc::CenterlineMeasurements all = fc::ComputeCenterlineMeasurements(tree);
    FC_CHECK(all.Branches.size() == 3);
    FC_CHECK(all.Branches[0].ChildBranchIds == std::vector<int>({ 1, 2 }));
    FC_CHECK(all.Branches[2].ParentBranchId == 0 && all.Branches[2].EndBoundaryName == "outlet 2");
    FC_CHECK(all.Bifurcations.size() == 1);
    const fc::BifurcationMeasurements& b = all.Bifurcations[0];
    FC_CHECK(b.ParentBranchId == 0 && b.DaughterBranchIds == std::vector<int>({ 1, 2 }));
    FC_CHECK((b.Point - Eigen::Vector3d(0, 0, 30)).norm() < 1e-12);
    FC_CHECK_NEAR(b.DirectionDistance, 3.0, 1e-12);
    FC_CHECK(b.DaughterParentAngles.size() == 2 && b.DaughterPairAngles.size() == 1);
    FC_CHECK_NEAR(b.DaughterParentAngles[0], 30.0, 1e-6);
    FC_CHECK_NEAR(b.DaughterParentAngles[1], 30.0, 1e-6);
    FC_CHECK_NEAR(b.DaughterPairAngles[0], 60.0, 1e-6);
    FC_CHECK(b.DaughterPairs[0] == std::make_pair(1, 2));
    FC_CHECK(all.Stenoses.size() == 2);
  }
  // A bent daughter: direction is the chord from 1.5 to 3 parent radii only
  // (the parent radius is 2 mm: 3 to 6 mm), a knee beyond does not count.
  {
    fc::CenterlineResult tree = fctest::YTree(45.0);
    fc::CenterlineBranch& left = tree.Branches[1];
    const Eigen::Vector3d knee = fc::PointAtArcLength(left.Points, 7.0);
    left.Points = fctest::Segment(left.Points.front(), knee, 0.25);
    std::vector<Eigen::Vector3d> tail = fctest::Segment(knee, knee + Eigen::Vector3d(-20, 0, 0), 0.25);
    left.Points.insert(left.Points.end(), tail.begin() + 1, tail.end());
    fctest::FillAttributes(left, 1.6, 30.0);
    const std::vector<fc::BifurcationMeasurements> b = fc::MeasureBifurcations(tree);
    FC_CHECK(b.size() == 1);
    FC_CHECK_NEAR(b[0].DaughterParentAngles[0], 45.0, 1e-6);
    FC_CHECK_NEAR(b[0].DaughterPairAngles[0], 90.0, 1e-6);
  }
  // Empty and one-point branches do not fail.
  {
    fc::CenterlineResult result = fctest::StraightTube(10.0, 1.0);
    result.Branches[0].Points.resize(1);
    const fc::BranchMeasurements one = fc::MeasureBranch(result, 0);
    FC_CHECK(one.Length == 0 && one.Tortuosity == 0 && std::isnan(one.MeanRadius));
    result.Branches[0].Points.clear();
    const fc::BranchMeasurements none = fc::MeasureBranch(result, 0);
    FC_CHECK(none.NumberOfPoints == 0);
  }
  return EXIT_SUCCESS;
}
