#include "FlowSolver.h"
#include "FlowBoundaryConditions.h"
#include "DualMeshOperators.h"
#include "Errors.h"
#include "KrylovSolvers.h"
#include "LocalVesselRadius.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <atomic>
#include <future>
#include <cmath>
#include <exception>
#include <cstdio>
#include <unordered_map>
#include <memory>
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

using StokesFactor = Eigen::SimplicialLDLT<SparseMatrix>;

// x = A^-1 b for the three columns of b at once, A = P^T L D L^T P the
// factor: one pass over L per triangular solve updates all three components
// (rows interleaved), instead of Eigen's three passes. The solves are bound
// by reading L from memory, so this costs little more than one column.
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

// Per tetrahedron, the mean of value(k) over its four points k.
template <class PointValue>
std::vector<double> TetrahedronMeans(const DualMeshOperators& ops, const PointValue& value)
{
  std::vector<double> means(ops.NumberOfTetrahedra());
  for (int t = 0; t < ops.NumberOfTetrahedra(); ++t)
  {
    double sum = 0;
    for (int k : ops.Tetrahedron(t))
    {
      sum += value(k);
    }
    means[t] = sum / 4;
  }
  return means;
}

// Aggregates of the non-outlet points: the cells of a uniform grid. The
// preconditioner's Darcy part is solved on them (piecewise constant, the
// Galerkin product P^T A P), a fixed SPD operator, so CG stays valid. On the
// aorta with cells of half the hydraulic radius: 47 iterations instead of 45
// with the exact Darcy factor, the flow stage 1.76 instead of 3.41 cpu s and
// 116 instead of 188 MB; pipes L = 10 / 40 mm still take 26 / 27 iterations
// (25 / 26 exact). Navier-Stokes at Re = 100: 260 instead of 172 BiCGSTAB
// iterations at the same cost, the LU dominating (measured).
constexpr double AggregateSizePerHydraulicRadius = 0.5;

class PressureAggregates {
public:
  PressureAggregates() = default;
  PressureAggregates(const TetMesh& mesh, const std::vector<char>& excluded, double size)
  {
    Eigen::Vector3d low = Eigen::Vector3d::Constant(HUGE_VAL), high = Eigen::Vector3d::Constant(-HUGE_VAL);
    for (const auto& p : mesh.Points)
    {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    size = std::max(size, 1e-6 * (high - low).maxCoeff());
    const Eigen::Array3d cells = ((high - low).array() / size).floor() + 1;
    std::unordered_map<long long, int> cellAggregate;
    this->Aggregate.assign(mesh.NumberOfPoints(), -1);
    for (int i = 0; i < mesh.NumberOfPoints(); ++i)
    {
      if (excluded[i])
      {
        continue;
      }
      const Eigen::Array3d c = ((mesh.Points[i] - low).array() / size).floor();
      const long long key =
        (static_cast<long long>(c[0]) * static_cast<long long>(cells[1]) + static_cast<long long>(c[1])) *
          static_cast<long long>(cells[2]) + static_cast<long long>(c[2]);
      const auto inserted = cellAggregate.emplace(key, this->Count);
      this->Count += inserted.second ? 1 : 0;
      this->Aggregate[i] = inserted.first->second;
    }
  }

  // P^T A P.
  SparseMatrix Restrict(const SparseMatrix& a) const
  {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<size_t>(a.nonZeros()));
    for (int k = 0; k < a.outerSize(); ++k)
    {
      for (SparseMatrix::InnerIterator it(a, k); it; ++it)
      {
        const int i = this->Aggregate[it.row()], j = this->Aggregate[it.col()];
        if (i >= 0 && j >= 0)
        {
          entries.emplace_back(i, j, it.value());
        }
      }
    }
    SparseMatrix coarse(this->Count, this->Count);
    coarse.setFromTriplets(entries.begin(), entries.end());
    return coarse;
  }
  // P^T r.
  Eigen::VectorXd Restrict(const Eigen::VectorXd& r) const
  {
    Eigen::VectorXd coarse = Eigen::VectorXd::Zero(this->Count);
    for (size_t i = 0; i < this->Aggregate.size(); ++i)
    {
      if (this->Aggregate[i] >= 0)
      {
        coarse[this->Aggregate[i]] += r[i];
      }
    }
    return coarse;
  }
  // P z.
  Eigen::VectorXd Prolong(const Eigen::VectorXd& coarse) const
  {
    Eigen::VectorXd fine = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(this->Aggregate.size()));
    for (size_t i = 0; i < this->Aggregate.size(); ++i)
    {
      if (this->Aggregate[i] >= 0)
      {
        fine[i] = coarse[this->Aggregate[i]];
      }
    }
    return fine;
  }

private:
  std::vector<int> Aggregate; // per point, -1 for excluded points
  int Count = 0;
};

// Solver of the momentum operator. Stokes: the factor of the symmetric
// viscous operator, computed once. Navier-Stokes (Oseen, non-symmetric): a
// sparse LU per Picard iteration; the Stokes factor as a BiCGSTAB
// preconditioner needed ~100 iterations per solve at Re = 100 (measured),
// slower than the LU.
class MomentumSolver {
public:
  MomentumSolver(const StokesFactor& stokes)
    : Stokes(stokes)
  {
  }
  void SetOseen(const SparseMatrix& oseen)
  {
    this->LU = std::make_unique<Eigen::SparseLU<SparseMatrix>>();
    this->LU->analyzePattern(oseen);
    this->LU->factorize(oseen);
    if (this->LU->info() != Eigen::Success)
    {
      throw ComputeError("flow solver: the momentum matrix could not be factored");
    }
  }

