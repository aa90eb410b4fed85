// The paper's Tables 1 and 2 through the whole pipeline (TetGen mesh, Stokes
// flow): mean and largest error of the spline points (nearest distance to the
// analytic centerline, % of R) on a straight tube at 10/20/30/40 levels and a
// half torus at 15/30/60/80, for the paper's variant (uniform levels, mean of
// triangle centers, uniform Catmull-Rom, 50 points per curve) and ours; then
// the defaults, asserted: mean <= 0.5 % of R, largest <= 2 %.
#include "CenterlineExtraction.h"
#include "PipelineAccuracy.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

namespace {

fctest::PhantomError Measure(const fc::PipelineResult& flow, const fc::Phantom& phantom, const fc::CenterlineParameters& parameters)
{
  fc::CenterlineResult result = fc::ExtractCenterline(flow.Mesh, flow.Flow.Pressure, parameters);
  return fctest::MeasurePhantomError(result, phantom, {}, 0);
}

struct Row {
  const char* Label;
  fc::LevelPlacement Placement;
  fc::IsobarCenter Center;
  fc::CatmullRomVariant Variant;
};

// Prints the table; returns whether the defaults meet the bounds.
bool Table(const char* name, const fc::Phantom& phantom, const std::vector<int>& levels)
{
  fc::PipelineParameters parameters;
  parameters.Endpoints = phantom.Endpoints;
  parameters.Mesh.CellsAcrossDiameter = 6;
  parameters.Mesh.MinimumCellsAcrossDiameter = 2;
  parameters.Mesh.CheckSelfIntersections = false;
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult flow = pipeline.RunFlow(phantom.ClosedSurface, parameters);
  const double r = phantom.NominalRadius;
  std::printf("\n%s, %d tets: mean / max error of the spline points, %% of R\n%-44s", name, flow.Mesh.NumberOfTetrahedra(), "levels");
  for (int n : levels) std::printf("%16d", n);
  std::printf("\n");
  const Row rows[] = {
    { "paper: uniform levels, mean of tris, uniform", fc::LevelPlacement::Uniform, fc::IsobarCenter::MeanTriangleCenter, fc::CatmullRomVariant::Uniform },
    { "uniform levels, area centroid, uniform", fc::LevelPlacement::Uniform, fc::IsobarCenter::AreaCentroid, fc::CatmullRomVariant::Uniform },
    { "uniform levels, area centroid, centripetal", fc::LevelPlacement::Uniform, fc::IsobarCenter::AreaCentroid, fc::CatmullRomVariant::Centripetal },
    { "arc-length levels, mean of tris, uniform", fc::LevelPlacement::ArcLength, fc::IsobarCenter::MeanTriangleCenter, fc::CatmullRomVariant::Uniform },
    { "arc-length, area centroid, centripetal", fc::LevelPlacement::ArcLength, fc::IsobarCenter::AreaCentroid, fc::CatmullRomVariant::Centripetal },
  };
  for (const Row& row : rows)
  {
    std::printf("%-44s", row.Label);
    for (int n : levels)
    {
      fc::CenterlineParameters p;
      p.NumberOfLevels = n;
      p.Placement = row.Placement;
      p.Tree.Center = row.Center;
      p.Spline.Variant = row.Variant;
      p.Spline.Sampling = fc::SplineSampling::PerCurve; // the paper's 50 points
      p.Spline.Samples = 50;
      const fctest::PhantomError e = Measure(flow, phantom, p);
      std::printf("   %6.3f / %6.3f", 100 * e.Mean / r, 100 * e.Max / r);
    }
    std::printf("\n");
  }
  const fctest::PhantomError e = Measure(flow, phantom, fc::CenterlineParameters());
  std::printf("defaults (automatic levels, arc-length, projected centroid, centripetal, 10 points a segment): "
              "mean %.3f %% R, max %.3f %% R over %d points\n", 100 * e.Mean / r, 100 * e.Max / r, e.Points);
  return e.Points > 0 && e.Mean <= 0.005 * r && e.Max <= 0.02 * r;
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions([&] {
    FC_CHECK(Table("straight tube R 1, length 10", fc::MakeStraightTube(1.0, 10.0, 24), { 10, 20, 30, 40 }));
    FC_CHECK(Table("half torus R 1, bend radius 4", fc::MakeTorusTube(1.0, 4.0, M_PI, 24), { 15, 30, 60, 80 }));
    return EXIT_SUCCESS;
  });
}
