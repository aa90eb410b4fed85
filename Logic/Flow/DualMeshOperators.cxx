#include "DualMeshOperators.h"
#include "Errors.h"
#include "TwoHalves.h"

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

  // Per tetrahedron, independent: on two threads (with the pattern and
  // Laplacian below, aorta assembly 0.30 -> 0.23-0.26 s, measured).
  ForTwoHalves(tetCount, [&](int begin, int end) {
    for (int t = begin; t < end; ++t)
    {
      const auto& tet = mesh.Tetrahedra[t];
      const Eigen::Vector3d& a = mesh.Points[tet[0]];
      Eigen::Matrix3d edges;
      edges.col(0) = mesh.Points[tet[1]] - a;
      edges.col(1) = mesh.Points[tet[2]] - a;
      edges.col(2) = mesh.Points[tet[3]] - a;
      const double volume = edges.determinant() / 6.0;
      this->Volumes[t] = volume;
      if (!(volume > 0))
      {
        continue; // reported below, the first one in tetrahedron order
      }
      // Rows of the inverse are the gradients of the barycentric coordinates 1..3.
      const Eigen::Matrix3d inverse = edges.inverse();
      Eigen::Matrix<double, 4, 3>& g = this->Gradients[t];
      g.row(1) = inverse.row(0);
      g.row(2) = inverse.row(1);
      g.row(3) = inverse.row(2);
      g.row(0) = -(g.row(1) + g.row(2) + g.row(3));
      double longest = 0;
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          longest = std::max(longest, (mesh.Points[tet[i]] - mesh.Points[tet[j]]).norm());
        }
      }
      this->LongestEdges[t] = longest;
      const Eigen::Vector3d& b = mesh.Points[tet[1]];
      const Eigen::Vector3d& c = mesh.Points[tet[2]];
      const Eigen::Vector3d& d = mesh.Points[tet[3]];
      const double surface = 0.5 * ((b - a).cross(c - a).norm() + (b - a).cross(d - a).norm() +
        (c - a).cross(d - a).norm() + (c - b).cross(d - b).norm());
      this->Inradii[t] = 3 * volume / surface;
    }
  });
  this->LumpedMass = Eigen::VectorXd::Zero(this->PointCount);
  for (int t = 0; t < tetCount; ++t)
  {
    const double volume = this->Volumes[t];
    if (!(volume > 0))
    {
      const Eigen::Vector3d& a = mesh.Points[mesh.Tetrahedra[t][0]];
      throw ComputeError("tetrahedron " + std::to_string(t) + " near " + FormatPoint(a.data()) +
        " has no positive volume; the mesh cannot carry a flow solution");
    }
    for (int k : mesh.Tetrahedra[t])
    {
      this->LumpedMass[k] += volume / 4.0;
    }
  }

  // Each point's tetrahedra, in tetrahedron order.
  this->IncidenceStart.assign(this->PointCount + 1, 0);
  for (const auto& tet : mesh.Tetrahedra)
  {
    for (int k : tet)
    {
      ++this->IncidenceStart[k + 1];
    }
  }
  for (int p = 0; p < this->PointCount; ++p)
  {
    this->IncidenceStart[p + 1] += this->IncidenceStart[p];
  }
  this->Incidence.resize(this->IncidenceStart.back());
  {
    std::vector<int> fill(this->IncidenceStart.begin(), this->IncidenceStart.end() - 1);
    for (int t = 0; t < tetCount; ++t)
    {
      for (int k = 0; k < 4; ++k)
      {
        this->Incidence[fill[mesh.Tetrahedra[t][k]]++] = 4 * t + k;
      }
    }
  }

  // Point adjacency pattern, built once and shared by every matrix: from
  // each point's tetrahedra, without the 16 triplets per tetrahedron that
  // setFromTriplets needs (75 MB of transients on the aorta's 164k tets).
  // Rows are independent: each half of the points builds its own rows.
  std::vector<int> halfInner[2];
  std::vector<int> outer(this->PointCount + 1, 0);
  const int middle = this->PointCount / 2;
  ForTwoHalves(this->PointCount, [&](int begin, int end) {
    std::vector<int>& inner = halfInner[begin == 0 ? 0 : 1];
    inner.reserve(static_cast<size_t>(end - begin) * 16);
    std::vector<int> seen(this->PointCount, -1), neighbours;
    for (int p = begin; p < end; ++p)
    {
      neighbours.clear();
      for (int i = this->IncidenceStart[p]; i < this->IncidenceStart[p + 1]; ++i)
      {
        for (int k : mesh.Tetrahedra[this->Incidence[i] / 4])
        {
          if (seen[k] != p)
          {
            seen[k] = p;
            neighbours.push_back(k);
          }
        }
      }
      std::sort(neighbours.begin(), neighbours.end());
      inner.insert(inner.end(), neighbours.begin(), neighbours.end());
      outer[p + 1] = static_cast<int>(inner.size()); // offset within the half, shifted below
    }
  });
  // Written straight into the matrix: no temporary copy of the pattern.
  const int firstHalfSize = static_cast<int>(halfInner[0].size());
  for (int p = middle; p < this->PointCount; ++p)
  {
    outer[p + 1] += firstHalfSize;
  }
  this->Pattern.resize(this->PointCount, this->PointCount);
  this->Pattern.resizeNonZeros(outer.back());
  std::copy(outer.begin(), outer.end(), this->Pattern.outerIndexPtr());
  int* patternInner = this->Pattern.innerIndexPtr();
  std::copy(halfInner[0].begin(), halfInner[0].end(), patternInner);
  std::copy(halfInner[1].begin(), halfInner[1].end(), patternInner + firstHalfSize);
  std::fill(this->Pattern.valuePtr(), this->Pattern.valuePtr() + outer.back(), 0.0);
}

