// Curvature and torsion of curves with analytic values: a helix
// (kappa = a / (a^2 + b^2), tau = b / (a^2 + b^2)), a circle (1/R, 0), a line.
#include "CurveGeometry.h"
#include "Measurements/SyntheticCenterlines.h"
#include "TestingMacros.h"

#include <random>

namespace {
// Largest relative error of curvature and torsion over samples at least
// `margin` mm away from both ends.
int CheckHelix(const std::vector<Eigen::Vector3d>& points, double a, double b, double window, double margin,
  double tolerance, double pointTorsionTolerance = -1)
{
  const double kappa = a / (a * a + b * b), tau = b / (a * a + b * b);
  const fc::CurveGeometry g = fc::ComputeCurveGeometry(points, window);
  FC_CHECK(g.Curvature.size() == points.size() && g.Torsion.size() == points.size());
  const double length = g.ArcLength.back();
  double worstKappa = 0, worstTau = 0, meanTau = 0;
  int checked = 0;
  for (size_t i = 0; i < points.size(); ++i)
  {
    FC_CHECK_NEAR(g.Tangent[i].norm(), 1.0, 1e-12);
    if (g.ArcLength[i] < margin || g.ArcLength[i] > length - margin)
    {
      continue;
    }
    worstKappa = std::max(worstKappa, std::fabs(g.Curvature[i] - kappa) / kappa);
    worstTau = tau > 0 ? std::max(worstTau, std::fabs(g.Torsion[i] - tau) / tau) : std::max(worstTau, std::fabs(g.Torsion[i]));
    meanTau += g.Torsion[i];
    ++checked;
  }
  meanTau /= std::max(1, checked);
  std::printf("a=%g b=%g window=%g: %d samples, worst curvature error %.3f %%, worst torsion error %.3f %%%s, "
              "mean torsion %.6f (exact %.6f)\n", a, b, window, checked, 100 * worstKappa, 100 * worstTau,
    tau > 0 ? "" : " (absolute x100, tau = 0)", meanTau, tau);
  FC_CHECK(checked > 10);
  FC_CHECK(worstKappa < tolerance);
  FC_CHECK(worstTau < (tau > 0 ? (pointTorsionTolerance > 0 ? pointTorsionTolerance : tolerance) : 1e-6));
  FC_CHECK_NEAR(meanTau, tau, tolerance * tau + 1e-9);
  return EXIT_SUCCESS;
}
} // namespace

int main()
{
  // Helix like a coronary: radius 10 mm, pitch 2 pi * 4 mm, vessel radius 2 mm.
  const std::vector<Eigen::Vector3d> helix = fctest::Helix(10.0, 4.0, 3.0, 0.2);
  FC_CHECK(CheckHelix(helix, 10.0, 4.0, 2.0, 4.0, 0.05) == EXIT_SUCCESS);
  // Tight helix, coarse sampling, wider window.
  FC_CHECK(CheckHelix(fctest::Helix(5.0, 3.0, 2.0, 0.5), 5.0, 3.0, 2.5, 5.0, 0.05) == EXIT_SUCCESS);
  // Left-handed helix: negative torsion.
  {
    std::vector<Eigen::Vector3d> mirrored = helix;
    for (Eigen::Vector3d& p : mirrored) { p.y() = -p.y(); }
    const fc::CurveGeometry g = fc::ComputeCurveGeometry(mirrored, 2.0);
    FC_CHECK_NEAR(g.Torsion[helix.size() / 2], -4.0 / 116.0, 0.05 * 4.0 / 116.0);
  }
  // Helix with +/- 2 micrometre white noise on samples 0.2 mm apart (a spline
  // is smoother than this): curvature and mean torsion within 5 %, torsion at
  // each point within 15 %.
  {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> noise(-0.002, 0.002);
    std::vector<Eigen::Vector3d> noisy = helix;
    for (Eigen::Vector3d& p : noisy) { p += Eigen::Vector3d(noise(random), noise(random), noise(random)); }
    FC_CHECK(CheckHelix(noisy, 10.0, 4.0, 2.0, 4.0, 0.05, 0.15) == EXIT_SUCCESS);
  }
  // Circle of radius 15 mm: curvature 1/15, torsion 0.
  FC_CHECK(CheckHelix(fctest::CircleArc(15.0, 1.5 * fctest::Pi, 0.25), 15.0, 0.0, 2.0, 3.0, 0.05) == EXIT_SUCCESS);
  // Straight line with uneven spacing: no curvature, no torsion.
  {
    std::vector<Eigen::Vector3d> line;
    double z = 0;
    for (int i = 0; i < 200; ++i) { line.emplace_back(1.0 + 0.5 * z, 2.0 - z, z); z += (i % 3 == 0) ? 0.1 : 0.35; }
    const fc::CurveGeometry g = fc::ComputeCurveGeometry(line, 1.5);
    const Eigen::Vector3d direction = Eigen::Vector3d(0.5, -1, 1).normalized();
    for (size_t i = 0; i < line.size(); ++i)
    {
      FC_CHECK_NEAR(g.Curvature[i], 0.0, 1e-9);
      FC_CHECK_NEAR(g.Torsion[i], 0.0, 1e-12);
      FC_CHECK_NEAR(g.Tangent[i].dot(direction), 1.0, 1e-9);
    }
  }
  // Degenerate inputs do not fail.
  FC_CHECK(fc::ComputeCurveGeometry({}, 1.0).Curvature.empty());
  FC_CHECK(fc::ComputeCurveGeometry({ Eigen::Vector3d(1, 2, 3) }, 1.0).Curvature.size() == 1);
  {
    const fc::CurveGeometry g = fc::ComputeCurveGeometry({ Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 2, 3),
      Eigen::Vector3d(1, 2, 4) }, 0.0);
    FC_CHECK(g.Curvature.size() == 3 && std::isfinite(g.Curvature[1]) && std::isfinite(g.Torsion[1]));
  }
  return EXIT_SUCCESS;
}
