#pragma once
// The pressure operator of the coupled scheme: S p = div(A^-1 grad p) + the
// stabilisation term, A the momentum operator (MomentumSolver), with the
// rows of prescribed velocities fixed. The Krylov loops apply it once per
// iteration; it is where the flow stage spends its time.
#include "DualMeshOperators.h"
#include "MomentumSolver.h"

#include <Eigen/Core>

#include <vector>

namespace fc {

class SchurComplementOperator {
public:
  // Stabilisation tau_T = factor h^2 / mu, with h = 2 sqrt(6) * inradius (the
  // edge length of a regular tetrahedron): slivers get a small tau, so they
  // cannot dominate the pressure operator and stall the iterations.
  SchurComplementOperator(const DualMeshOperators& ops, const MomentumSolver& momentum,
    const std::vector<char>& dirichlet, double stabilizationFactor, double viscosity);
  Eigen::VectorXd Apply(const Eigen::VectorXd& p) const;

private:
  const DualMeshOperators& Ops;
  const MomentumSolver& Momentum;
  const std::vector<char>& Dirichlet;
  std::vector<double> Tau;
};

} // namespace fc
