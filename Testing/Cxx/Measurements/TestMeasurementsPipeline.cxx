// Measurements through the whole pipeline (surface -> flow -> centerline ->
// measurements) on phantoms with analytic answers, on a coarse mesh:
//   stenosis  70 % diameter reduction reads 70 % +- 5 %;
//   Y         a healthy bifurcation (calibre step at the junction) reads ~0 %;
//   helix     curvature R / (R^2 + c^2) and torsion c / (R^2 + c^2) within 5 %
//             at every point away from the ends;
//   torus     curvature 1 / bend radius within 5 % at every point away from
//             the ends, torsion within 5 % of the curvature of 0.
// Argument: stenosis | y | helix | torus.
#include "FlowCenterlinePipeline.h"
#include "BranchMeasurements.h"
#include "BranchingPhantoms.h"
#include "CurveGeometry.h"
#include "TubePhantoms.h"
#include "TestingMacros.h"

#include <cstring>

namespace {
fc::PipelineResult RunPipeline(const fc::Phantom& phantom, double cellsAcrossDiameter)
{
  fc::PipelineParameters parameters;
  parameters.Endpoints = phantom.Endpoints;
  parameters.Mesh.CellsAcrossDiameter = cellsAcrossDiameter;
  parameters.Mesh.MinimumCellsAcrossDiameter = std::min(parameters.Mesh.MinimumCellsAcrossDiameter, cellsAcrossDiameter);
  parameters.Mesh.CheckSelfIntersections = false; // analytic phantoms are clean
  fc::FlowCenterlinePipeline pipeline;
  return pipeline.Run(phantom.ClosedSurface, parameters);
}

// Curvature and torsion of the single branch, compared with the analytic
// values at every point away from the ends (1.5 fit windows, and at least two
// radii, in from each end: there the fit is one-sided and the cap is near),
// and the branch means. Torsion is compared as a fraction of the torsion, or
// of the curvature for a plane curve (torsion 0).
int CheckCurveGeometry(const fc::PipelineResult& result, double curvature, double torsion, double tolerance)
{
  FC_CHECK(result.Measurements.Branches.size() == 1);
  const fc::BranchMeasurements& m = result.Measurements.Branches[0];
  const fc::CenterlineBranch& branch = result.Centerline.Branches[0];
  const std::vector<double> s = fc::CumulativeArcLength(branch.Points);
  const double margin = std::max(1.5 * m.FitWindowHalfWidth, 2 * fc::BranchScaleRadius(branch));
  const double torsionScale = torsion > 0 ? torsion : curvature;
  double worstCurvature = 0, worstTorsion = 0, worstLocalCurvature = 0, worstLocalTorsion = 0;
  int count = 0;
  for (size_t i = 0; i < s.size(); ++i)
  {
    if (s[i] < margin || s[i] > s.back() - margin)
    {
      continue;
    }
    ++count;
    worstCurvature = std::max(worstCurvature, std::fabs(m.Curvature[i] - curvature) / curvature);
    worstTorsion = std::max(worstTorsion, std::fabs(m.Torsion[i] - torsion) / torsionScale);
    // Averaged over one fit window (of the points checked), for comparison
    // with the pointwise values.
    double sum = 0, curvatureSum = 0;
    int n = 0;
    for (size_t j = 0; j < s.size(); ++j)
    {
      if (std::fabs(s[j] - s[i]) <= m.FitWindowHalfWidth && s[j] >= margin && s[j] <= s.back() - margin)
      {
        sum += m.Torsion[j];
        curvatureSum += m.Curvature[j];
        ++n;
      }
    }
    worstLocalTorsion = std::max(worstLocalTorsion, std::fabs(sum / n - torsion) / torsionScale);
    worstLocalCurvature = std::max(worstLocalCurvature, std::fabs(curvatureSum / n - curvature) / curvature);
  }
  std::printf("fit window +/- %.2f mm, %d points checked (%.2f mm from each end)\n", m.FitWindowHalfWidth, count,
    margin);
  std::printf("curvature: mean %.5f /mm (true %.5f, error %.2f %%), worst error pointwise %.2f %%, over one window "
              "%.2f %%\n", m.MeanCurvature, curvature, 100 * std::fabs(m.MeanCurvature - curvature) / curvature,
    100 * worstCurvature, 100 * worstLocalCurvature);
  std::printf("torsion: mean %.5f /mm (true %.5f), worst error pointwise %.2f %%, over one window %.2f %% (%% of %s)\n",
    m.MeanTorsion, torsion, 100 * worstTorsion, 100 * worstLocalTorsion,
    torsion > 0 ? "the torsion" : "the curvature");
  FC_CHECK(count > 10);
  FC_CHECK_NEAR(m.MeanCurvature, curvature, tolerance * curvature);
  FC_CHECK_NEAR(m.MeanTorsion, torsion, tolerance * torsionScale);
  FC_CHECK(worstCurvature <= tolerance);
  FC_CHECK(worstTorsion <= tolerance);
  FC_CHECK(worstLocalCurvature <= tolerance);
  FC_CHECK(worstLocalTorsion <= tolerance);
  return EXIT_SUCCESS;
}
} // namespace

