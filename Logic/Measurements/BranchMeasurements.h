#pragma once
// Geometry of each branch of a centerline tree and of each bifurcation:
// length, tortuosity, curvature, torsion, radii, branching angles.
#include "CenterlineResult.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace fc {

struct MeasurementOptions {
  // Curvature and torsion are fitted over +/- WindowRadiusFactor * (median
  // radius of the branch) of arc length around each point. Two radii: the
  // spline through the isobar centers ripples at their spacing (a fraction of
  // a radius), which a window of one radius passes on as +/- 10 % curvature.
  // The price: a bend reads slightly flat, by ~1 % where curvature x window
  // is 0.4 and ~4 % where it is 0.8 (a bend radius of 2.5 vessel radii).
  double WindowRadiusFactor = 2.0;
  // Bifurcation directions: chords from this many (parent median) radii to
  // twice as many away from the junction.
  double BifurcationDirectionRadii = 1.5;
  // Stenosis reference windows: from Near to Far radii beyond the narrowing.
  double StenosisReferenceNearRadii = 2.0;
  double StenosisReferenceFarRadii = 4.0;
  // Stenosis search: arc length skipped around each junction of a path (in
  // radii of the branch on that side: the cross-section is not a lumen there,
  // and the calibre steps) and at the path ends (in radii of the path: caps).
  double StenosisJunctionExclusionRadii = 2.0;
  double StenosisEndExclusionRadii = 1.5;
};

struct BranchMeasurements {
  int BranchId = -1;
  int ParentBranchId = -1;
  std::vector<int> ChildBranchIds;
  int EndBoundaryId = -1;           // outlet where the branch ends, or -1
  std::string EndBoundaryName;
  int NumberOfPoints = 0;

  double Length = 0;                // polyline length, mm
  double ChordLength = 0;           // first to last point, mm
  double Tortuosity = 0;            // Length / ChordLength - 1 (VMTK), 0 for a straight branch
  // Curvature and torsion statistics are arc-length weighted and taken away
  // from the branch ends (one window from each end) when the branch is long
  // enough (> 4 windows); otherwise over the whole branch.
  double MeanCurvature = 0;         // 1/mm
  double MaxCurvature = 0;          // 1/mm
  double MeanTorsion = 0;           // 1/mm, signed
  double FitWindowHalfWidth = 0;    // mm, the window used for curvature and torsion

  // NaN when the branch has no values of that attribute.
  double MinRadius = 0, MeanRadius = 0, MaxRadius = 0;                               // inscribed, mm
  double MinEquivalentRadius = 0, MeanEquivalentRadius = 0, MaxEquivalentRadius = 0; // sqrt(area/pi), mm

  Eigen::Vector3d StartPoint = Eigen::Vector3d::Zero();
  Eigen::Vector3d EndPoint = Eigen::Vector3d::Zero();

  std::vector<double> Curvature;    // per point, 1/mm
  std::vector<double> Torsion;      // per point, 1/mm
};

struct BifurcationMeasurements {
  int ParentBranchId = -1;
  std::vector<int> DaughterBranchIds;
  Eigen::Vector3d Point = Eigen::Vector3d::Zero(); // last point of the parent branch
  double DirectionDistance = 0;     // mm: directions are chords from 1 to 2 x this from the junction
  // Per daughter: angle (degrees) between the parent's downstream direction
  // and the daughter's direction; 0 means the daughter continues straight on.
  std::vector<double> DaughterParentAngles;
  // Per pair of daughters (i < j, in DaughterBranchIds order): angle in degrees
  // between their directions.
  std::vector<std::pair<int, int>> DaughterPairs; // branch ids
  std::vector<double> DaughterPairAngles;
};

// Representative radius of a branch used to size windows: median of its
// EquivalentRadius, else of its Radius, else 5 % of its length (at least 1e-3 mm).
double BranchScaleRadius(const CenterlineBranch& branch);

BranchMeasurements MeasureBranch(const CenterlineResult& result, int branchId,
  const MeasurementOptions& options = MeasurementOptions());

// Every branch with two or more daughters (children found through ParentId).
std::vector<BifurcationMeasurements> MeasureBifurcations(const CenterlineResult& result,
  const MeasurementOptions& options = MeasurementOptions());

// Point at the given arc length along a polyline (clamped to its ends).
Eigen::Vector3d PointAtArcLength(const std::vector<Eigen::Vector3d>& points, double arcLength);

} // namespace fc
