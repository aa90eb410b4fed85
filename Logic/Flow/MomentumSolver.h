#pragma once
// The velocity solve of the coupled flow scheme: A u = f for the three
// velocity components at once, A the viscous operator with the rows of the
// prescribed velocities fixed (Stokes), or with convection too (Oseen, one
// per Picard iteration of Navier-Stokes).
#include "DualMeshOperators.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <memory>

namespace fc {

using StokesFactor = Eigen::SimplicialLDLT<DualMeshOperators::SparseMatrix>;

// x = A^-1 b for the three columns of b at once, from the factor of A.
DualMeshOperators::Field3 SolveColumns(const StokesFactor& factor, const DualMeshOperators::Field3& b);

// Stokes: the factor of the symmetric viscous operator, computed once by
// the caller. Navier-Stokes: a sparse LU of each Oseen operator; the Stokes
// factor as a BiCGSTAB preconditioner needed ~100 iterations per solve at
// Re = 100 (measured), slower than the LU.
class MomentumSolver {
public:
  explicit MomentumSolver(const StokesFactor& stokes);
  // From now on Solve uses this operator; throws ComputeError when it cannot be factored.
  void SetOseen(const DualMeshOperators::SparseMatrix& oseen);
  DualMeshOperators::Field3 Solve(const DualMeshOperators::Field3& rhs) const;

private:
  const StokesFactor& Stokes;
  std::unique_ptr<Eigen::SparseLU<DualMeshOperators::SparseMatrix>> LU;
};

} // namespace fc
