// Parameters out of range and meshes without an inlet or an outlet are refused
// with an InputError before any work is done.
#include "Errors.h"
#include "FlowSolver.h"
#include "LumenMesher.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <cmath>
#include <vector>

int main()
{
  const fc::Phantom pipe = fc::MakeStraightTube(1.0, 5.0);
  const fc::TetMesh mesh = fc::MeshLumen(pipe.Capped);

  // Each parameter out of range, one at a time.
  std::vector<fc::FlowParameters> bad(5);
  bad[0].Viscosity = 0;
  bad[1].Density = -1;
  bad[2].InletSpeed = NAN;
  bad[3].Reynolds = 1e6;
  bad[4].MaxIterations = 0;
  for (const fc::FlowParameters& parameters : bad)
  {
    FC_CHECK_THROWS(fc::SolveFlow(mesh, parameters), fc::InputError);
  }

  fc::TetMesh noOutlet = mesh;
  for (int& id : noOutlet.FaceBoundaryIds)
  {
    id = id >= fc::FirstOutletId ? fc::WallId : id;
  }
  FC_CHECK_THROWS(fc::SolveFlow(noOutlet, fc::FlowParameters()), fc::InputError);
  fc::TetMesh noInlet = mesh;
  for (int& id : noInlet.FaceBoundaryIds)
  {
    id = id == fc::InletId ? fc::WallId : id;
  }
  FC_CHECK_THROWS(fc::SolveFlow(noInlet, fc::FlowParameters()), fc::InputError);

  // An iteration limit too small to converge is a ComputeError, not a wrong answer.
  fc::FlowParameters starved;
  starved.MaxLinearIterations = 2;
  FC_CHECK_THROWS(fc::SolveFlow(mesh, starved), fc::ComputeError);
  return EXIT_SUCCESS;
}
