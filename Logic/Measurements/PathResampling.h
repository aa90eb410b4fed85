#pragma once
// A path resampled at a fixed step with a rotation-minimising frame at every
// sample, for planning (cross-sections, straightened views, device paths).
// The frame is propagated by the double reflection method (Wang, Juttler,
// Zheng, Liu, "Computation of rotation minimizing frames", ACM TOG 2008), so
// the normal does not twist about the tangent the way the Frenet normal does.
#include "CenterlineResult.h"
#include "PathProfile.h"

#include <Eigen/Core>
#include <vector>

namespace fc {

struct PathSample {
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  Eigen::Vector3d Tangent = Eigen::Vector3d::UnitZ();   // unit, downstream
  Eigen::Vector3d Normal = Eigen::Vector3d::UnitX();    // unit, rotation-minimising
  Eigen::Vector3d Binormal = Eigen::Vector3d::UnitY();  // Tangent x Normal
  double Radius = 0;      // interpolated; NaN when the input had none
  double Abscissa = 0;    // mm from the inlet
  double Curvature = 0;   // 1/mm
};

// points: the path polyline; radius: one value per point or empty;
// startAbscissa: abscissa of the first point. Samples every `step` mm of arc
// length from the first point, plus the last point (closer than `step` to its
// predecessor unless the length is a multiple of step). windowHalfWidth: arc
// length used to fit tangents and curvature (0: 1.5 step, at least the median radius).
// Throws InputError when step is not positive, or is so small that the path
// would need more than 10 million samples.
std::vector<PathSample> ResamplePath(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& radius,
  double step, double startAbscissa = 0.0, double windowHalfWidth = 0.0);

// The inlet-to-outlet path of one outlet, radius from Radius (or
// EquivalentRadius when Radius is absent), abscissa from the path's Abscissa.
std::vector<PathSample> ResamplePath(const CenterlineResult& result, int outletBoundaryId, double step);

} // namespace fc