  Field3 Solve(const Field3& rhs) const
  {
    if (this->LU)
    {
      return this->LU->solve(rhs); // SparseLU solves several columns at once
    }
    return SolveColumns(this->Stokes, rhs);
  }

private:
  const StokesFactor& Stokes;
  std::unique_ptr<Eigen::SparseLU<SparseMatrix>> LU;
};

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

  // Stabilisation tau_T = factor h^2 / mu, with h = 2 sqrt(6) * inradius (the
  // edge length of a regular tetrahedron): slivers get a small tau, so they
  // cannot dominate the pressure operator and stall the iterations.
  std::vector<double> tau(ops.NumberOfTetrahedra());
  for (int t = 0; t < ops.NumberOfTetrahedra(); ++t)
  {
    const double h = 2 * std::sqrt(6.0) * ops.Inradius(t);
    tau[t] = parameters.StabilizationFactor * h * h / mu;
  }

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

  // Darcy part of the preconditioner: conductivity R^2 / (8 mu), R the local
  // vessel radius, for which a pipe's mean speed = conductivity * pressure gradient.
  // SIMPLE replaces it by its pressure-correction operator, a Laplacian of
  // d = V_i / a_ii (a the momentum diagonal), averaged over each tetrahedron.
  const bool simple = parameters.LinearScheme == FlowParameters::Solver::Simple;
  SparseMatrix darcy;
  double aggregateSize = 0;
  if (simple)
  {
    const Eigen::VectorXd diagonal = laplacian.diagonal();
    const std::vector<double> d =
      TetrahedronMeans(ops, [&](int k) { return ops.ControlVolumes()[k] / (mu * diagonal[k]); });
    darcy = ops.Laplacian(&d);
  }
  else
  {
    const double wallArea = mesh.BoundaryArea(WallId);
    const double hydraulicRadius = wallArea > 0 ? 2 * mesh.Volume() / wallArea : roles.InletDiameter / 2;
    // The conductivity of the vessel each tetrahedron lies in, R^2 / 8 mu
    // with R its local radius: on a tree labelmap with branches of 0.9 to
    // 4 mm radius 47 instead of 80 iterations with the global hydraulic
    // radius; the aorta and pipes unchanged, 37 and 27 (measured).
    const std::vector<double> radius = LocalVesselRadius(mesh, laplacian);
    const std::vector<double> conductivity =
      TetrahedronMeans(ops, [&](int k) { return radius[k] * radius[k] / (8 * mu); });
    darcy = ops.Laplacian(&conductivity);
    aggregateSize = hydraulicRadius;
  }
  ImposeIdentityRows(darcy, roles.Outlet);
  // Coupled scheme: only the Darcy operator's smooth part is needed (the
  // axial pressure drop along the vessel), so it is solved on aggregates.
  PressureAggregates aggregates;
  if (!simple)
  {
    aggregates = PressureAggregates(mesh, roles.Outlet, AggregateSizePerHydraulicRadius * aggregateSize);
    darcy = aggregates.Restrict(darcy);
  }
  darcy.prune(0.0);
  // (An incomplete Cholesky factor of the fine Darcy operator was tried
  // instead of the aggregates: 77 iterations on the aorta, and iterations
  // growing with the pipe length, 37 at L = 10 mm and 80 at 40 mm; dropped.)
  StokesFactor darcySolver;
  darcySolver.compute(darcy);
  stokesFactor.get();
  // The factors hold all that the iterations need from these.
  stokesMatrix = SparseMatrix();
  darcy = SparseMatrix();
  if (stokes.info() != Eigen::Success)
  {
    throw ComputeError("flow solver: the momentum matrix could not be factored (is the mesh connected?)");
  }
  if (darcySolver.info() != Eigen::Success)
  {
    throw ComputeError("flow solver: the pressure preconditioner could not be factored (is the mesh connected?)");
  }
  progress.Check();
  const Eigen::VectorXd controlVolumes = ops.ControlVolumes();
  auto precondition = [&](const Eigen::VectorXd& r) {
    Eigen::VectorXd fixedFree = r;
    for (int i = 0; i < n; ++i)
    {
      if (roles.Outlet[i])
      {
        fixedFree[i] = 0;
      }
    }
    Eigen::VectorXd z = simple ? Eigen::VectorXd(darcySolver.solve(fixedFree))
                               : aggregates.Prolong(darcySolver.solve(aggregates.Restrict(fixedFree)));
    z.array() += mu * r.array() / controlVolumes.array();
    return z;
  };

  FlowField field;
  field.InletSpeed = roles.ImposedSpeed;
  field.ReynoldsNumber = parameters.Density * roles.ImposedSpeed * roles.InletDiameter * 1e-6 / mu;

  Field3 velocity = roles.Velocity;
  Eigen::VectorXd pressure = Eigen::VectorXd::Zero(n);
  MomentumSolver momentum(stokes);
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
    auto applySchur = [&](const Eigen::VectorXd& p) {
      // The stabilisation term does not depend on the velocity solve: compute
      // it on the second core meanwhile (aorta: flow 1.49 instead of 1.90 s
      // wall, measured). The second core also takes half of the tetrahedra
      // of the pressure force and of the divergence, which balances the two
      // (aorta, thread cpu over the 48 applications: the longer thread 0.82
      // -> 0.72 s, measured). Fixed halves summed in a fixed order:
      // bit-identical run to run.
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
        stabilization = ops.ApplyStabilization(tau, p);
        velocityDone.get(); // throws when the first thread failed
        divergenceSecond = ops.Divergence(u, middle, tetCount);
      });
      try
      {
        Field3 force = ops.DivergenceTranspose(p, 0, middle);
        forceDone.get();
        force += forceSecond;
        ZeroRows(force, roles.Dirichlet);
        u = momentum.Solve(force);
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
    };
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
