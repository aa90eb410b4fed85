#include "MomentumSolver.h"
#include "Errors.h"

namespace fc {

using Field3 = DualMeshOperators::Field3;
using SparseMatrix = DualMeshOperators::SparseMatrix;

// A = P^T L D L^T P: one pass over L per triangular solve updates all three
// components (rows interleaved), instead of Eigen's three passes. The solves
// are bound by reading L from memory, so this costs little more than one column.
Field3 SolveColumns(const StokesFactor& factor, const Field3& b)
{
  using Rows3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  const SparseMatrix& L = factor.matrixL().nestedExpression(); // strictly lower, unit diagonal implied
  const Eigen::VectorXd& D = factor.vectorD();
  const int n = static_cast<int>(b.rows());
  const auto* start = L.outerIndexPtr();
  const auto* row = L.innerIndexPtr();
  const double* value = L.valuePtr();
  Rows3 y = factor.permutationP() * b;
  double* x = y.data();
  for (int j = 0; j < n; ++j)
  {
    const double x0 = x[3 * j], x1 = x[3 * j + 1], x2 = x[3 * j + 2];
    for (auto p = start[j]; p < start[j + 1]; ++p)
    {
      double* xi = x + 3 * row[p];
      const double l = value[p];
      xi[0] -= l * x0;
      xi[1] -= l * x1;
      xi[2] -= l * x2;
    }
  }
  for (int j = 0; j < n; ++j)
  {
    const double inverse = 1.0 / D[j];
    x[3 * j] *= inverse;
    x[3 * j + 1] *= inverse;
    x[3 * j + 2] *= inverse;
  }
  for (int j = n - 1; j >= 0; --j)
  {
    double x0 = x[3 * j], x1 = x[3 * j + 1], x2 = x[3 * j + 2];
    for (auto p = start[j]; p < start[j + 1]; ++p)
    {
      const double* xi = x + 3 * row[p];
      const double l = value[p];
      x0 -= l * xi[0];
      x1 -= l * xi[1];
      x2 -= l * xi[2];
    }
    x[3 * j] = x0;
    x[3 * j + 1] = x1;
    x[3 * j + 2] = x2;
  }
  return factor.permutationPinv() * y;
}

MomentumSolver::MomentumSolver(const StokesFactor& stokes)
  : Stokes(stokes)
{
}

void MomentumSolver::SetOseen(const SparseMatrix& oseen)
{
  this->LU = std::make_unique<Eigen::SparseLU<SparseMatrix>>();
  this->LU->analyzePattern(oseen);
  this->LU->factorize(oseen);
  if (this->LU->info() != Eigen::Success)
  {
    throw ComputeError("flow solver: the momentum matrix could not be factored");
  }
}

Field3 MomentumSolver::Solve(const Field3& rhs) const
{
  if (this->LU)
  {
    return this->LU->solve(rhs); // SparseLU solves several columns at once
  }
  return SolveColumns(this->Stokes, rhs);
}

} // namespace fc
