// Issue 13, item 1: closed surfaces whose vessel ends are already flat, as
// marching cubes or a Slicer segmentation cropped by the image box gives
// them. Tubes and branches (straight, C-shaped, Y, trifurcation, 70 %
// stenosis) are sampled on grids of several spacings, turned 0, 20 or 45
// degrees against the vessel so that the grid-aligned end planes are oblique
// to the axis, with and without wall noise; endpoints at the end centres or
// found by FindClosedSurfaceEnds. Default pipeline parameters (no flags). The
// issue's acceptance: one path per outlet, every point inside the lumen, each
// path end within 0.25 R of its end's plane (nothing cut away) and within R
// of the end's centre, mean distance to the true axis <= 1 % of R (3 % with
// noise of 5-7 % of R) away from the ends and junctions.
// Arguments: SHAPE (straight | torus | y | trifurcation | stenosis)
// SPACING/R ANGLE(degrees) NOISE/R ENDPOINTS (given | auto).
#include "BranchingPhantoms.h"
#include "Errors.h"
#include "MarchingCubesPhantoms.h"
#include "PipelineAccuracy.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"
#include "VesselEnds.h"
#include "VesselInput.h"

#include <cstdlib>
#include <string>

namespace {

fc::Phantom MakeSource(const std::string& shape, std::vector<Eigen::Vector3d>& junctions)
{
  constexpr int resolution = 24; // only the analytic centerline is used
  if (shape == "straight") return fc::MakeStraightTube(1.0, 12.0, resolution);
  if (shape == "torus") return fc::MakeTorusTube(1.0, 5.0, M_PI, resolution);
  if (shape == "stenosis") return fc::MakeStenosisTube(1.0, 12.0, 0.7, 4.0, resolution);
  junctions = { { 0, 0, 6.0 } };
  if (shape == "y") return fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 6.0, 6.0, resolution);
  if (shape == "trifurcation") return fc::MakeTrifurcation(1.0, { 0.8, 0.6, 0.5 }, 6.0, 6.0, resolution);
  throw fc::InputError("unknown shape " + shape);
}

} // namespace

int main(int argc, char* argv[])
{
  return fctest::RunReportingExceptions([&] {
    FC_CHECK(argc == 6);
    const std::string shape = argv[1];
    const double spacing = std::atof(argv[2]);
    const double angle = std::atof(argv[3]);
    const double noise = std::atof(argv[4]);
    const bool autoEndpoints = std::string(argv[5]) == "auto";
    std::vector<Eigen::Vector3d> junctions;
    const fc::Phantom source = MakeSource(shape, junctions);
    const double R = source.NominalRadius;

    fc::MarchingCubesOptions options;
    options.Spacing = spacing * R;
    // About an axis off every grid axis, so that the end planes tilt both ways.
    options.Rotation = fc::RotationDegrees(angle, Eigen::Vector3d(0.3, 1.0, 0.2));
    options.NoiseSigma = noise * R;
    options.Seed = 13;
    const fc::MarchingCubesPhantom mc = fc::MakeMarchingCubesPhantom(source, options);
    const fc::Phantom& vessel = mc.Vessel;
    for (Eigen::Vector3d& j : junctions) j = options.Rotation * j;

    // As extract and the Slicer module take it: ResolveEndpoints finds the
    // ends (or takes the given points) and drops the specks that a rough
    // wall leaves loose on the grid.
    fc::VesselInputOptions inputOptions;
    inputOptions.AutoEndpoints = autoEndpoints;
    if (!autoEndpoints)
    {
      inputOptions.Inlet = vessel.Endpoints.front();
      inputOptions.Outlets.assign(vessel.Endpoints.begin() + 1, vessel.Endpoints.end());
    }
    const fc::VesselInput input = fc::ResolveEndpoints(vessel.ClosedSurface, inputOptions, "marching-cubes phantom");
    for (const std::string& note : input.Notes) std::printf("  note: %s\n", note.c_str());
    FC_CHECK(input.Endpoints.size() == vessel.Endpoints.size());
    fc::PipelineParameters parameters;
    parameters.Endpoints = input.Endpoints;
    fc::FlowCenterlinePipeline pipeline;
    const fc::PipelineResult run = pipeline.Run(input.Surface, parameters);
    const fc::CenterlineResult& result = run.Centerline;

    const int outlets = static_cast<int>(vessel.Endpoints.size()) - 1;
    const std::vector<fc::PointOutsideLumen> outsidePoints = fc::FindPointsOutsideLumen(result, run.Mesh);
    const size_t outside = outsidePoints.size();
    for (const fc::PointOutsideLumen& p : outsidePoints)
    {
      std::printf("  outside: branch %d point %d of %zu at (%.4f, %.4f, %.4f)\n", p.Branch, p.Point,
        result.Branches[p.Branch].Points.size(), p.Position.x(), p.Position.y(), p.Position.z());
    }
    const fctest::PhantomError e = fctest::MeasurePhantomError(result, vessel, junctions, 2.0 * R, 1.0 * R);
    std::printf("%s, spacing %.3f R, %.0f degrees, noise %.2f R, %s endpoints: %lld triangles, %d paths / %d outlets, "
                "%zu points outside, error mean %.3f %% R, max %.3f %% R (%d points)\n",
      shape.c_str(), spacing, angle, noise, autoEndpoints ? "auto" : "given",
      static_cast<long long>(vessel.ClosedSurface->GetNumberOfPolys()), fctest::CountPaths(result), outlets, outside,
      100 * e.Mean / R, 100 * e.Max / R, e.Points);
    FC_CHECK(fctest::CountPaths(result) == outlets);
    FC_CHECK(outside == 0);
    FC_CHECK(e.Points > 0);
    // The rough wall (bumps 0.35-0.6 R wide) moves the lumen's own centre
    // (the centroid of its cross-sections) about 1 % of R off the analytic axis.
    FC_CHECK(e.Mean <= (noise > 0 ? 0.03 : 0.01) * R);

    // Every path end lies on a flat end: within 0.25 R of its plane and
    // within R of where the axis meets it; together they reach every end.
    std::vector<bool> reached(vessel.Endpoints.size(), false);
    auto checkEnd = [&](const Eigen::Vector3d& q) {
      size_t nearest = 0;
      for (size_t k = 1; k < vessel.Endpoints.size(); ++k)
      {
        if ((vessel.Endpoints[k] - q).norm() < (vessel.Endpoints[nearest] - q).norm()) nearest = k;
      }
      const double toPlane = std::fabs((q - vessel.Endpoints[nearest]).dot(mc.EndNormals[nearest]));
      const double toCentre = (q - vessel.Endpoints[nearest]).norm();
      std::printf("  path end %zu: %.3f R from the end plane, %.3f R from the axis end\n", nearest, toPlane / R, toCentre / R);
      FC_CHECK(toPlane <= 0.25 * R);
      FC_CHECK(toCentre <= 1.0 * R);
      reached[nearest] = true;
      return EXIT_SUCCESS;
    };
    for (const fc::Boundary& b : result.Boundaries)
    {
      if (b.Id < fc::FirstOutletId) continue;
      const std::vector<Eigen::Vector3d> path = result.PathPoints(b.Id);
      FC_CHECK(path.size() >= 2);
      if (checkEnd(path.front()) != EXIT_SUCCESS || checkEnd(path.back()) != EXIT_SUCCESS) return EXIT_FAILURE;
    }
    FC_CHECK(std::find(reached.begin(), reached.end(), false) == reached.end());
    return EXIT_SUCCESS;
  });
}
