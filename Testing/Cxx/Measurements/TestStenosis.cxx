// Percent diameter reduction on synthetic radius profiles with a known
// narrowing, with and without a tapering vessel, short and long.
#include "Stenosis.h"
#include "Measurements/SyntheticCenterlines.h"
#include "TestingMacros.h"

#include <random>

namespace {
// Radius R(s) of the healthy vessel times a smooth cosine narrowing of the
// given depth (fraction) over [center - halfLength, center + halfLength].
double NarrowedRadius(double s, double healthy, double depth, double center, double halfLength)
{
  const double u = (s - center) / halfLength;
  const double bump = std::fabs(u) < 1 ? 0.5 * (1 + std::cos(fctest::Pi * u)) : 0.0;
  return healthy * (1 - depth * bump);
}

struct Case {
  const char* Name;
  double Depth;        // true percent / 100
  double HalfLength;   // mm
  double Taper;        // mm of radius lost per mm
  double Noise;        // mm, uniform
};
} // namespace

int main()
{
  const Case cases[] = {
    { "50 % short", 0.50, 3.0, 0.0, 0.0 },
    { "70 % short", 0.70, 3.0, 0.0, 0.0 },
    { "30 % medium, tapering", 0.30, 6.0, 0.01, 0.0 },
    { "60 % long (8 radii), tapering", 0.60, 12.0, 0.01, 0.0 },
    { "80 % short, noisy", 0.80, 4.0, 0.005, 0.03 },
    { "40 % long, noisy", 0.40, 10.0, 0.0, 0.03 },
  };
  std::mt19937 random(11);
  for (const Case& c : cases)
  {
    std::uniform_real_distribution<double> noise(-c.Noise, c.Noise);
    std::vector<double> s, r;
    const double center = 60.0, r0 = 3.0;
    for (double x = 0; x <= 120.0 + 1e-9; x += 0.25)
    {
      const double healthy = r0 - c.Taper * (x - center);
      s.push_back(x);
      r.push_back(NarrowedRadius(x, healthy, c.Depth, center, c.HalfLength) + (c.Noise > 0 ? noise(random) : 0.0));
    }
    const fc::StenosisMeasurement m = fc::MeasureStenosisOnProfile(s, r);
    std::printf("%-32s true %5.1f %%  measured %6.2f %%  at s = %6.2f (true %.1f)  r_min %.3f r_ref %.3f\n", c.Name,
      100 * c.Depth, m.PercentDiameterReduction, m.Abscissa, center, m.MinimumRadius, m.ReferenceRadius);
    FC_CHECK(m.Valid);
    FC_CHECK_NEAR(m.PercentDiameterReduction, 100 * c.Depth, 2.0);
    FC_CHECK_NEAR(m.Abscissa, center, 1.0);
  }
  // A healthy tapering vessel reads (almost) no stenosis.
  {
    std::vector<double> s, r;
    for (double x = 0; x <= 100.0; x += 0.5) { s.push_back(x); r.push_back(4.0 - 0.02 * x); }
    const fc::StenosisMeasurement m = fc::MeasureStenosisOnProfile(s, r);
    FC_CHECK(m.Valid);
    std::printf("healthy taper: %.3f %% at s = %.2f, r_min %.3f, proximal %.3f distal %.3f\n", m.PercentDiameterReduction, m.Abscissa, m.MinimumRadius, m.ProximalReferenceRadius, m.DistalReferenceRadius);
    FC_CHECK_NEAR(m.PercentDiameterReduction, 0.0, 0.5);
  }
  // On a centerline path: the narrowing sits in the second branch of a Y tree,
  // measured on EquivalentRadius and located by branch, point and abscissa.
  {
    fc::CenterlineResult tree = fctest::YTree(30.0, 2.0, 0.2);
    tree.Branches[2].Points = fctest::Segment(tree.Branches[0].Points.back(),
      tree.Branches[0].Points.back() + Eigen::Vector3d(40, 0, 0), 0.2);
    fctest::FillAttributes(tree.Branches[2], 1.6, 30.0);
    for (size_t i = 0; i < tree.Branches[2].Points.size(); ++i)
    {
      tree.Branches[2].EquivalentRadius[i] = NarrowedRadius(tree.Branches[2].Abscissa[i], 1.6, 0.55, 50.0, 2.5);
    }
    // A bogus dip in the inscribed radius must be ignored (EquivalentRadius wins).
    tree.Branches[1].Radius[40] = 0.1;
    const fc::StenosisMeasurement m = fc::MeasureStenosis(fc::BuildPathProfile(tree, fc::FirstOutletId + 1));
    std::printf("Y tree path to outlet 2: %.2f %% at abscissa %.2f, branch %d point %d, using %s\n",
      m.PercentDiameterReduction, m.Abscissa, m.BranchId, m.PointIndex, m.RadiusArrayName.c_str());
    FC_CHECK(m.Valid && m.RadiusArrayName == "EquivalentRadius");
    FC_CHECK(m.OutletId == fc::FirstOutletId + 1 && m.OutletName == "outlet 2");
    FC_CHECK_NEAR(m.PercentDiameterReduction, 55.0, 2.0);
    FC_CHECK_NEAR(m.Abscissa, 50.0, 0.5);
    FC_CHECK(m.BranchId == 2 && m.PointIndex == 100);
    FC_CHECK((m.Point - tree.Branches[2].Points[100]).norm() < 1e-12);

    // Without EquivalentRadius the inscribed Radius is used and says so.
    for (fc::CenterlineBranch& b : tree.Branches) { b.EquivalentRadius.clear(); }
    const fc::StenosisMeasurement inscribed = fc::MeasureStenosis(fc::BuildPathProfile(tree, fc::FirstOutletId));
    FC_CHECK(inscribed.RadiusArrayName == "Radius" && inscribed.BranchId == 1);
    // Without any radius: not valid, no crash.
    for (fc::CenterlineBranch& b : tree.Branches) { b.Radius.clear(); }
    const fc::StenosisMeasurement none = fc::MeasureStenosis(fc::BuildPathProfile(tree, fc::FirstOutletId));
    FC_CHECK(!none.Valid && none.RadiusArrayName.empty());
  }
  // Too short or degenerate profiles are not valid and do not fail.
  FC_CHECK(!fc::MeasureStenosisOnProfile({}, {}).Valid);
  FC_CHECK(!fc::MeasureStenosisOnProfile({ 0, 1, 2 }, { 0, 0, 0 }).Valid);
  return EXIT_SUCCESS;
}
