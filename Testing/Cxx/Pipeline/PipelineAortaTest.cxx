// Issue 3 acceptance on real data: the VMTK aorta through the whole pipeline
// at the defaults gives two paths whose mean distance from VMTK's reference
// centerline is at most 5 % of the reference's mean radius away from the ends
// (two mean radii at each end: the codes end differently at the caps),
// covering at least 98 % of the reference's length, every point inside the
// lumen, with one branch node.
#include "FlowCenterlinePipeline.h"
#include "PipelineAccuracy.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"

int TestPipelineAorta()
{
  const std::string surfacePath = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  const std::string referencePath = fctest::SharedDataFile("vmtk/aorta-centerline.vtp");
  FC_REQUIRE_SHARED_DATA(surfacePath);
  FC_REQUIRE_SHARED_DATA(referencePath);
  const fctest::ReferenceCenterline reference = fctest::ReadReferenceCenterline(referencePath);
  FC_CHECK(reference.Lines.size() == 2);
  FC_CHECK(reference.MeanRadius > 0);

  fc::PipelineParameters parameters;
  parameters.Endpoints = { { 221.48, 181.08, 22.50 }, { 235.55, 98.44, 30.27 }, { 209.18, 100.82, 33.00 } };
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult run = pipeline.Run(fc::ReadSurface(surfacePath), parameters);
  const fc::CenterlineResult& result = run.Centerline;
  for (const auto& [stage, seconds] : run.StageSeconds) std::printf("%s %.2f s; ", stage.c_str(), seconds);
  std::printf("\n%d tets, %zu branches, %d paths, %d branch node(s); reference mean radius %.3f mm\n",
    run.Mesh.NumberOfTetrahedra(), result.Branches.size(), fctest::CountPaths(result), fctest::CountSplits(result),
    reference.MeanRadius);
  FC_CHECK(fctest::CountPaths(result) == 2);
  FC_CHECK(fctest::CountSplits(result) == 1);

  const double bound = 0.05 * reference.MeanRadius;
  std::vector<fctest::Polyline> used;
  for (size_t k = 0; k < reference.Lines.size(); ++k)
  {
    const fctest::Polyline path = fctest::NearestPath(result, reference.Lines[k]);
    FC_CHECK(!path.empty());
    for (const fctest::Polyline& other : used) FC_CHECK(other.back() != path.back()); // one path per reference line
    used.push_back(path);
    const fctest::PathComparison c = fctest::ComparePath(reference.Lines[k], path, 2 * reference.MeanRadius);
    std::printf("reference line %zu (%.1f mm) vs our path (%.1f mm): mean distance %.3f mm = %.2f %% of R "
                "(bound %.3f mm), max %.3f mm, coverage %.1f %%\n",
      k, c.ReferenceLength, c.PathLength, c.MeanDistance, 100 * c.MeanDistance / reference.MeanRadius, bound,
      c.MaxDistance, 100 * c.Coverage);
    FC_CHECK(c.MeanDistance <= bound);
    FC_CHECK(c.Coverage >= 0.98);
  }
  const std::vector<fc::PointOutsideLumen> outside = fc::FindPointsOutsideLumen(result, run.Mesh);
  for (const fc::PointOutsideLumen& p : outside)
  {
    std::printf("outside the lumen: branch %d point %d at (%.2f, %.2f, %.2f)\n", p.Branch, p.Point, p.Position.x(),
      p.Position.y(), p.Position.z());
  }
  FC_CHECK(outside.empty());
  return EXIT_SUCCESS;
}

int main()
{
  return fctest::RunReportingExceptions(TestPipelineAorta);
}
