#pragma once
// Differential geometry of a sampled smooth curve: unit tangent, curvature and
// torsion at every sample. Derivatives come from a weighted least-squares
// cubic fit of x(s), y(s), z(s) over a window of arc length around each
// sample (weights tapering from the sample outwards), which is far less
// sensitive to sampling noise than three-point differences (torsion needs a
// third derivative, and is fitted over a window twice as wide).
#include <Eigen/Core>
#include <vector>

namespace fc {

struct CurveGeometry {
  std::vector<double> ArcLength;          // cumulative polyline length from the first point, mm
  std::vector<Eigen::Vector3d> Tangent;   // unit tangent, along increasing index
  std::vector<double> Curvature;          // 1/mm, >= 0
  std::vector<double> Torsion;            // 1/mm, signed (right-handed helix > 0); 0 where the curve is straight
};

// windowHalfWidth: arc length (mm) on each side of a sample used by the fit;
// widened where needed so that each fit sees at least 7 samples. Near the ends
// the window slides inwards (one-sided fit), so values there are less accurate.
// Coincident consecutive points are tolerated.
CurveGeometry ComputeCurveGeometry(const std::vector<Eigen::Vector3d>& points, double windowHalfWidth);

// Cumulative polyline length at each point.
std::vector<double> CumulativeArcLength(const std::vector<Eigen::Vector3d>& points);

} // namespace fc
