// Accuracy of the extracted centerline on a straight tube and a half torus
// with the exact Stokes pressure (p = -s): the paper's Tables 1-2, for both
// spline variants and both piece centers, plus noisy pressure.
#include "CenterlineExtraction.h"
#include "Errors.h"
#include "TestingMacros.h"
#include "Isobars/SyntheticVesselMesh.h"

#include <algorithm>
#include <string>
#include <vector>

namespace {

struct ErrorFigures {
  double Mean = 0, Max = 0;
  int Points = 0, Branches = 0;
};

ErrorFigures Measure(const fctest::SyntheticVessel& vessel, const fc::CenterlineParameters& parameters)
{
  const fc::CenterlineResult result = fc::ExtractCenterline(vessel.Mesh, vessel.Pressure, parameters);
  ErrorFigures figures;
  figures.Branches = static_cast<int>(result.Branches.size());
  for (const fc::CenterlineBranch& branch : result.Branches)
  {
    for (const Eigen::Vector3d& p : branch.Points)
    {
      const double e = vessel.AxisDistance(p);
      figures.Mean += e;
      figures.Max = std::max(figures.Max, e);
      ++figures.Points;
    }
  }
  figures.Mean /= std::max(1, figures.Points);
  return figures;
}

// Prints one table row per variant; returns false when the defaults miss the bounds.
bool Table(const char* name, const fctest::SyntheticVessel& vessel, const std::vector<int>& levels, bool checkBounds)
{
  const double r = vessel.Radius;
  std::printf("\n%s (R = %.2f mm): mean / max error of spline points, %% of R\n", name, r);
  std::printf("%-34s", "levels");
  for (int n : levels) std::printf("%16d", n);
  std::printf("\n");
  bool ok = true;
  const fc::LevelPlacement uniform = fc::LevelPlacement::Uniform;
  const struct { const char* Label; fc::CatmullRomVariant Variant; fc::IsobarCenter Center; fc::LevelPlacement Placement; } rows[] = {
    { "centripetal, area centroid", fc::CatmullRomVariant::Centripetal, fc::IsobarCenter::AreaCentroid, uniform },
    { "uniform, area centroid", fc::CatmullRomVariant::Uniform, fc::IsobarCenter::AreaCentroid, uniform },
    { "centripetal, mean of triangles", fc::CatmullRomVariant::Centripetal, fc::IsobarCenter::MeanTriangleCenter, uniform },
    { "uniform, mean of triangles (paper)", fc::CatmullRomVariant::Uniform, fc::IsobarCenter::MeanTriangleCenter, uniform },
    { "defaults (projected, arc-length)", fc::CatmullRomVariant::Centripetal, fc::IsobarCenter::ProjectedCentroid, fc::LevelPlacement::ArcLength },
  };
  for (const auto& row : rows)
  {
    std::printf("%-34s", row.Label);
    for (int n : levels)
    {
      fc::CenterlineParameters parameters;
      parameters.NumberOfLevels = n;
      parameters.Spline.Variant = row.Variant;
      parameters.Spline.Sampling = fc::SplineSampling::PerCurve; // the paper's 50 points per curve
      parameters.Spline.Samples = 50;
      parameters.Tree.Center = row.Center;
      parameters.Placement = row.Placement;
      const ErrorFigures e = Measure(vessel, parameters);
      std::printf("   %6.3f / %6.3f", 100 * e.Mean / r, 100 * e.Max / r);
      if (checkBounds && (&row == &rows[0] || &row == &rows[4]) && (e.Mean > 0.005 * r || e.Max > 0.02 * r || e.Branches != 1))
      {
        ok = false;
      }
    }
    std::printf("\n");
  }
  return ok;
}

} // namespace

int TestCenterlineAccuracy()
{
  const fctest::SyntheticVessel tube = fctest::StraightTube(2.0, 40.0, 8, 80);
  const fctest::SyntheticVessel torus = fctest::HalfTorus(2.0, 8.0, 8, 96);
  FC_CHECK(Table("straight tube 40 mm", tube, { 10, 20, 30, 40 }, true));
  FC_CHECK(Table("half torus, axis radius 8 mm", torus, { 15, 30, 60, 80 }, true));

  // Noisy pressure: isobars displaced by up to 0.1 R (|grad p| = 1).
  fctest::SyntheticVessel noisyTube = tube, noisyTorus = torus;
  fctest::AddPressureNoise(noisyTube, 0.1 * tube.Radius);
  fctest::AddPressureNoise(noisyTorus, 0.1 * torus.Radius);
  Table("straight tube, noise +-0.1 R in p", noisyTube, { 10, 20, 40 }, false);
  Table("half torus, noise +-0.1 R in p", noisyTorus, { 15, 30, 60 }, false);
  fc::CenterlineParameters defaults;
  const ErrorFigures noisy = Measure(noisyTorus, defaults);
  std::printf("noisy torus at the defaults: mean %.3f %% R, max %.3f %% R, %d branch(es)\n",
    100 * noisy.Mean / torus.Radius, 100 * noisy.Max / torus.Radius, noisy.Branches);
  FC_CHECK(noisy.Branches == 1);
  FC_CHECK(noisy.Mean < 0.05 * torus.Radius);
  FC_CHECK(noisy.Max < 0.2 * torus.Radius);

  // Arc-length levels that leave gaps wider than R' (one level every 10
  // radii): the first pass's levels join them, the outlet is reached, and a
  // progress line says so.
  fc::CenterlineParameters sparse;
  sparse.ArcLengthStepFactor = 10;
  std::vector<std::string> details;
  const fc::Progress progress([&](const std::string&, double, const std::string& detail) { details.push_back(detail); });
  const fc::CenterlineResult joined = fc::ExtractCenterline(tube.Mesh, tube.Pressure, sparse, progress);
  bool said = false;
  for (const std::string& detail : details) said = said || fctest::Contains(detail, "adding the first pass's levels");
  int joinedPaths = 0;
  for (const fc::CenterlineBranch& branch : joined.Branches) joinedPaths += branch.EndBoundaryId >= fc::FirstOutletId ? 1 : 0;
  std::printf("arc-length levels 10 R apart: %zu branch(es), %d reaching the outlet, fallback said: %d\n",
    joined.Branches.size(), joinedPaths, said ? 1 : 0);
  FC_CHECK(said && joinedPaths == 1);
  return EXIT_SUCCESS;
}

int main()
{
  return fctest::RunReportingExceptions(TestCenterlineAccuracy);
}
