#include "PressurePreconditioner.h"
#include "LocalVesselRadius.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace fc {

namespace {

using SparseMatrix = DualMeshOperators::SparseMatrix;

// Aggregate cells of this size x the hydraulic radius 2 V / A_wall. On the
// aorta with half the hydraulic radius: 47 iterations instead of 45 with the
// exact Darcy factor, the flow stage 1.76 instead of 3.41 cpu s and 116
// instead of 188 MB; pipes L = 10 / 40 mm still take 26 / 27 iterations
// (25 / 26 exact). Navier-Stokes at Re = 100: 260 instead of 172 BiCGSTAB
// iterations at the same cost, the LU dominating (measured).
constexpr double AggregateSizePerHydraulicRadius = 0.5;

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

} // namespace

PressureAggregates::PressureAggregates(const TetMesh& mesh, const std::vector<char>& excluded, double size)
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

SparseMatrix PressureAggregates::Restrict(const SparseMatrix& a) const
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

Eigen::VectorXd PressureAggregates::Restrict(const Eigen::VectorXd& r) const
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

Eigen::VectorXd PressureAggregates::Prolong(const Eigen::VectorXd& coarse) const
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

PressurePreconditioner::PressurePreconditioner(const TetMesh& mesh, const DualMeshOperators& ops,
  const SparseMatrix& laplacian, const PointRoles& roles, const FlowParameters& parameters)
  : Simple(parameters.LinearScheme == FlowParameters::Solver::Simple)
  , Viscosity(parameters.Viscosity)
  , Outlet(roles.Outlet)
  , ControlVolumes(ops.ControlVolumes())
{
  const double mu = this->Viscosity;
  // SIMPLE: the pressure-correction operator, a Laplacian of d = V_i / a_ii
  // (a the momentum diagonal), averaged over each tetrahedron.
  SparseMatrix darcy;
  double aggregateSize = 0;
  if (this->Simple)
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
  if (!this->Simple)
  {
    this->Aggregates = PressureAggregates(mesh, roles.Outlet, AggregateSizePerHydraulicRadius * aggregateSize);
    darcy = this->Aggregates.Restrict(darcy);
  }
  darcy.prune(0.0);
  // (An incomplete Cholesky factor of the fine Darcy operator was tried
  // instead of the aggregates: 77 iterations on the aorta, and iterations
  // growing with the pipe length, 37 at L = 10 mm and 80 at 40 mm; dropped.)
  this->Factor.compute(darcy);
}

bool PressurePreconditioner::Factored() const
{
  return this->Factor.info() == Eigen::Success;
}

Eigen::VectorXd PressurePreconditioner::Apply(const Eigen::VectorXd& r) const
{
  Eigen::VectorXd fixedFree = r;
  for (Eigen::Index i = 0; i < r.size(); ++i)
  {
    if (this->Outlet[i])
    {
      fixedFree[i] = 0;
    }
  }
  Eigen::VectorXd z = this->Simple ? Eigen::VectorXd(this->Factor.solve(fixedFree))
                                   : this->Aggregates.Prolong(this->Factor.solve(this->Aggregates.Restrict(fixedFree)));
  z.array() += this->Viscosity * r.array() / this->ControlVolumes.array();
  return z;
}

} // namespace fc
