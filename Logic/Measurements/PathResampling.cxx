#include "PathResampling.h"
#include "CurveGeometry.h"
#include "Errors.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace fc {

namespace {
// A unit vector perpendicular to t, built from the axis least aligned with it.
Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& t)
{
  int k = std::fabs(t.y()) < std::fabs(t.x()) ? 1 : 0;
  if (std::fabs(t.z()) < std::fabs(t[k])) { k = 2; }
  const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k);
  Eigen::Vector3d n = axis - axis.dot(t) * t;
  return n.normalized();
}
} // namespace

std::vector<PathSample> ResamplePath(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& radius,
  double step, double startAbscissa, double windowHalfWidth)
{
  if (!(std::isfinite(step) && step > 0))
  {
    throw InputError("path resampling: the step must be a positive length in mm (got " + std::to_string(step) + ")");
  }
  std::vector<PathSample> samples;
  if (points.empty())
  {
    return samples;
  }
  const std::vector<double> s = CumulativeArcLength(points);
  const double length = s.back();
  if (length / step > 1e7)
  {
    throw InputError("path resampling: step " + std::to_string(step) + " mm is too small for a path of " +
      std::to_string(length) + " mm");
  }
  const bool hasRadius = radius.size() == points.size();

  // Positions (and radius) by linear interpolation along the polyline: the
  // input is already a densely sampled smooth curve.
  std::vector<double> targets;
  for (long k = 0; k * step < length - 1e-9 * std::max(1.0, length); ++k)
  {
    targets.push_back(k * step);
  }
  targets.push_back(length);
  size_t segment = 1;
  std::vector<Eigen::Vector3d> positions;
  for (double target : targets)
  {
    PathSample sample;
    if (points.size() == 1)
    {
      sample.Position = points.front();
      sample.Radius = hasRadius ? radius.front() : std::numeric_limits<double>::quiet_NaN();
    }
    else
    {
      while (segment + 1 < points.size() && s[segment] < target) { ++segment; }
      const double ds = s[segment] - s[segment - 1];
      const double t = ds > 0 ? std::clamp((target - s[segment - 1]) / ds, 0.0, 1.0) : 1.0;
      sample.Position = points[segment - 1] + t * (points[segment] - points[segment - 1]);
      sample.Radius = hasRadius ? radius[segment - 1] + t * (radius[segment] - radius[segment - 1])
                                : std::numeric_limits<double>::quiet_NaN();
    }
    sample.Abscissa = startAbscissa + target;
    positions.push_back(sample.Position);
    samples.push_back(sample);
  }

  if (!(windowHalfWidth > 0))
  {
    windowHalfWidth = 1.5 * step;
    if (hasRadius)
    {
      std::vector<double> r(radius.begin(), radius.end());
      r.erase(std::remove_if(r.begin(), r.end(), [](double v) { return !(std::isfinite(v) && v > 0); }), r.end());
      if (!r.empty())
      {
        std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
        windowHalfWidth = std::max(windowHalfWidth, r[r.size() / 2]);
      }
    }
  }
  const CurveGeometry geometry = ComputeCurveGeometry(positions, windowHalfWidth);

  // Double reflection: reflect the frame in the bisector plane of the chord,
  // then in the plane that maps the reflected tangent onto the next tangent.
  for (size_t i = 0; i < samples.size(); ++i)
  {
    samples[i].Tangent = geometry.Tangent[i];
    samples[i].Curvature = geometry.Curvature[i];
  }
  samples[0].Normal = AnyPerpendicular(samples[0].Tangent);
  for (size_t i = 0; i + 1 < samples.size(); ++i)
  {
    const Eigen::Vector3d& t0 = samples[i].Tangent;
    const Eigen::Vector3d& t1 = samples[i + 1].Tangent;
    const Eigen::Vector3d& r0 = samples[i].Normal;
    const Eigen::Vector3d v1 = samples[i + 1].Position - samples[i].Position;
    const double c1 = v1.squaredNorm();
    Eigen::Vector3d rL = r0, tL = t0;
    if (c1 > 0)
    {
      rL = r0 - (2.0 / c1) * v1.dot(r0) * v1;
      tL = t0 - (2.0 / c1) * v1.dot(t0) * v1;
    }
    const Eigen::Vector3d v2 = t1 - tL;
    const double c2 = v2.squaredNorm();
    Eigen::Vector3d r1 = c2 > 1e-30 ? Eigen::Vector3d(rL - (2.0 / c2) * v2.dot(rL) * v2) : rL;
    // Remove the rounding drift so the frame stays orthonormal over long paths.
    r1 -= r1.dot(t1) * t1;
    samples[i + 1].Normal = r1.norm() > 1e-12 ? Eigen::Vector3d(r1.normalized()) : AnyPerpendicular(t1);
  }
  for (PathSample& sample : samples)
  {
    sample.Binormal = sample.Tangent.cross(sample.Normal);
  }
  return samples;
}

std::vector<PathSample> ResamplePath(const CenterlineResult& result, int outletBoundaryId, double step)
{
  const PathProfile path = BuildPathProfile(result, outletBoundaryId);
  const std::vector<double>& radius = !path.Radius.empty() ? path.Radius : path.EquivalentRadius;
  const double start = path.Abscissa.empty() ? 0.0 : path.Abscissa.front();
  return ResamplePath(path.Points, radius, step, start);
}

} // namespace fc
