// The parts SolveFlow is made of, each on its own, on a short tube:
//  - SolveColumns (the three-column solve with the Stokes factor) gives what
//    the factor's own solve gives, column by column;
//  - the Schur-complement operator is symmetric and positive on pressures
//    that vanish at the outlets (what conjugate gradients needs);
//  - the pressure preconditioner, coupled (Darcy on aggregates) and SIMPLE,
//    is symmetric and positive.
#include "FlowBoundaryConditions.h"
#include "LumenMesher.h"
#include "MomentumSolver.h"
#include "PressurePreconditioner.h"
#include "SchurComplement.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <cstdio>
#include <random>

namespace {

using Field3 = fc::DualMeshOperators::Field3;
using SparseMatrix = fc::DualMeshOperators::SparseMatrix;

Eigen::VectorXd RandomVector(int n, std::mt19937& random, const std::vector<char>* zeroAt = nullptr)
{
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = zeroAt && (*zeroAt)[i] ? 0.0 : value(random);
  return v;
}

// |a.Mb - b.Ma| / (|a||Mb|), and the smallest a.Ma / |a|^2 over a few vectors.
template <class Apply>
void SymmetryAndPositivity(const Apply& apply, int n, std::mt19937& random, const std::vector<char>* zeroAt,
  double* asymmetry, double* positivity)
{
  *asymmetry = 0;
  *positivity = HUGE_VAL;
  for (int trial = 0; trial < 4; ++trial)
  {
    const Eigen::VectorXd a = RandomVector(n, random, zeroAt), b = RandomVector(n, random, zeroAt);
    const Eigen::VectorXd ma = apply(a), mb = apply(b);
    *asymmetry = std::max(*asymmetry, std::fabs(a.dot(mb) - b.dot(ma)) / (a.norm() * mb.norm()));
    *positivity = std::min(*positivity, a.dot(ma) / a.squaredNorm());
  }
}

} // namespace

int main()
{
  fc::MeshParameters coarse;
  coarse.CellsAcrossDiameter = 4;
  const fc::TetMesh mesh = fc::MeshLumen(fc::MakeStraightTube(1.0, 3.0).Capped, coarse);
  const int n = mesh.NumberOfPoints();
  fc::FlowParameters parameters;
  const double mu = parameters.Viscosity;
  const fc::PointRoles roles = fc::ClassifyPoints(mesh, parameters);
  const fc::DualMeshOperators ops(mesh);
  const SparseMatrix laplacian = ops.Laplacian();
  SparseMatrix stokesMatrix = mu * laplacian;
  fc::ImposeIdentityRows(stokesMatrix, roles.Dirichlet);
  stokesMatrix.prune(0.0);
  fc::StokesFactor stokes;
  stokes.compute(stokesMatrix);
  FC_CHECK(stokes.info() == Eigen::Success);
  std::mt19937 random(7);

  // Three columns at once, as the factor solves one.
  Field3 b(n, 3);
  for (int c = 0; c < 3; ++c) b.col(c) = RandomVector(n, random);
  const Field3 x = fc::SolveColumns(stokes, b);
  double columnError = 0;
  for (int c = 0; c < 3; ++c)
  {
    const Eigen::VectorXd reference = stokes.solve(Eigen::VectorXd(b.col(c)));
    columnError = std::max(columnError, (x.col(c) - reference).norm() / reference.norm());
  }
  std::printf("%d points, %d tetrahedra; SolveColumns against the factor's solve: %.2e\n", n,
    mesh.NumberOfTetrahedra(), columnError);
  FC_CHECK(columnError < 1e-12);

  const fc::MomentumSolver momentum(stokes);
  const fc::SchurComplementOperator schur(ops, momentum, roles.Dirichlet, parameters.StabilizationFactor, mu);
  double asymmetry = 0, positivity = 0;
  SymmetryAndPositivity([&](const Eigen::VectorXd& p) { return schur.Apply(p); }, n, random, &roles.Outlet,
    &asymmetry, &positivity);
  std::printf("Schur complement: asymmetry %.2e, smallest Rayleigh quotient %.3e\n", asymmetry, positivity);
  FC_CHECK(asymmetry < 1e-10);
  FC_CHECK(positivity > 0);

  for (const auto scheme : { fc::FlowParameters::Solver::Coupled, fc::FlowParameters::Solver::Simple })
  {
    parameters.LinearScheme = scheme;
    const fc::PressurePreconditioner preconditioner(mesh, ops, laplacian, roles, parameters);
    FC_CHECK(preconditioner.Factored());
    SymmetryAndPositivity([&](const Eigen::VectorXd& r) { return preconditioner.Apply(r); }, n, random, nullptr,
      &asymmetry, &positivity);
    std::printf("preconditioner (%s): asymmetry %.2e, smallest Rayleigh quotient %.3e\n",
      scheme == fc::FlowParameters::Solver::Simple ? "SIMPLE" : "coupled", asymmetry, positivity);
    FC_CHECK(asymmetry < 1e-10);
    FC_CHECK(positivity > 0);
  }
  return EXIT_SUCCESS;
}
