#include "FlowBoundaryConditions.h"
#include "Errors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace fc {

using Field3 = DualMeshOperators::Field3;
using SparseMatrix = DualMeshOperators::SparseMatrix;

void CheckFlowParameters(const FlowParameters& p)
{
  auto require = [](bool ok, const std::string& message) {
    if (!ok)
    {
      throw InputError("flow parameters: " + message);
    }
  };
  require(p.Viscosity > 0 && std::isfinite(p.Viscosity), "viscosity must be a positive number of Pa*s");
  require(p.Density > 0 && std::isfinite(p.Density), "density must be a positive number of kg/m^3");
  require(p.InletSpeed > 0 && std::isfinite(p.InletSpeed), "inlet speed must be a positive number of mm/s");
  require(p.Reynolds < 0 || (p.Reynolds > 0 && p.Reynolds <= 5000), "Reynolds number must be in (0, 5000]");
  require(p.StabilizationFactor > 0 && p.StabilizationFactor <= 10, "stabilization factor must be in (0, 10]");
  require(p.LinearTolerance > 0 && p.LinearTolerance < 1, "linear tolerance must be in (0, 1)");
  require(p.PressureTolerance > 0 && p.PressureTolerance < 1, "pressure tolerance must be in (0, 1)");
  require(p.ResidualTolerance > 0 && p.ResidualTolerance < 1, "residual tolerance must be in (0, 1)");
  require(p.MaxIterations >= 1, "the iteration limit must be at least 1");
  require(p.MaxLinearIterations >= 1, "the linear iteration limit must be at least 1");
}


namespace {
Eigen::Vector3d FaceAreaVector(const TetMesh& mesh, int f)
{
  const auto& face = mesh.Faces[f];
  return 0.5 * (mesh.Points[face[1]] - mesh.Points[face[0]]).cross(mesh.Points[face[2]] - mesh.Points[face[0]]);
}
} // namespace

// Flux of a point field through every boundary, positive out of the lumen.
std::map<int, double> BoundaryFluxes(const TetMesh& mesh, const Field3& u)
{
  std::map<int, double> flux;
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    const auto& face = mesh.Faces[f];
    const Eigen::Vector3d mean = (u.row(face[0]) + u.row(face[1]) + u.row(face[2])).transpose() / 3.0;
    flux[mesh.FaceBoundaryIds[f]] += FaceAreaVector(mesh, static_cast<int>(f)).dot(mean);
  }
  return flux;
}

PointRoles ClassifyPoints(const TetMesh& mesh, const FlowParameters& parameters)
{
  const int n = mesh.NumberOfPoints();
  PointRoles roles;
  roles.Dirichlet.assign(n, 0);
  roles.Outlet.assign(n, 0);
  roles.Velocity = Field3::Zero(n, 3);

  if (mesh.Faces.size() != mesh.FaceBoundaryIds.size())
  {
    throw ComputeError("mesh: boundary faces and their tags differ in number");
  }
  std::vector<char> wall(n, 0), inlet(n, 0);
  Eigen::Vector3d inletAreaVector = Eigen::Vector3d::Zero();
  Eigen::Vector3d inletCentroid = Eigen::Vector3d::Zero();
  bool hasOutlet = false;
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    const int id = mesh.FaceBoundaryIds[f];
    const auto& face = mesh.Faces[f];
    for (int k = 0; k < 3; ++k)
    {
      if (id == WallId)
      {
        wall[face[k]] = 1;
      }
      else if (id == InletId)
      {
        inlet[face[k]] = 1;
      }
      else if (id >= FirstOutletId)
      {
        roles.Outlet[face[k]] = 1;
      }
    }
    if (id == InletId)
    {
      const Eigen::Vector3d areaVector = FaceAreaVector(mesh, static_cast<int>(f));
      const double area = areaVector.norm();
      inletAreaVector += areaVector;
      inletCentroid += area * (mesh.Points[face[0]] + mesh.Points[face[1]] + mesh.Points[face[2]]) / 3.0;
      roles.InletArea += area;
    }
    hasOutlet = hasOutlet || id >= FirstOutletId;
  }
  if (roles.InletArea <= 0)
  {
    throw InputError("mesh: no inlet faces (boundary id 1); the flow needs an inlet");
  }
  if (!hasOutlet)
  {
    throw InputError("mesh: no outlet faces (boundary id >= 2); the flow needs at least one outlet");
  }
  inletCentroid /= roles.InletArea;
  const Eigen::Vector3d inward = -inletAreaVector.normalized();
  const double inletRadius = std::sqrt(roles.InletArea / M_PI);
  roles.InletDiameter = 2 * inletRadius;

  // Inflow direction: normal to the inlet cap, into the lumen.
  for (int i = 0; i < n; ++i)
  {
    roles.Dirichlet[i] = wall[i] || inlet[i];
    if (inlet[i] && !wall[i])
    {
      double shape = 1.0;
      if (parameters.Profile == FlowParameters::InletProfile::Parabolic)
      {
        const Eigen::Vector3d offset = mesh.Points[i] - inletCentroid;
        const double r = (offset - offset.dot(inward) * inward).norm() / inletRadius;
        shape = std::max(0.0, 1.0 - r * r);
      }
      roles.Velocity.row(i) = shape * inward.transpose();
    }
  }

  double speed = parameters.InletSpeed;
  if (parameters.Reynolds > 0)
  {
    // Re = rho U D / mu with U, D in metres: U[mm/s] = Re mu / (rho D[mm] 1e-6).
    speed = parameters.Reynolds * parameters.Viscosity / (parameters.Density * roles.InletDiameter * 1e-6);
  }
  // Scale the shape so the discrete inflow is exactly U * A.
  const double unitInflow = -BoundaryFluxes(mesh, roles.Velocity)[InletId];
  if (!(unitInflow > 0))
  {
    throw ComputeError("mesh: the inlet has no interior points, or its faces are not oriented out of the lumen");
  }
  roles.Velocity *= speed * roles.InletArea / unitInflow;
  roles.ImposedSpeed = speed;
  return roles;
}