DualMeshOperators::SparseMatrix DualMeshOperators::Laplacian(const std::vector<double>* coefficients) const
{
  // Row by row from each point's tetrahedra (the pattern is symmetric, so a
  // column of this column-major matrix is a row): rows are independent, each
  // entry summed in tetrahedron order, on two threads.
  SparseMatrix matrix = this->Pattern;
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  double* value = matrix.valuePtr();
  ForTwoHalves(this->PointCount, [&](int begin, int end) {
    for (int p = begin; p < end; ++p)
    {
      const int* rowBegin = inner + outer[p];
      const int* rowEnd = inner + outer[p + 1];
      double* rowValue = value + outer[p];
      for (int i = this->IncidenceStart[p]; i < this->IncidenceStart[p + 1]; ++i)
      {
        const int t = this->Incidence[i] / 4;
        const int a = this->Incidence[i] % 4;
        const auto& tet = this->Tetrahedron(t);
        const Eigen::Matrix<double, 4, 3>& g = this->Gradients[t];
        const double weight = this->Volumes[t] * (coefficients ? (*coefficients)[t] : 1.0);
        const Eigen::RowVector3d weighted = weight * g.row(a);
        for (int b = 0; b < 4; ++b)
        {
          const int* column = std::lower_bound(rowBegin, rowEnd, tet[b]);
          rowValue[column - rowBegin] += weighted.dot(g.row(b));
        }
      }
    }
  });
  return matrix;
}

Eigen::VectorXd DualMeshOperators::Divergence(const Field3& u, int firstTet, int endTet) const
{
  Eigen::VectorXd flux = Eigen::VectorXd::Zero(this->PointCount);
  for (int t = firstTet; t < endTet; ++t)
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

DualMeshOperators::Field3 DualMeshOperators::DivergenceTranspose(const Eigen::VectorXd& p, int firstTet, int endTet) const
{
  Field3 force = Field3::Zero(this->PointCount, 3);
  for (int t = firstTet; t < endTet; ++t)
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