int main(int argc, char** argv)
{
  const std::string which = argc > 1 ? argv[1] : "stenosis";
  if (which == "stenosis")
  {
    const fc::Phantom phantom = fc::MakeStenosisTube(2.0, 30.0, 0.7, 8.0, 24);
    const fc::PipelineResult result = RunPipeline(phantom, 6);
    FC_CHECK(result.Measurements.Stenoses.size() == 1);
    const fc::StenosisMeasurement& m = result.Measurements.Stenoses[0];
    std::printf("stenosis phantom (70 %%): %.2f %% at z = %.2f (true 15), r_min %.3f (true 0.6), r_ref %.3f (true 2)\n",
      m.PercentDiameterReduction, m.Point.z(), m.MinimumRadius, m.ReferenceRadius);
    FC_CHECK(m.Valid);
    FC_CHECK_NEAR(m.PercentDiameterReduction, 70.0, 5.0);
    FC_CHECK_NEAR(m.Point.z(), 15.0, 1.0);
    return EXIT_SUCCESS;
  }
  if (which == "y")
  {
    const fc::Phantom phantom = fc::MakeYBifurcation(2.0, 1.6, M_PI / 3, 12.0, 12.0, 24);
    const fc::PipelineResult result = RunPipeline(phantom, argc > 2 ? std::atof(argv[2]) : 8);
    FC_CHECK(result.Measurements.Stenoses.size() == 2);
    for (const fc::StenosisMeasurement& m : result.Measurements.Stenoses)
    {
      std::printf("healthy Y, %s: %.2f %% (r_min %.3f, r_ref %.3f)\n", m.OutletName.c_str(), m.PercentDiameterReduction,
        m.MinimumRadius, m.ReferenceRadius);
      FC_CHECK(m.Valid);
      FC_CHECK(m.PercentDiameterReduction <= 5.0);
    }
    FC_CHECK(result.Measurements.Bifurcations.size() == 1);
    const fc::BifurcationMeasurements& b = result.Measurements.Bifurcations[0];
    for (const fc::BranchMeasurements& branch : result.Measurements.Branches)
    {
      std::printf("branch %d (parent %d): length %.2f from (%.2f, %.2f, %.2f) to (%.2f, %.2f, %.2f), curvature mean "
                  "%.4f max %.4f /mm\n", branch.BranchId, branch.ParentBranchId, branch.Length, branch.StartPoint.x(),
        branch.StartPoint.y(), branch.StartPoint.z(), branch.EndPoint.x(), branch.EndPoint.y(), branch.EndPoint.z(),
        branch.MeanCurvature, branch.MaxCurvature);
    }
    std::printf("Y angles: daughter-parent %.1f, %.1f (true 30), between daughters %.1f (true 60)\n",
      b.DaughterParentAngles[0], b.DaughterParentAngles[1], b.DaughterPairAngles[0]);
    FC_CHECK_NEAR(b.DaughterParentAngles[0], 30.0, 3.0);
    FC_CHECK_NEAR(b.DaughterParentAngles[1], 30.0, 3.0);
    FC_CHECK_NEAR(b.DaughterPairAngles[0], 60.0, 3.0);
    return EXIT_SUCCESS;
  }
  if (which == "helix")
  {
    // Helix radius R, rise c = pitch / 2 pi per radian.
    const double R = 6.0, pitch = 12.0, c = pitch / (2 * M_PI);
    const fc::Phantom phantom = fc::MakeHelixTube(1.5, R, pitch, 1.5, 24);
    const fc::PipelineResult result = RunPipeline(phantom, 6);
    const double curvature = R / (R * R + c * c), torsion = c / (R * R + c * c);
    return CheckCurveGeometry(result, curvature, torsion, 0.05);
  }
  if (which == "torus")
  {
    const fc::Phantom phantom = fc::MakeTorusTube(2.0, 10.0, M_PI, 24);
    const fc::PipelineResult result = RunPipeline(phantom, 6);
    // A plane curve: torsion 0, within 5 % of the curvature.
    return CheckCurveGeometry(result, 0.1, 0.0, 0.05);
  }
  std::fprintf(stderr, "unknown case %s\n", which.c_str());
  return EXIT_FAILURE;
}