// Replaces the rows and columns of the given points by identity rows.
void ImposeIdentityRows(SparseMatrix& matrix, const std::vector<char>& fixed)
{
  for (int col = 0; col < matrix.outerSize(); ++col)
  {
    for (SparseMatrix::InnerIterator it(matrix, col); it; ++it)
    {
      if (fixed[it.row()] || fixed[it.col()])
      {
        it.valueRef() = it.row() == it.col() ? 1.0 : 0.0;
      }
    }
  }
}

void ZeroRows(Field3& field, const std::vector<char>& rows)
{
  for (int i = 0; i < field.rows(); ++i)
  {
    if (rows[i])
    {
      field.row(i).setZero();
    }
  }
}

std::map<int, double> BoundaryMeans(const TetMesh& mesh, const Eigen::VectorXd& values)
{
  std::map<int, double> sum, area;
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    const auto& face = mesh.Faces[f];
    const double a = FaceAreaVector(mesh, static_cast<int>(f)).norm();
    area[mesh.FaceBoundaryIds[f]] += a;
    sum[mesh.FaceBoundaryIds[f]] += a * (values[face[0]] + values[face[1]] + values[face[2]]) / 3.0;
  }
  for (auto& entry : sum)
  {
    entry.second /= area[entry.first];
  }
  return sum;
}

// Galerkin convection with streamline upwinding, for the advecting field beta:
// N_ij = rho' sum_T [ V/4 beta_T.grad N_j + tau_T V (beta_T.grad N_i)(beta_T.grad N_j) ].
SparseMatrix ConvectionMatrix(const DualMeshOperators& ops, const SparseMatrix& pattern, const Field3& beta,
  double density, double viscosity)
{
  SparseMatrix matrix = pattern;
  matrix *= 0.0;
  for (int t = 0; t < ops.NumberOfTetrahedra(); ++t)
  {
    const auto& tet = ops.Tetrahedron(t);
    const Eigen::Matrix<double, 4, 3>& g = ops.ShapeGradients(t);
    const Eigen::RowVector3d b =
      0.25 * (beta.row(tet[0]) + beta.row(tet[1]) + beta.row(tet[2]) + beta.row(tet[3]));
    const double speed = b.norm();
    const double h = ops.EdgeLength(t);
    const double peclet = density * speed * h / (2 * viscosity);
    const double tau = speed > 0 ? h / (2 * speed) * std::min(1.0, peclet / 3.0) : 0.0;
    const Eigen::Vector4d streamline = g * b.transpose(); // beta . grad N_k
    const double v = ops.Volume(t);
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        matrix.coeffRef(tet[i], tet[j]) += density * (v / 4 * streamline[j] + tau * v * streamline[i] * streamline[j]);
      }
    }
  }
  return matrix;
}

} // namespace fc
