// Real data (issue 2): the closed VMTK aorta, cut at its three ends, converges;
// the pressure falls from the inlet to the outlets with no interior extremum
// beyond the solver tolerance (Stokes pressure is harmonic); both outlets carry flow.
#include "BoundaryCutter.h"
#include "FlowSolver.h"
#include "LumenMesher.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"

#include <algorithm>
#include <cstdio>

int main()
{
  const std::string path = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  FC_REQUIRE_SHARED_DATA(path);
  const std::vector<Eigen::Vector3d> endpoints = { { 221.48, 181.08, 22.50 }, { 235.55, 98.44, 30.27 },
    { 209.18, 100.82, 33.00 } };
  const fc::CappedSurface capped = fc::CutAndCapBoundaries(fc::ReadSurface(path), endpoints);
  const fc::TetMesh mesh = fc::MeshLumen(capped);
  const fc::FlowField flow = fc::SolveFlow(mesh, fc::FlowParameters());

  const double inflow = flow.Inflow();
  const double q1 = flow.BoundaryFlux.at(fc::FirstOutletId), q2 = flow.BoundaryFlux.at(fc::FirstOutletId + 1);
  std::printf("aorta: %d tets, inflow %.4g mm^3/s, outlets %.1f %% / %.1f %%, mass imbalance %.1e, "
              "inlet %.4g Pa, outlets %.3g / %.3g Pa, %d linear iterations\n",
    mesh.NumberOfTetrahedra(), inflow, 100 * q1 / inflow, 100 * q2 / inflow,
    std::fabs(flow.Outflow() - inflow) / inflow, flow.BoundaryMeanPressure.at(fc::InletId),
    flow.BoundaryMeanPressure.at(fc::FirstOutletId), flow.BoundaryMeanPressure.at(fc::FirstOutletId + 1),
    flow.LinearIterations);
  FC_CHECK(q1 > 0.1 * inflow && q2 > 0.1 * inflow);
  FC_CHECK(std::fabs(flow.Outflow() - inflow) < 1e-3 * inflow);

  // Pressure falls from the inlet to the outlets.
  const double inletPressure = flow.BoundaryMeanPressure.at(fc::InletId);
  FC_CHECK(inletPressure > flow.BoundaryMeanPressure.at(fc::FirstOutletId));
  FC_CHECK(inletPressure > flow.BoundaryMeanPressure.at(fc::FirstOutletId + 1));
  // No interior extremum: interior points stay within the range on the boundary.
  std::vector<char> onBoundary(mesh.NumberOfPoints(), 0);
  for (const auto& face : mesh.Faces)
  {
    onBoundary[face[0]] = onBoundary[face[1]] = onBoundary[face[2]] = 1;
  }
  double boundaryMin = 1e300, boundaryMax = -1e300, interiorMin = 1e300, interiorMax = -1e300;
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    double& low = onBoundary[i] ? boundaryMin : interiorMin;
    double& high = onBoundary[i] ? boundaryMax : interiorMax;
    low = std::min(low, flow.Pressure[i]);
    high = std::max(high, flow.Pressure[i]);
  }
  const double tolerance = 1e-3 * (boundaryMax - boundaryMin);
  std::printf("boundary pressure [%.4g, %.4g] Pa, interior [%.4g, %.4g] Pa\n", boundaryMin, boundaryMax,
    interiorMin, interiorMax);
  FC_CHECK(interiorMax <= boundaryMax + tolerance);
  FC_CHECK(interiorMin >= boundaryMin - tolerance);
  return EXIT_SUCCESS;
}
