// A symmetric Y bifurcation splits the flow equally (issue 2: within 2 %).
#include "BranchingPhantoms.h"
#include "FlowSolver.h"
#include "LumenMesher.h"
#include "TestingMacros.h"

#include <cstdio>

int main()
{
  const fc::Phantom y = fc::MakeYBifurcation();
  const fc::TetMesh mesh = fc::MeshLumen(y.Capped);
  const fc::FlowField flow = fc::SolveFlow(mesh, fc::FlowParameters());
  const double q1 = flow.BoundaryFlux.at(fc::FirstOutletId);
  const double q2 = flow.BoundaryFlux.at(fc::FirstOutletId + 1);
  const double split = q1 / (q1 + q2);
  std::printf("Y bifurcation, %d tets: outlet fluxes %.4g and %.4g mm^3/s (split %.2f %% / %.2f %%), "
              "mass imbalance %.1e, %d linear iterations\n",
    mesh.NumberOfTetrahedra(), q1, q2, 100 * split, 100 * (1 - split),
    std::fabs(flow.Outflow() - flow.Inflow()) / flow.Inflow(), flow.LinearIterations);
  FC_CHECK(std::fabs(split - 0.5) < 0.02 * 0.5);
  FC_CHECK(std::fabs(flow.Outflow() - flow.Inflow()) < 1e-3 * flow.Inflow());
  // Outlets are at p = 0 (traction-free): their mean pressure is small next to the drop.
  const double drop = flow.BoundaryMeanPressure.at(fc::InletId);
  FC_CHECK(drop > 0);
  FC_CHECK(std::fabs(flow.BoundaryMeanPressure.at(fc::FirstOutletId)) < 0.02 * drop);
  return EXIT_SUCCESS;
}
