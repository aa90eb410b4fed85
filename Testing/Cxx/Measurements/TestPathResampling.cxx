// Fixed-step resampling with rotation-minimising frames: orthonormal, and on
// a helix the normal turns against the Frenet frame at exactly -torsion
// (no twist about the tangent).
#include "PathResampling.h"
#include "Errors.h"
#include "Measurements/SyntheticCenterlines.h"
#include "TestingMacros.h"

int main()
{
  const double a = 10.0, b = 4.0, speed = std::sqrt(a * a + b * b);
  const double kappa = a / (speed * speed), tau = b / (speed * speed);
  const std::vector<Eigen::Vector3d> helix = fctest::Helix(a, b, 2.0, 0.1);
  const std::vector<double> radius(helix.size(), 2.0);
  const double step = 0.5;
  const std::vector<fc::PathSample> samples = fc::ResamplePath(helix, radius, step, 7.0);
  const double length = 4 * fctest::Pi * speed;
  FC_CHECK(samples.size() == static_cast<size_t>(std::ceil(length / step - 1e-9)) + 1);
  FC_CHECK_NEAR(samples.front().Abscissa, 7.0, 1e-12);
  FC_CHECK_NEAR(samples.back().Abscissa, 7.0 + length, 1e-3);

  double worstOrthogonality = 0, worstTwist = 0, worstTangent = 0, worstCurvature = 0;
  double phase0 = 0;
  for (size_t i = 0; i < samples.size(); ++i)
  {
    const fc::PathSample& p = samples[i];
    FC_CHECK_NEAR(p.Radius, 2.0, 1e-12);
    if (i + 2 < samples.size() && i > 0)
    {
      FC_CHECK_NEAR((samples[i + 1].Position - p.Position).norm(), step, 2e-3); // chord of a 0.5 mm arc
    }
    worstOrthogonality = std::max({ worstOrthogonality, std::fabs(p.Tangent.norm() - 1), std::fabs(p.Normal.norm() - 1),
      std::fabs(p.Binormal.norm() - 1), std::fabs(p.Tangent.dot(p.Normal)), std::fabs(p.Tangent.dot(p.Binormal)),
      std::fabs(p.Normal.dot(p.Binormal)), (p.Tangent.cross(p.Normal) - p.Binormal).norm() });

    // Analytic Frenet frame at this arc length.
    const double t = (p.Abscissa - 7.0) / speed;
    const Eigen::Vector3d T(-a * std::sin(t) / speed, a * std::cos(t) / speed, b / speed);
    const Eigen::Vector3d N(-std::cos(t), -std::sin(t), 0);
    const Eigen::Vector3d B = T.cross(N);
    worstTangent = std::max(worstTangent, (p.Tangent - T).norm());
    if (i > 5 && i + 5 < samples.size())
    {
      worstCurvature = std::max(worstCurvature, std::fabs(p.Curvature - kappa) / kappa);
    }
    // Angle of the normal in the Frenet (N, B) plane; for a rotation-minimising
    // frame it is phase0 - tau * s.
    const double phase = std::atan2(p.Normal.dot(B), p.Normal.dot(N));
    if (i == 0) { phase0 = phase; }
    double twist = phase - (phase0 - tau * (p.Abscissa - 7.0));
    twist = std::remainder(twist, 2 * fctest::Pi);
    worstTwist = std::max(worstTwist, std::fabs(twist));
  }
  std::printf("helix, %zu samples over %.1f mm: orthonormality error %.2e, tangent error %.2e, curvature error %.2f %%, "
              "twist against analytic RMF %.2e rad\n",
    samples.size(), length, worstOrthogonality, worstTangent, 100 * worstCurvature, worstTwist);
  FC_CHECK(worstOrthogonality < 1e-12);
  FC_CHECK(worstTangent < 0.02);
  FC_CHECK(worstCurvature < 0.05);
  FC_CHECK(worstTwist < 0.01); // rad, over two turns (the Frenet normal turns 4 pi against it)

  // Straight line: the normal stays put.
  {
    const std::vector<Eigen::Vector3d> line = fctest::Segment(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, 4, 12), 0.3);
    const std::vector<fc::PathSample> s = fc::ResamplePath(line, {}, 1.0);
    FC_CHECK(s.size() == 14);
    FC_CHECK(std::isnan(s[0].Radius));
    for (const fc::PathSample& p : s)
    {
      FC_CHECK((p.Normal - s[0].Normal).norm() < 1e-9);
      FC_CHECK_NEAR(p.Tangent.dot(Eigen::Vector3d(3, 4, 12) / 13.0), 1.0, 1e-9);
    }
  }
  // On a centerline tree: inlet to outlet 1 of a Y tree, abscissa from the tree.
  {
    const fc::CenterlineResult tree = fctest::YTree();
    const std::vector<fc::PathSample> s = fc::ResamplePath(tree, fc::FirstOutletId, 1.0);
    FC_CHECK(s.size() == 56);
    FC_CHECK_NEAR(s.back().Abscissa, 55.0, 1e-9);
    FC_CHECK_NEAR(s.front().Radius, 1.9, 1e-12);
  }
  FC_CHECK_THROWS(fc::ResamplePath(helix, radius, 0.0), fc::InputError);
  FC_CHECK_THROWS(fc::ResamplePath(helix, radius, 1e-9), fc::InputError);
  FC_CHECK(fc::ResamplePath(std::vector<Eigen::Vector3d>(), {}, 1.0).empty());
  FC_CHECK(fc::ResamplePath(std::vector<Eigen::Vector3d>{ Eigen::Vector3d(1, 1, 1) }, {}, 1.0).size() == 1);
  return EXIT_SUCCESS;
}
