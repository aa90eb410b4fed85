// Issue 13, item 2: open surfaces whose rims are not planar (clipped by hand,
// ragged segmentation ends). A marching-cubes tube, C-shaped tube or Y is
// opened one radius inside each end along a tilted plane, a warped cut or a
// saw-tooth; no endpoints are given (the open rims are the ends), default
// pipeline parameters (the self-intersection check on). One path per outlet,
// every point inside the lumen, each path end within R of a rim's centre,
// mean distance to the true axis <= 1 % of R away from the ends and junctions.
// Arguments: SHAPE (straight | torus | y) RIM (tilted | warped | sawtooth) ANGLE(degrees).
#include "BranchingPhantoms.h"
#include "MarchingCubesPhantoms.h"
#include "OpenEndPhantoms.h"
#include "PipelineAccuracy.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"
#include "VesselEnds.h"

#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  return fctest::RunReportingExceptions([&] {
    FC_CHECK(argc == 4);
    const std::string shape = argv[1];
    const std::string rim = argv[2];
    const double angle = std::atof(argv[3]);
    std::vector<Eigen::Vector3d> junctions;
    fc::Phantom source;
    if (shape == "straight") source = fc::MakeStraightTube(1.0, 12.0, 24);
    else if (shape == "torus") source = fc::MakeTorusTube(1.0, 5.0, M_PI, 24);
    else
    {
      source = fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 6.0, 6.0, 24);
      junctions = { { 0, 0, 6.0 } };
    }
    const double R = source.NominalRadius;
    fc::MarchingCubesOptions options;
    options.Spacing = 0.125 * R;
    options.Rotation = fc::RotationDegrees(angle, Eigen::Vector3d(0.3, 1.0, 0.2));
    const fc::MarchingCubesPhantom mc = fc::MakeMarchingCubesPhantom(source, options);
    for (Eigen::Vector3d& j : junctions) j = options.Rotation * j;
    const fc::RimShape rimShape = rim == "tilted" ? fc::RimShape::Tilted
      : rim == "warped"                           ? fc::RimShape::Warped
                                                  : fc::RimShape::SawTooth;
    const vtkSmartPointer<vtkPolyData> open = fc::OpenVesselEnds(mc, rimShape, 1.0);

    const std::vector<fc::VesselEnd> rims = fc::FindOpenEnds(open);
    FC_CHECK(rims.size() == mc.Vessel.Endpoints.size());
    fc::PipelineParameters parameters;
    parameters.Endpoints = fc::EndpointsFromEnds(rims);
    fc::FlowCenterlinePipeline pipeline;
    const fc::PipelineResult run = pipeline.Run(open, parameters);
    const fc::CenterlineResult& result = run.Centerline;

    const int outlets = static_cast<int>(rims.size()) - 1;
    const size_t outside = fc::FindPointsOutsideLumen(result, run.Mesh).size();
    // Away from the cuts: one radius inside the end, the rim's height, one more radius.
    const fctest::PhantomError e = fctest::MeasurePhantomError(result, mc.Vessel, junctions, 2.0 * R, 2.6 * R);
    std::printf("%s, %s rims, %.0f degrees: %lld triangles, %d paths / %d outlets, %zu points outside, "
                "error mean %.3f %% R, max %.3f %% R (%d points)\n",
      shape.c_str(), rim.c_str(), angle, static_cast<long long>(open->GetNumberOfPolys()), fctest::CountPaths(result),
      outlets, outside, 100 * e.Mean / R, 100 * e.Max / R, e.Points);
    FC_CHECK(fctest::CountPaths(result) == outlets);
    FC_CHECK(outside == 0);
    FC_CHECK(e.Points > 0);
    FC_CHECK(e.Mean <= 0.01 * R);
    for (const fc::Boundary& b : result.Boundaries)
    {
      if (b.Id < fc::FirstOutletId) continue;
      const std::vector<Eigen::Vector3d> path = result.PathPoints(b.Id);
      FC_CHECK(path.size() >= 2);
      for (const Eigen::Vector3d& q : { path.front(), path.back() })
      {
        double nearest = std::numeric_limits<double>::infinity();
        for (const fc::VesselEnd& end : rims) nearest = std::min(nearest, (end.Center - q).norm());
        std::printf("  path end %.3f R from the nearest rim centre\n", nearest / R);
        FC_CHECK(nearest <= 1.0 * R);
      }
    }
    return EXIT_SUCCESS;
  });
}
