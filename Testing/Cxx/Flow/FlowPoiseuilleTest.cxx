// Hagen-Poiseuille flow in straight pipes the project generates (issue 2):
// pressure drop within 3 % of 8 mu L U / R^2 on the default mesh, axial speed on
// the axis within 5 % of 2U away from the ends, outflow = inflow within 0.1 %,
// and the same mass balance at Re = 100.
#include "FlowSolver.h"
#include "LumenMesher.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <cstdio>

namespace {

struct PipeResult {
  double PressureDropError = 0; // relative to 8 mu L U / R^2
  double AxisSpeedError = 0;    // largest relative deviation from 2U on the axis
  double MassImbalance = 0;     // |outflow - inflow| / inflow
  int AxisSamples = 0;
};

fc::TetMesh MeshPipe(double length)
{
  return fc::MeshLumen(fc::MakeStraightTube(1.0, length).Capped);
}

PipeResult SolvePipe(const fc::TetMesh& mesh, double length, const fc::FlowParameters& parameters)
{
  const double radius = 1.0;
  const fc::FlowField flow = fc::SolveFlow(mesh, parameters);

  PipeResult result;
  const double U = flow.InletSpeed;
  const double expectedDrop = 8 * parameters.Viscosity * length * U / (radius * radius);
  const double drop = flow.BoundaryMeanPressure.at(fc::InletId) - flow.BoundaryMeanPressure.at(fc::FirstOutletId);
  result.PressureDropError = (drop - expectedDrop) / expectedDrop;
  // Axis speed away from the entrance and exit regions (2 diameters).
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    const Eigen::Vector3d& x = mesh.Points[i];
    if (x.head<2>().norm() < 0.05 * radius && x.z() > 4 * radius && x.z() < length - 4 * radius)
    {
      const double error = std::fabs(flow.Velocity[i].z() - 2 * U) / (2 * U);
      result.AxisSpeedError = std::max(result.AxisSpeedError, error);
      ++result.AxisSamples;
    }
  }
  result.MassImbalance = std::fabs(flow.Outflow() - flow.Inflow()) / flow.Inflow();
  std::printf("L = %4.0f mm, %6d tets, %s: pressure drop %+.2f %%, axis speed max error %.2f %% (%d points), "
              "mass imbalance %.1e, Re %.1f, %d outer / %d linear iterations\n",
    length, mesh.NumberOfTetrahedra(),
    parameters.Profile == fc::FlowParameters::InletProfile::Parabolic ? "parabolic inlet" : "uniform inlet",
    100 * result.PressureDropError, 100 * result.AxisSpeedError, result.AxisSamples, result.MassImbalance,
    flow.ReynoldsNumber, flow.OuterIterations, flow.LinearIterations);
  return result;
}

} // namespace

int main()
{
  // Parabolic inflow: fully developed from the start, so the whole pipe is Poiseuille.
  fc::FlowParameters developed;
  developed.Profile = fc::FlowParameters::InletProfile::Parabolic;
  // Uniform (plug) inflow, as the paper prescribes: the profile develops within
  // about a diameter, which adds an entrance loss of a few % of a 40 R pipe.
  const fc::FlowParameters plug;
  for (double length : { 10.0, 40.0 })
  {
    const fc::TetMesh mesh = MeshPipe(length);
    const PipeResult r = SolvePipe(mesh, length, developed);
    FC_CHECK(std::fabs(r.PressureDropError) < 0.03);
    FC_CHECK(r.AxisSamples > 0);
    FC_CHECK(r.AxisSpeedError < 0.05);
    FC_CHECK(r.MassImbalance < 1e-3);
    if (length == 40.0)
    {
      const PipeResult u = SolvePipe(mesh, length, plug);
      FC_CHECK(std::fabs(u.PressureDropError) < 0.03);
      FC_CHECK(u.AxisSpeedError < 0.05);
      FC_CHECK(u.MassImbalance < 1e-3);
    }
  }

  // Navier-Stokes at Re = 100: the Picard iterations converge and mass is
  // conserved as in Stokes flow; inertia lengthens the entrance region
  // (~0.06 Re D = 12 mm), so the drop exceeds Poiseuille's.
  fc::FlowParameters inertial;
  inertial.Reynolds = 100;
  inertial.Profile = fc::FlowParameters::InletProfile::Parabolic;
  const fc::TetMesh mesh = MeshPipe(20.0);
  const PipeResult ns = SolvePipe(mesh, 20.0, inertial);
  FC_CHECK(ns.MassImbalance < 1e-3);
  // A fully developed inflow stays developed: Poiseuille holds at any Re.
  FC_CHECK(std::fabs(ns.PressureDropError) < 0.03);
  FC_CHECK(ns.AxisSpeedError < 0.05);
  return EXIT_SUCCESS;
}
