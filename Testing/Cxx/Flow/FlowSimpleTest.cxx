// The SIMPLE pressure-correction scheme converges to the coupled solution on
// the same discretisation: pressure drop within 1 %, the same mass balance,
// for Stokes flow and at Re = 50 (issue 2, "SIMPLE ... or a coupled solve —
// your choice, measured").
#include "FlowSolver.h"
#include "LumenMesher.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <cstdio>

namespace {

double PressureDrop(const fc::FlowField& flow)
{
  return flow.BoundaryMeanPressure.at(fc::InletId) - flow.BoundaryMeanPressure.at(fc::FirstOutletId);
}

int Compare(const fc::TetMesh& mesh, fc::FlowParameters parameters, const char* label)
{
  parameters.LinearScheme = fc::FlowParameters::Solver::Coupled;
  const fc::FlowField coupled = fc::SolveFlow(mesh, parameters);
  parameters.LinearScheme = fc::FlowParameters::Solver::Simple;
  parameters.MaxLinearIterations = 20000;
  const fc::FlowField simple = fc::SolveFlow(mesh, parameters);
  const double difference = (PressureDrop(simple) - PressureDrop(coupled)) / PressureDrop(coupled);
  double largest = 0, scale = 0;
  for (size_t i = 0; i < coupled.Pressure.size(); ++i)
  {
    largest = std::max(largest, std::fabs(simple.Pressure[i] - coupled.Pressure[i]));
    scale = std::max(scale, std::fabs(coupled.Pressure[i]));
  }
  std::printf("%s, %d tets: pressure drop coupled %.6g Pa (%d iterations), SIMPLE %.6g Pa (%d iterations), "
              "difference %+.2e, largest point difference %.2e of max |p|\n",
    label, mesh.NumberOfTetrahedra(), PressureDrop(coupled), coupled.LinearIterations, PressureDrop(simple),
    simple.LinearIterations, difference, largest / scale);
  FC_CHECK(std::fabs(difference) < 0.01);
  FC_CHECK(std::fabs(simple.Outflow() - simple.Inflow()) < 1e-3 * simple.Inflow());
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  fc::MeshParameters coarse;
  coarse.CellsAcrossDiameter = 6;
  const fc::TetMesh mesh = fc::MeshLumen(fc::MakeStraightTube(1.0, 5.0).Capped, coarse);
  fc::FlowParameters stokes;
  if (Compare(mesh, stokes, "Stokes") != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  fc::FlowParameters inertial;
  inertial.Reynolds = 50;
  return Compare(mesh, inertial, "Re = 50");
}
