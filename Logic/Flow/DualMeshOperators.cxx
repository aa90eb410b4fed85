#include "DualMeshOperators.h"
#include "Errors.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <string>

namespace fc {

DualMeshOperators::DualMeshOperators(const TetMesh& mesh)
  : Mesh(mesh)
  , PointCount(mesh.NumberOfPoints())
{
  const int tetCount = mesh.NumberOfTetrahedra();
  this->Volumes.resize(tetCount);
  this->LongestEdges.resize(tetCount);
  this->Inradii.resize(tetCount);
  this->Gradients.resize(tetCount);
  this->LumpedMass = Eigen::VectorXd::Zero(this->PointCount);

  for (int t = 0; t < tetCount; ++t)
  {
    const auto& tet = mesh.Tetrahedra[t];
    const Eigen::Vector3d& a = mesh.Points[tet[0]];
    Eigen::Matrix3d edges;
    edges.col(0) = mesh.Points[tet[1]] - a;
    edges.col(1) = mesh.Points[tet[2]] - a;
    edges.col(2) = mesh.Points[tet[3]] - a;
    const double volume = edges.determinant() / 6.0;
    if (!(volume > 0))
    {
      throw ComputeError("tetrahedron " + std::to_string(t) + " near " + FormatPoint(a.data()) +
        " has no positive volume; the mesh cannot carry a flow solution");
    }
    // Rows of the inverse are the gradients of the barycentric coordinates 1..3.
    const Eigen::Matrix3d inverse = edges.inverse();
    Eigen::Matrix<double, 4, 3>& g = this->Gradients[t];
    g.row(1) = inverse.row(0);
    g.row(2) = inverse.row(1);
    g.row(3) = inverse.row(2);
    g.row(0) = -(g.row(1) + g.row(2) + g.row(3));
    this->Volumes[t] = volume;
    double longest = 0;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        longest = std::max(longest, (mesh.Points[tet[i]] - mesh.Points[tet[j]]).norm());
      }
      this->LumpedMass[tet[i]] += volume / 4.0;
    }
    this->LongestEdges[t] = longest;
    const Eigen::Vector3d& b = mesh.Points[tet[1]];
    const Eigen::Vector3d& c = mesh.Points[tet[2]];
    const Eigen::Vector3d& d = mesh.Points[tet[3]];
    const double surface = 0.5 * ((b - a).cross(c - a).norm() + (b - a).cross(d - a).norm() +
      (c - a).cross(d - a).norm() + (c - b).cross(d - b).norm());
    this->Inradii[t] = 3 * volume / surface;
  }

  // Point adjacency pattern, built once and shared by every matrix: from
  // each point's tetrahedra, without the 16 triplets per tetrahedron that
  // setFromTriplets needs (75 MB of transients on the aorta's 164k tets).
  std::vector<int> incidenceStart(this->PointCount + 1, 0);
  for (const auto& tet : mesh.Tetrahedra)
  {
    for (int k : tet)
    {
      ++incidenceStart[k + 1];
    }
  }
  for (int p = 0; p < this->PointCount; ++p)
  {
    incidenceStart[p + 1] += incidenceStart[p];
  }
  std::vector<int> incidence(incidenceStart.back());
  {
    std::vector<int> fill(incidenceStart.begin(), incidenceStart.end() - 1);
    for (int t = 0; t < tetCount; ++t)
    {
      for (int k : mesh.Tetrahedra[t])
      {
        incidence[fill[k]++] = t;
      }
    }
  }
  std::vector<int> outer(this->PointCount + 1, 0), inner, neighbours;
  inner.reserve(static_cast<size_t>(this->PointCount) * 16);
  for (int p = 0; p < this->PointCount; ++p)
  {
    neighbours.clear();
    for (int i = incidenceStart[p]; i < incidenceStart[p + 1]; ++i)
    {
      const auto& tet = mesh.Tetrahedra[incidence[i]];
      neighbours.insert(neighbours.end(), tet.begin(), tet.end());
    }
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    inner.insert(inner.end(), neighbours.begin(), neighbours.end());
    outer[p + 1] = static_cast<int>(inner.size());
  }
  const std::vector<double> zeros(inner.size(), 0.0);
  this->Pattern = Eigen::Map<const SparseMatrix>(this->PointCount, this->PointCount,
    static_cast<Eigen::Index>(inner.size()), outer.data(), inner.data(), zeros.data());
}

DualMeshOperators::SparseMatrix DualMeshOperators::Laplacian(const std::vector<double>* coefficients) const
{
  SparseMatrix matrix = this->Pattern;
  for (int t = 0; t < this->NumberOfTetrahedra(); ++t)
  {
    const auto& tet = this->Tetrahedron(t);
    const Eigen::Matrix<double, 4, 3>& g = this->Gradients[t];
    const double weight = this->Volumes[t] * (coefficients ? (*coefficients)[t] : 1.0);
    const Eigen::Matrix4d local = weight * g * g.transpose();
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        matrix.coeffRef(tet[i], tet[j]) += local(i, j);
      }
    }
  }
  return matrix;
}

