#include "FlowSolver.h"
#include "FlowBoundaryConditions.h"
#include "DualMeshOperators.h"
#include "Errors.h"
#include "KrylovSolvers.h"
#include "MomentumSolver.h"
#include "PressurePreconditioner.h"
#include "SchurComplement.h"

#include <Eigen/Dense>

#include <algorithm>
#include <future>
#include <cmath>
#include <cstdio>
#include <string>

namespace fc {

namespace {

using Field3 = DualMeshOperators::Field3;
using SparseMatrix = DualMeshOperators::SparseMatrix;

const char* const StageName = "Solving flow";

std::string Format(const char* format, double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

} // namespace

double FlowField::Inflow() const
{
  auto it = this->BoundaryFlux.find(InletId);
  return it == this->BoundaryFlux.end() ? 0.0 : -it->second;
}

double FlowField::Outflow() const
{
  double outflow = 0;
  for (const auto& entry : this->BoundaryFlux)
  {
    if (entry.first >= FirstOutletId)
    {
      outflow += entry.second;
    }
  }
  return outflow;
}

FlowField SolveFlow(const TetMesh& mesh, const FlowParameters& parameters, const Progress& progress)
{
  CheckFlowParameters(parameters);
  if (mesh.NumberOfTetrahedra() == 0)
  {
    throw InputError("mesh: no tetrahedra");
  }
  progress.Report(StageName, 0.0, "assembling");
  const int n = mesh.NumberOfPoints();
  const PointRoles roles = ClassifyPoints(mesh, parameters);
  const DualMeshOperators ops(mesh);
  const double mu = parameters.Viscosity;
  const bool navierStokes = parameters.FlowModel == FlowParameters::Model::NavierStokes || parameters.Reynolds > 0;
  const double convectiveDensity = parameters.Density * 1e-6; // kg/m^3 -> units of Pa per (mm/s)^2 * mm

  const SparseMatrix laplacian = ops.Laplacian();
  progress.Check();

  // The Stokes momentum operator, with the prescribed velocities lifted into
  // the right-hand side and their rows fixed. Its factor is computed on the
  // second thread while this one builds and factors the Darcy operator
  // (aorta: assembly + factorisation 0.95 -> 0.87 s, measured).
  SparseMatrix stokesMatrix = mu * laplacian;
  const Field3 stokesLifting = [&] {
    Field3 lifting = -(stokesMatrix * roles.Velocity);
    ZeroRows(lifting, roles.Dirichlet);
    return lifting;
  }();
  ImposeIdentityRows(stokesMatrix, roles.Dirichlet);
  // The fixed rows and columns are identity rows with explicit zeros; drop
  // the zeros, or the ordering treats the wall points as coupled and the
  // factors fill in through them.
  stokesMatrix.prune(0.0);
  progress.Report(StageName, 0.0, "factoring");
  StokesFactor stokes;
  auto stokesFactor = std::async(std::launch::async, [&] { stokes.compute(stokesMatrix); });

  // The pressure preconditioner (PressurePreconditioner.h), built and
  // factored meanwhile.
  const bool simple = parameters.LinearScheme == FlowParameters::Solver::Simple;
  const PressurePreconditioner preconditioner(mesh, ops, laplacian, roles, parameters);
  stokesFactor.get();
  // The factor holds all that the iterations need from it.
  stokesMatrix = SparseMatrix();
  if (stokes.info() != Eigen::Success)
  {
    throw ComputeError("flow solver: the momentum matrix could not be factored (is the mesh connected?)");
  }
  if (!preconditioner.Factored())
  {
    throw ComputeError("flow solver: the pressure preconditioner could not be factored (is the mesh connected?)");
  }
  progress.Check();
  auto precondition = [&](const Eigen::VectorXd& r) { return preconditioner.Apply(r); };

  FlowField field;
  field.InletSpeed = roles.ImposedSpeed;
  field.ReynoldsNumber = parameters.Density * roles.ImposedSpeed * roles.InletDiameter * 1e-6 / mu;

  Field3 velocity = roles.Velocity;
  Eigen::VectorXd pressure = Eigen::VectorXd::Zero(n);
  MomentumSolver momentum(stokes);
  const SchurComplementOperator schur(ops, momentum, roles.Dirichlet, parameters.StabilizationFactor, mu);
  const int outerLimit = navierStokes ? parameters.MaxIterations : 1;
  bool converged = false;

  for (int outer = 0; outer < outerLimit && !converged; ++outer)
  {
    SparseMatrix oseen;
    Field3 lifting = stokesLifting;
    if (navierStokes)
    {
      oseen = mu * laplacian + ConvectionMatrix(ops, laplacian, velocity, convectiveDensity, mu);
      lifting = -(oseen * roles.Velocity);
      ZeroRows(lifting, roles.Dirichlet);
      ImposeIdentityRows(oseen, roles.Dirichlet);
      oseen.prune(0.0);
      momentum.SetOseen(oseen);
    }
    progress.Check();

    auto solveVelocity = [&](const Eigen::VectorXd& p, const Field3* source) {
      Field3 rhs = ops.DivergenceTranspose(p);
      ZeroRows(rhs, roles.Dirichlet);
      if (source)
      {
        rhs += *source;
      }
      return momentum.Solve(rhs);
    };
    auto applySchur = [&](const Eigen::VectorXd& p) { return schur.Apply(p); };
    const Eigen::VectorXd rhs = -ops.Divergence(roles.Velocity) - ops.Divergence(momentum.Solve(lifting));

    auto monitor = [&](int iteration, double residual) {
      if (iteration % 5 == 0)
      {
        progress.Check();
        const double fraction = navierStokes ? double(outer) / outerLimit : std::min(0.99, iteration / 200.0);
        progress.Report(StageName, fraction,
          (navierStokes ? "Picard " + std::to_string(outer + 1) + ", " : std::string()) + "iteration " +
            std::to_string(iteration) + ", residual " + Format("%.2e", residual));
      }
    };
    Eigen::VectorXd nextPressure = pressure;
    const KrylovResult krylov = simple
      ? SimplePressureCorrection(applySchur, precondition, rhs, nextPressure, parameters.LinearTolerance,
          parameters.MaxLinearIterations, monitor)
      : navierStokes
      ? PreconditionedBiCGStab(applySchur, precondition, rhs, nextPressure, parameters.LinearTolerance,
          parameters.MaxLinearIterations, monitor)
      : PreconditionedConjugateGradient(applySchur, precondition, rhs, nextPressure, parameters.LinearTolerance,
          parameters.MaxLinearIterations, monitor);
    field.LinearIterations += krylov.Iterations;
    if (!std::isfinite(krylov.RelativeResidual) || !nextPressure.allFinite())
    {
      throw ComputeError("flow solver diverged (non-finite pressure) at outer iteration " + std::to_string(outer + 1) +
        "; lower the Reynolds number or refine the mesh");
    }
    if (!krylov.Converged)
    {
      throw ComputeError("flow solver: the pressure did not converge within " +
        std::to_string(parameters.MaxLinearIterations) + " iterations (relative residual " +
        Format("%.2e", krylov.RelativeResidual) + "); raise the iteration limit or loosen the tolerance");
    }
    const Field3 nextVelocity = solveVelocity(nextPressure, &lifting) + roles.Velocity;

    double change = 1.0;
    if (outer > 0 || !navierStokes)
    {
      change = (nextPressure - pressure).norm() / std::max(nextPressure.norm(), 1e-300);
    }
    pressure = nextPressure;
    velocity = nextVelocity;
    field.OuterIterations = outer + 1;

    if (navierStokes)
    {
      // Momentum residual of the new state with its own convection.
      SparseMatrix full = mu * laplacian + ConvectionMatrix(ops, laplacian, velocity, convectiveDensity, mu);
      Field3 residual = full * velocity - ops.DivergenceTranspose(pressure);
      ZeroRows(residual, roles.Dirichlet);
      Field3 scale = ops.DivergenceTranspose(pressure);
      ZeroRows(scale, roles.Dirichlet);
      const double relative = residual.norm() / std::max(scale.norm(), 1e-300);
      field.ResidualHistory.push_back(relative);
      progress.Report(StageName, double(outer + 1) / outerLimit,
        "Picard " + std::to_string(outer + 1) + ": pressure change " + Format("%.2e", change) + ", residual " +
          Format("%.2e", relative) + ", " + std::to_string(krylov.Iterations) + " pressure iterations");
      if (!std::isfinite(relative) || relative > 1e6)
      {
        throw ComputeError("flow solver diverged at Picard iteration " + std::to_string(outer + 1) +
          "; lower the Reynolds number or refine the mesh");
      }
      converged = outer > 0 && change < parameters.PressureTolerance && relative < parameters.ResidualTolerance;
    }
    else
    {
      field.ResidualHistory.push_back(krylov.RelativeResidual);
      converged = true;
    }
  }
  if (!converged)
  {
    throw ComputeError("flow solver: the pressure did not become steady within " +
      std::to_string(parameters.MaxIterations) + " iterations (relative residual " +
      Format("%.2e", field.ResidualHistory.empty() ? 0.0 : field.ResidualHistory.back()) +
      "); raise the iteration limit or lower the Reynolds number");
  }

  field.Pressure.assign(pressure.data(), pressure.data() + n);
  field.Velocity.resize(n);
  for (int i = 0; i < n; ++i)
  {
    field.Velocity[i] = velocity.row(i).transpose();
  }
  field.BoundaryFlux = BoundaryFluxes(mesh, velocity);
  field.BoundaryMeanPressure = BoundaryMeans(mesh, pressure);
  progress.Report(StageName, 1.0, "done");
  return field;
}

} // namespace fc
