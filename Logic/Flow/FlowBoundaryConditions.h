#pragma once
// Boundary conditions and shared assembly pieces of the flow schemes
// (coupled and SIMPLE): which points carry a prescribed velocity, the inflow
// profile, boundary fluxes, and the convection operator.
#include "DualMeshOperators.h"
#include "FlowParameters.h"
#include "TetMesh.h"

#include <map>
#include <vector>

namespace fc {

struct PointRoles {
  std::vector<char> Dirichlet; // velocity prescribed (wall or inlet)
  std::vector<char> Outlet;    // on an outlet face (pressure level fixed there)
  DualMeshOperators::Field3 Velocity; // prescribed velocity at Dirichlet points, 0 elsewhere
  double InletArea = 0;
  double InletDiameter = 0;
  double ImposedSpeed = 0;     // mean inlet speed, mm/s
};

// Classifies points, builds the inflow (normal to the inlet, uniform or
// parabolic, scaled so the discrete inflow is exactly U * A). Throws InputError
// for a mesh without inlet or outlet faces.
PointRoles ClassifyPoints(const TetMesh& mesh, const FlowParameters& parameters);

// Flux of a point field through every boundary, positive out of the lumen.
std::map<int, double> BoundaryFluxes(const TetMesh& mesh, const DualMeshOperators::Field3& u);
// Area-weighted mean of a point field on every boundary.
std::map<int, double> BoundaryMeans(const TetMesh& mesh, const Eigen::VectorXd& values);

// Replaces the rows and columns of the given points by identity rows.
void ImposeIdentityRows(DualMeshOperators::SparseMatrix& matrix, const std::vector<char>& fixed);
void ZeroRows(DualMeshOperators::Field3& field, const std::vector<char>& rows);

// Galerkin convection with streamline upwinding for the advecting field beta
// (density in Pa per (mm/s)^2 per mm, i.e. 1e-6 rho), on the given pattern.
DualMeshOperators::SparseMatrix ConvectionMatrix(const DualMeshOperators& ops,
  const DualMeshOperators::SparseMatrix& pattern, const DualMeshOperators::Field3& beta, double density,
  double viscosity);

} // namespace fc
