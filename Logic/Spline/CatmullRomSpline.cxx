#include "CatmullRomSpline.h"

#include "Errors.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fc {

Eigen::Vector3d CatmullRomPoint(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
  const Eigen::Vector3d& p2, const Eigen::Vector3d& p3, double alpha, double t)
{
  // Barry-Goldman pyramid on knots spaced by |chord|^alpha.
  auto interval = [alpha](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::max(std::pow((b - a).norm(), alpha), 1e-12);
  };
  const double t0 = 0;
  const double t1 = t0 + interval(p0, p1);
  const double t2 = t1 + interval(p1, p2);
  const double t3 = t2 + interval(p2, p3);
  const double u = t1 + t * (t2 - t1);
  const Eigen::Vector3d a1 = ((t1 - u) * p0 + (u - t0) * p1) / (t1 - t0);
  const Eigen::Vector3d a2 = ((t2 - u) * p1 + (u - t1) * p2) / (t2 - t1);
  const Eigen::Vector3d a3 = ((t3 - u) * p2 + (u - t2) * p3) / (t3 - t2);
  const Eigen::Vector3d b1 = ((t2 - u) * a1 + (u - t0) * a2) / (t2 - t0);
  const Eigen::Vector3d b2 = ((t3 - u) * a2 + (u - t1) * a3) / (t3 - t1);
  return ((t2 - u) * b1 + (u - t1) * b2) / (t2 - t1);
}

std::vector<SplineSample> SampleCatmullRom(const std::vector<Eigen::Vector3d>& nodes, const SplineParameters& parameters)
{
  const double samples = parameters.Samples;
  if (!std::isfinite(samples) || samples <= 0 || samples > 1e6 ||
    (parameters.Sampling != SplineSampling::PerMillimetre && samples < 1) ||
    (parameters.Sampling == SplineSampling::PerCurve && samples < 2))
  {
    throw InputError("spline: the number of samples (" + std::to_string(samples) +
      ") is out of range: at least 1 per segment, 2 per curve, or a positive density per mm");
  }
  std::vector<SplineSample> result;
  const int n = static_cast<int>(nodes.size());
  if (n == 0) return result;
  if (n == 1)
  {
    result.push_back({ nodes[0], 0, 0 });
    return result;
  }
  const double alpha = parameters.Variant == CatmullRomVariant::Centripetal ? 0.5 : 0.0;
  auto node = [&](int i) -> Eigen::Vector3d {
    if (i < 0) return 2 * nodes[0] - nodes[1];
    if (i >= n) return 2 * nodes[n - 1] - nodes[n - 2];
    return nodes[i];
  };
  auto point = [&](int segment, double t) {
    if (t <= 0) return nodes[segment];
    if (t >= 1) return nodes[segment + 1];
    return CatmullRomPoint(node(segment - 1), node(segment), node(segment + 1), node(segment + 2), alpha, t);
  };
  const int segments = n - 1;
  if (parameters.Sampling == SplineSampling::PerCurve)
  {
    const int count = static_cast<int>(std::lround(samples));
    for (int j = 0; j < count; ++j)
    {
      const double u = static_cast<double>(j) * segments / (count - 1);
      const int segment = std::min(static_cast<int>(std::floor(u)), segments - 1);
      const double t = u - segment;
      result.push_back({ point(segment, t), segment, t });
    }
    return result;
  }
  for (int segment = 0; segment < segments; ++segment)
  {
    int count = static_cast<int>(std::lround(samples));
    if (parameters.Sampling == SplineSampling::PerMillimetre)
    {
      count = std::max(1, static_cast<int>(std::ceil((nodes[segment + 1] - nodes[segment]).norm() * samples)));
    }
    for (int j = 0; j < count; ++j)
    {
      const double t = static_cast<double>(j) / count;
      result.push_back({ point(segment, t), segment, t });
    }
  }
  result.push_back({ nodes[n - 1], segments - 1, 1.0 });
  return result;
}

} // namespace fc
