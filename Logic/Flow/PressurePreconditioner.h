#pragma once
// The preconditioner of the pressure (Schur complement) iterations:
// M^-1 r = D^-1 r + mu r / V, D a Darcy operator with the conductivity
// R^2 / (8 mu) of the vessel each tetrahedron lies in (R its local radius),
// for which a pipe's mean speed is conductivity x pressure gradient, solved
// on aggregates of points (its smooth part, the axial pressure drop, is what
// matters); SIMPLE uses its pressure-correction operator instead, solved on
// every point. Pressure levels at outlet points are fixed (zero rows).
#include "DualMeshOperators.h"
#include "FlowBoundaryConditions.h"
#include "FlowParameters.h"
#include "MomentumSolver.h"

#include <Eigen/Core>

#include <vector>

namespace fc {

// Aggregates of the non-outlet points: the cells of a uniform grid. The
// Darcy operator is solved on them (piecewise constant, the Galerkin
// product P^T A P), a fixed SPD operator, so CG stays valid.
class PressureAggregates {
public:
  PressureAggregates() = default;
  PressureAggregates(const TetMesh& mesh, const std::vector<char>& excluded, double size);
  DualMeshOperators::SparseMatrix Restrict(const DualMeshOperators::SparseMatrix& a) const; // P^T A P
  Eigen::VectorXd Restrict(const Eigen::VectorXd& r) const;                                 // P^T r
  Eigen::VectorXd Prolong(const Eigen::VectorXd& coarse) const;                             // P z

private:
  std::vector<int> Aggregate; // per point, -1 for excluded points
  int Count = 0;
};

class PressurePreconditioner {
public:
  // Assembles and factors the operator. laplacian: the mesh's plain
  // Laplacian (the momentum diagonal for SIMPLE, the adjacency for the
  // local radius).
  PressurePreconditioner(const TetMesh& mesh, const DualMeshOperators& ops,
    const DualMeshOperators::SparseMatrix& laplacian, const PointRoles& roles, const FlowParameters& parameters);
  bool Factored() const;
  Eigen::VectorXd Apply(const Eigen::VectorXd& r) const;

private:
  bool Simple = false;
  double Viscosity = 0;
  std::vector<char> Outlet;
  Eigen::VectorXd ControlVolumes;
  PressureAggregates Aggregates;
  StokesFactor Factor; // an LDL^T of the (aggregated) operator
};

} // namespace fc
