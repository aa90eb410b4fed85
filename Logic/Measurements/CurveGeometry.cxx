#include "CurveGeometry.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace fc {

namespace {
// Fewer samples than this make the cubic fit interpolate noise.
constexpr int MinimumSamplesPerFit = 7;
// Below this turning angle (radians) over the window the osculating plane,
// and so the torsion, is undefined; report 0 rather than amplified noise.
// (A straight trunk through isobar centers turns by ~0.005 over two radii and
// read torsions of +/- 0.1 /mm at 1e-3.)
constexpr double MinimumTurningAngle = 0.02;
constexpr double TorsionWindowFactor = 2.0;
// Epanechnikov weights 1 - (d / (EdgeWeightPad * D))^2, D the farthest sample
// of the fit: the fit leans on the samples near the point, and the farthest
// ones still count a little (the fit needs them when the window was widened).
constexpr double EdgeWeightPad = 1.05;
} // namespace

std::vector<double> CumulativeArcLength(const std::vector<Eigen::Vector3d>& points)
{
  std::vector<double> s(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i)
  {
    s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
  }
  return s;
}

namespace {
struct LocalDerivatives {
  int Degree = 0;
  Eigen::Vector3d D1 = Eigen::Vector3d::Zero(), D2 = Eigen::Vector3d::Zero(), D3 = Eigen::Vector3d::Zero();
};

// Weighted least-squares cubic through the samples within arc length
// [s_i - h, s_i + h] (slid inwards at the ends, widened to
// MinimumSamplesPerFit samples). The tapering weights damp the ripple a spline
// through noisy nodes leaves far better than equal weights over a window of
// the same width, which let each sample jump in and out of the fit.
LocalDerivatives FitDerivatives(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& s, int i, double h)
{
  const int n = static_cast<int>(points.size());
  const double length = s.back();
  LocalDerivatives result;
  double a = s[i] - h, b = s[i] + h;
  if (a < 0) { b -= a; a = 0; }
  if (b > length) { a -= b - length; b = length; }
  a = std::max(a, 0.0);
  int lo = static_cast<int>(std::lower_bound(s.begin(), s.end(), a - 1e-12) - s.begin());
  int hi = static_cast<int>(std::upper_bound(s.begin(), s.end(), b + 1e-12) - s.begin()) - 1;
  lo = std::min(lo, i);
  hi = std::max(hi, i);
  const int wanted = std::min(MinimumSamplesPerFit, n);
  while (hi - lo + 1 < wanted)
  {
    if (lo > 0 && (hi == n - 1 || (s[i] - s[lo - 1]) <= (s[hi + 1] - s[i]))) { --lo; }
    else if (hi < n - 1) { ++hi; }
    else { break; }
  }
  const int count = hi - lo + 1;
  double scale = 0;
  for (int j = lo; j <= hi; ++j)
  {
    scale = std::max(scale, std::fabs(s[j] - s[i]));
  }
  if (!(scale > 0))
  {
    return result;
  }
  const int degree = std::min(3, count - 1);
  Eigen::MatrixXd vandermonde(count, degree + 1);
  Eigen::MatrixXd values(count, 3);
  for (int j = lo; j <= hi; ++j)
  {
    const double u = (s[j] - s[i]) / scale; // in [-1, 1], for conditioning
    const double rootWeight = std::sqrt(1.0 - (u / EdgeWeightPad) * (u / EdgeWeightPad));
    double power = rootWeight;
    for (int k = 0; k <= degree; ++k)
    {
      vandermonde(j - lo, k) = power;
      power *= u;
    }
    values.row(j - lo) = rootWeight * (points[j] - points[i]).transpose();
  }
  const Eigen::MatrixXd c = vandermonde.colPivHouseholderQr().solve(values);
  result.Degree = degree;
  result.D1 = c.row(1).transpose() / scale;
  if (degree >= 2) { result.D2 = 2.0 * c.row(2).transpose() / (scale * scale); }
  if (degree >= 3) { result.D3 = 6.0 * c.row(3).transpose() / (scale * scale * scale); }
  return result;
}
} // namespace

CurveGeometry ComputeCurveGeometry(const std::vector<Eigen::Vector3d>& points, double windowHalfWidth)
{
  const int n = static_cast<int>(points.size());
  CurveGeometry geometry;
  geometry.ArcLength = CumulativeArcLength(points);
  geometry.Tangent.assign(n, Eigen::Vector3d(1, 0, 0));
  geometry.Curvature.assign(n, 0.0);
  geometry.Torsion.assign(n, 0.0);
  if (n < 2)
  {
    return geometry;
  }
  const std::vector<double>& s = geometry.ArcLength;
  const double length = s.back();
  if (!(length > 0))
  {
    return geometry;
  }
  double h = std::isfinite(windowHalfWidth) && windowHalfWidth > 0 ? windowHalfWidth : length;
  h = std::min(h, 0.5 * length);
  // The third derivative is far noisier than the first two: torsion is fitted
  // over a window TorsionWindowFactor times wider.
  const double torsionH = std::min(TorsionWindowFactor * h, 0.5 * length);

  for (int i = 0; i < n; ++i)
  {
    const LocalDerivatives fit = FitDerivatives(points, s, i, h);
    const double speed = fit.D1.norm();
    if (fit.Degree < 1 || !(speed > 0) || !std::isfinite(speed))
    {
      const int k0 = std::max(0, i - 1), k1 = std::min(n - 1, i + 1);
      const Eigen::Vector3d chord = points[k1] - points[k0];
      if (chord.norm() > 0) { geometry.Tangent[i] = chord.normalized(); }
      continue;
    }
    geometry.Tangent[i] = fit.D1 / speed;
    const double curvature = fit.D1.cross(fit.D2).norm() / (speed * speed * speed);
    geometry.Curvature[i] = std::isfinite(curvature) ? curvature : 0.0;
    if (geometry.Curvature[i] * h <= MinimumTurningAngle)
    {
      continue;
    }
    const LocalDerivatives wide = torsionH > h ? FitDerivatives(points, s, i, torsionH) : fit;
    const Eigen::Vector3d cross = wide.D1.cross(wide.D2);
    if (wide.Degree >= 3 && cross.squaredNorm() > 0)
    {
      const double torsion = cross.dot(wide.D3) / cross.squaredNorm();
      geometry.Torsion[i] = std::isfinite(torsion) ? torsion : 0.0;
    }
  }
  return geometry;
}

} // namespace fc
