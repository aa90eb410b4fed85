// Acceptance: aorta-segmentation.nrrd with --auto-endpoints gives two paths,
// the inlet at the top of the aorta. The labelmap's physical space is LPS with
// direction (-1, -1, 1), so the top (largest y in VMTK's RAS surface) is the
// smallest y here; the run must also agree with VMTK's centerline (negated
// x, y) to within a radius.
#include "FlowCenterlinePipeline.h"
#include "TestingMacros.h"
#include "VesselInput.h"

int main()
{
  const std::string labelmap = fctest::SharedDataFile("vmtk/aorta-segmentation.nrrd");
  FC_REQUIRE_SHARED_DATA(labelmap);
  fc::VesselInputOptions automatic;
  automatic.AutoEndpoints = true;
  const fc::VesselInput input = fc::ReadVesselInput(labelmap, automatic);
  FC_CHECK(input.Endpoints.size() == 3);
  fc::PipelineParameters parameters;
  parameters.Endpoints = input.Endpoints;
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult result = pipeline.Run(input.Surface, parameters);
  const fc::CenterlineResult& centerline = result.Centerline;
  FC_CHECK(centerline.Boundaries.size() == 3);
  double lowestY = 1e300;
  std::vector<std::vector<Eigen::Vector3d>> paths;
  for (size_t k = 1; k < centerline.Boundaries.size(); ++k)
  {
    paths.push_back(centerline.PathPoints(centerline.Boundaries[k].Id));
    FC_CHECK(paths.back().size() > 10);
    for (const Eigen::Vector3d& p : paths.back())
    {
      lowestY = std::min(lowestY, p[1]);
    }
  }
  FC_CHECK(paths.size() == 2);
  const Eigen::Vector3d start = paths[0].front();
  std::printf("paths start at (%.2f, %.2f, %.2f); smallest y on the paths %.2f; ends (%.2f, %.2f, %.2f) and (%.2f, %.2f, %.2f)\n",
    start[0], start[1], start[2], lowestY, paths[0].back()[0], paths[0].back()[1], paths[0].back()[2], paths[1].back()[0],
    paths[1].back()[1], paths[1].back()[2]);
  // The inlet is the top: its y is the smallest (LPS) of every path point,
  // within a few mm, and the outlets are far below it.
  FC_CHECK(start[1] < lowestY + 3.0);
  FC_CHECK(paths[0].back()[1] > start[1] + 60 && paths[1].back()[1] > start[1] + 60);
  FC_CHECK((start - Eigen::Vector3d(-221.48, -181.08, 22.50)).norm() < 8.0);
  return EXIT_SUCCESS;
}
