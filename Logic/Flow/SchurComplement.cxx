#include "SchurComplement.h"
#include "FlowBoundaryConditions.h"

#include <cmath>
#include <exception>
#include <future>

namespace fc {

using Field3 = DualMeshOperators::Field3;

SchurComplementOperator::SchurComplementOperator(const DualMeshOperators& ops, const MomentumSolver& momentum,
  const std::vector<char>& dirichlet, double stabilizationFactor, double viscosity)
  : Ops(ops)
  , Momentum(momentum)
  , Dirichlet(dirichlet)
  , Tau(ops.NumberOfTetrahedra())
{
  for (int t = 0; t < ops.NumberOfTetrahedra(); ++t)
  {
    const double h = 2 * std::sqrt(6.0) * ops.Inradius(t);
    this->Tau[t] = stabilizationFactor * h * h / viscosity;
  }
}

Eigen::VectorXd SchurComplementOperator::Apply(const Eigen::VectorXd& p) const
{
  // The stabilisation term does not depend on the velocity solve: compute
  // it on the second core meanwhile (aorta: flow 1.49 instead of 1.90 s
  // wall, measured). The second core also takes half of the tetrahedra
  // of the pressure force and of the divergence, which balances the two
  // (aorta, thread cpu over the 48 applications: the longer thread 0.82
  // -> 0.72 s, measured). Fixed halves summed in a fixed order:
  // bit-identical run to run.
  const DualMeshOperators& ops = this->Ops;
  const int tetCount = ops.NumberOfTetrahedra();
  const int middle = tetCount / 2;
  Field3 forceSecond;
  Eigen::VectorXd stabilization, divergenceSecond;
  std::promise<void> forceReady, velocityReady;
  std::shared_future<void> forceDone = forceReady.get_future().share();
  std::shared_future<void> velocityDone = velocityReady.get_future().share();
  Field3 u;
  auto second = std::async(std::launch::async, [&] {
    try
    {
      forceSecond = ops.DivergenceTranspose(p, middle, tetCount);
    }
    catch (...)
    {
      forceReady.set_exception(std::current_exception());
      throw;
    }
    forceReady.set_value();
    stabilization = ops.ApplyStabilization(this->Tau, p);
    velocityDone.get(); // throws when the first thread failed
    divergenceSecond = ops.Divergence(u, middle, tetCount);
  });
  try
  {
    Field3 force = ops.DivergenceTranspose(p, 0, middle);
    forceDone.get();
    force += forceSecond;
    ZeroRows(force, this->Dirichlet);
    u = this->Momentum.Solve(force);
    velocityReady.set_value();
  }
  catch (...)
  {
    velocityReady.set_exception(std::current_exception());
    try
    {
      second.get();
    }
    catch (...)
    {
    }
    throw;
  }
  Eigen::VectorXd result = ops.Divergence(u, 0, middle);
  second.get();
  result += divergenceSecond;
  return Eigen::VectorXd(result + stabilization);
}

} // namespace fc
