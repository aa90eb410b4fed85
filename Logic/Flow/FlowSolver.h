#pragma once
// Steady incompressible flow through the lumen (paper section 3.2).
//
// Vertex-centred finite volumes on the median-dual cells of the tetrahedral
// mesh, velocity and pressure stored at the mesh points and linear inside each
// tetrahedron; a Rhie-Chow-type pressure-gradient-projection term couples
// pressure and velocity. Boundary conditions: velocity normal to the inlet
// (uniform or parabolic, scaled so the imposed flux is exactly U * A), no slip
// on the wall, p = 0 on the outlets (a traction-free outlet face, so the
// scheme conserves mass exactly).
//
// The coupled scheme eliminates the velocity: the momentum operator is
// factored once per outer iteration and the pressure Schur complement is
// solved by Krylov iterations preconditioned with a Stokes-Darcy operator
// (mass matrix at short wavelengths, a Darcy Laplacian of conductivity R^2/8mu
// at long ones, so long vessels need no more iterations than short ones).
// Navier-Stokes adds the convective term with streamline upwinding and
// iterates (Picard) until the pressure is steady.
#include "FlowField.h"
#include "FlowParameters.h"
#include "Progress.h"
#include "TetMesh.h"

namespace fc {

// Throws InputError for parameters out of range or a mesh without an inlet or
// an outlet, ComputeError when the iterations diverge or do not converge.
FlowField SolveFlow(const TetMesh& mesh, const FlowParameters& parameters, const Progress& progress = Progress());

} // namespace fc
