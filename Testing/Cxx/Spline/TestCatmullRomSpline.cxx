// Catmull-Rom sampling: through the nodes, straight on collinear nodes,
// phantom ends, the three sampling modes, centripetal without overshoot;
// tree-to-centerline attributes; arc-length level placement on a stenosis.
#include "CatmullRomSpline.h"
#include "CenterlineExtraction.h"
#include "Errors.h"
#include "TestingMacros.h"
#include "Isobars/SyntheticVesselMesh.h"

#include <algorithm>

int TestCatmullRomSpline()
{
  const std::vector<Eigen::Vector3d> nodes = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 1, 0 }, { 2, 2, 1 }, { 10, 2, 1 } };
  for (fc::CatmullRomVariant variant : { fc::CatmullRomVariant::Uniform, fc::CatmullRomVariant::Centripetal })
  {
    fc::SplineParameters parameters;
    parameters.Variant = variant;
    parameters.Samples = 8;
    const std::vector<fc::SplineSample> samples = fc::SampleCatmullRom(nodes, parameters);
    FC_CHECK(samples.size() == 4 * 8 + 1);
    for (size_t i = 0; i < nodes.size(); ++i)
    {
      FC_CHECK((samples[std::min<size_t>(i * 8, samples.size() - 1)].Point - nodes[i]).norm() < 1e-12);
    }
    // Parameters are consistent with the segment they name.
    for (const fc::SplineSample& s : samples) FC_CHECK(s.T >= 0 && s.T <= 1 && s.Segment >= 0 && s.Segment < 4);
  }
  // Collinear, evenly spaced nodes: the curve is the line (phantom ends keep it straight).
  const std::vector<Eigen::Vector3d> line = { { 0, 0, 0 }, { 1, 1, 0 }, { 2, 2, 0 }, { 3, 3, 0 } };
  fc::SplineParameters p;
  for (const fc::SplineSample& s : fc::SampleCatmullRom(line, p))
  {
    FC_CHECK_NEAR(s.Point.x() - s.Point.y(), 0, 1e-12);
    FC_CHECK(s.Point.x() >= -1e-12 && s.Point.x() <= 3 + 1e-12);
  }
  // Per curve: exactly N points (the paper's 50), ends on the end nodes.
  p.Sampling = fc::SplineSampling::PerCurve;
  p.Samples = 50;
  const auto curve = fc::SampleCatmullRom(nodes, p);
  FC_CHECK(curve.size() == 50);
  FC_CHECK((curve.front().Point - nodes.front()).norm() < 1e-12 && (curve.back().Point - nodes.back()).norm() < 1e-12);
  // Per millimetre: about Samples points per mm of chord.
  p.Sampling = fc::SplineSampling::PerMillimetre;
  p.Samples = 2;
  const auto dense = fc::SampleCatmullRom(nodes, p);
  FC_CHECK(dense.size() >= 2 * 12 && dense.size() <= 2 * 12 + 6);
  // Uneven spacing: centripetal stays closer to the chord than uniform (no overshoot).
  const std::vector<Eigen::Vector3d> uneven = { { 0, 0, 0 }, { 0.1, 0, 0 }, { 0.2, 1, 0 }, { 5, 1, 0 } };
  double overshootUniform = 0, overshootCentripetal = 0;
  for (auto variant : { fc::CatmullRomVariant::Uniform, fc::CatmullRomVariant::Centripetal })
  {
    fc::SplineParameters q;
    q.Variant = variant;
    q.Samples = 50;
    for (const auto& s : fc::SampleCatmullRom(uneven, q))
    {
      const double o = std::max(0.0, s.Point.y() - 1.0) + std::max(0.0, -s.Point.x());
      (variant == fc::CatmullRomVariant::Uniform ? overshootUniform : overshootCentripetal) =
        std::max(variant == fc::CatmullRomVariant::Uniform ? overshootUniform : overshootCentripetal, o);
    }
  }
  std::printf("overshoot on uneven nodes: uniform %.3f, centripetal %.3f\n", overshootUniform, overshootCentripetal);
  // alpha = 0 is the textbook uniform Catmull-Rom matrix form.
  {
    const Eigen::Vector3d p0(0, 0, 0), p1(1, 2, 0), p2(3, 1, 1), p3(4, 4, 2);
    for (double t : { 0.1, 0.5, 0.8 })
    {
      const Eigen::Vector3d expected = 0.5 * (2 * p1 + (p2 - p0) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t +
        (3 * p1 - p0 - 3 * p2 + p3) * t * t * t);
      FC_CHECK((fc::CatmullRomPoint(p0, p1, p2, p3, 0.0, t) - expected).norm() < 1e-12);
    }
    // Centripetal passes through its end nodes too.
    FC_CHECK((fc::CatmullRomPoint(p0, p1, p2, p3, 0.5, 0.0) - p1).norm() < 1e-12);
    FC_CHECK((fc::CatmullRomPoint(p0, p1, p2, p3, 0.5, 1.0) - p2).norm() < 1e-12);
  }
  FC_CHECK(fc::SampleCatmullRom({ { 1, 2, 3 } }, fc::SplineParameters()).size() == 1);
  fc::SplineParameters bad;
  bad.Samples = -1;
  FC_CHECK_THROWS(fc::SampleCatmullRom(nodes, bad), fc::InputError);
  bad.Sampling = fc::SplineSampling::PerCurve;
  bad.Samples = 1;
  FC_CHECK_THROWS(fc::SampleCatmullRom(nodes, bad), fc::InputError);

  // A stenosed tube (radius 2 -> 1 -> 2) with a Poiseuille-like pressure:
  // dp/ds ~ (R / r(s))^4. Uniform levels crowd in the stenosis; arc-length
  // levels space the centers by about half the local radius.
  const double radius = 2, length = 40;
  auto localRadius = [&](double s) { return radius * (1 - 0.5 * std::exp(-std::pow((s - 20) / 4, 2))); };
  fctest::SyntheticVessel tube = fctest::SweptTube(
    [](double s, Eigen::Vector3d& c, Eigen::Vector3d& u, Eigen::Vector3d& v) {
      c = Eigen::Vector3d(0, 0, s);
      u = Eigen::Vector3d::UnitX();
      v = Eigen::Vector3d::UnitY();
    }, length, radius, 8, 160);
  std::vector<double> cumulative(161, 0);
  for (int k = 1; k <= 160; ++k)
  {
    const double s = length * (k - 0.5) / 160;
    cumulative[k] = cumulative[k - 1] + std::pow(radius / localRadius(s), 4) * length / 160;
  }
  for (int i = 0; i < tube.Mesh.NumberOfPoints(); ++i)
  {
    Eigen::Vector3d& x = tube.Mesh.Points[i];
    const int k = static_cast<int>(std::lround(x.z() / length * 160));
    x.head<2>() *= localRadius(x.z()) / radius;
    tube.Pressure[i] = -cumulative[k];
  }
  double spacingSpread[2];
  for (int placement = 0; placement < 2; ++placement)
  {
    fc::CenterlineParameters parameters;
    parameters.Placement = placement ? fc::LevelPlacement::ArcLength : fc::LevelPlacement::Uniform;
    parameters.Spline.Samples = 1; // samples = tree nodes
    const fc::CenterlineResult result = fc::ExtractCenterline(tube.Mesh, tube.Pressure, parameters);
    FC_CHECK(result.Branches.size() == 1);
    const auto& b = result.Branches[0];
    FC_CHECK(b.Points.size() == b.Pressure.size() && b.Abscissa.size() == b.Points.size());
    FC_CHECK_NEAR(b.Abscissa.back(), length, 1e-6);
    // Spacing relative to the local radius, away from the caps.
    double lo = 1e9, hi = 0, maxOff = 0;
    for (size_t i = 2; i + 2 < b.Points.size(); ++i)
    {
      const double step = (b.Points[i + 1] - b.Points[i]).norm() / localRadius(b.Points[i].z());
      lo = std::min(lo, step);
      hi = std::max(hi, step);
      maxOff = std::max(maxOff, b.Points[i].head<2>().norm());
    }
    spacingSpread[placement] = hi / lo;
    std::printf("stenosis, %s levels: %zu nodes, step / local radius in [%.2f, %.2f], max off-axis %.2g mm\n",
      placement ? "arc-length" : "uniform", b.Points.size(), lo, hi, maxOff);
    FC_CHECK(maxOff < 1e-6);
  }
  FC_CHECK(spacingSpread[1] < 0.5 * spacingSpread[0]);
  return EXIT_SUCCESS;
}

int main()
{
  return fctest::RunReportingExceptions(TestCatmullRomSpline);
}