Eigen::VectorXd DualMeshOperators::Divergence(const Field3& u) const
{
  Eigen::VectorXd flux = Eigen::VectorXd::Zero(this->PointCount);
  for (int t = 0; t < this->NumberOfTetrahedra(); ++t)
  {
    const auto& tet = this->Tetrahedron(t);
    const Eigen::Matrix<double, 4, 3>& g = this->Gradients[t];
    double divergence = 0;
    for (int k = 0; k < 4; ++k)
    {
      divergence += g.row(k).dot(u.row(tet[k]));
    }
    const double share = this->Volumes[t] / 4.0 * divergence;
    for (int k = 0; k < 4; ++k)
    {
      flux[tet[k]] += share;
    }
  }
  return flux;
}

DualMeshOperators::Field3 DualMeshOperators::GradientIntegral(const Eigen::VectorXd& p) const
{
  Field3 force = Field3::Zero(this->PointCount, 3);
  for (int t = 0; t < this->NumberOfTetrahedra(); ++t)
  {
    const auto& tet = this->Tetrahedron(t);
    const Eigen::Matrix<double, 4, 3>& g = this->Gradients[t];
    Eigen::RowVector3d gradient = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 4; ++k)
    {
      gradient += p[tet[k]] * g.row(k);
    }
    gradient *= this->Volumes[t] / 4.0;
    for (int k = 0; k < 4; ++k)
    {
      force.row(tet[k]) += gradient;
    }
  }
  return force;
}

DualMeshOperators::Field3 DualMeshOperators::DivergenceTranspose(const Eigen::VectorXd& p) const
{
  Field3 force = Field3::Zero(this->PointCount, 3);
  for (int t = 0; t < this->NumberOfTetrahedra(); ++t)
  {
    const auto& tet = this->Tetrahedron(t);
    const Eigen::Matrix<double, 4, 3>& g = this->Gradients[t];
    const double weight = this->Volumes[t] * 0.25 * (p[tet[0]] + p[tet[1]] + p[tet[2]] + p[tet[3]]);
    for (int k = 0; k < 4; ++k)
    {
      force.row(tet[k]) += weight * g.row(k);
    }
  }
  return force;
}

Eigen::VectorXd DualMeshOperators::ApplyStabilization(const std::vector<double>& tau, const Eigen::VectorXd& p) const
{
  const int tetCount = this->NumberOfTetrahedra();
  // Volume-averaged point gradients g_i.
  Field3 pointGradient = this->GradientIntegral(p);
  for (int i = 0; i < this->PointCount; ++i)
  {
    pointGradient.row(i) /= this->LumpedMass[i];
  }
  // y_T = tau_T V_T (grad p_T - mean of g over the tet's points).
  Field3 z = Field3::Zero(this->PointCount, 3); // Q^T y, scaled by 1/m_i below
  Eigen::VectorXd result = Eigen::VectorXd::Zero(this->PointCount);
  std::vector<Eigen::RowVector3d> y(tetCount);
  for (int t = 0; t < tetCount; ++t)
  {
    const auto& tet = this->Tetrahedron(t);
    const Eigen::Matrix<double, 4, 3>& g = this->Gradients[t];
    Eigen::RowVector3d gradient = Eigen::RowVector3d::Zero();
    Eigen::RowVector3d projected = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 4; ++k)
    {
      gradient += p[tet[k]] * g.row(k);
      projected += 0.25 * pointGradient.row(tet[k]);
    }
    y[t] = tau[t] * this->Volumes[t] * (gradient - projected);
    for (int k = 0; k < 4; ++k)
    {
      result[tet[k]] += y[t].dot(g.row(k));  // E^T y
      z.row(tet[k]) += 0.25 * y[t];
    }
  }
  for (int i = 0; i < this->PointCount; ++i)
  {
    z.row(i) /= this->LumpedMass[i];
  }
  // result -= P^T z, with P q = volume-averaged gradient of q.
  for (int t = 0; t < tetCount; ++t)
  {
    const auto& tet = this->Tetrahedron(t);
    const Eigen::Matrix<double, 4, 3>& g = this->Gradients[t];
    Eigen::RowVector3d zSum = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 4; ++k)
    {
      zSum += z.row(tet[k]);
    }
    zSum *= this->Volumes[t] / 4.0;
    for (int k = 0; k < 4; ++k)
    {
      result[tet[k]] -= zSum.dot(g.row(k));
    }
  }
  return result;
}

} // namespace fc
