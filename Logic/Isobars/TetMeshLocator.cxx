#include "TetMeshLocator.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace fc {

TetMeshLocator::TetMeshLocator(const TetMesh& mesh)
  : Mesh(mesh)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(0), hi = Eigen::Vector3d::Constant(0);
  if (!mesh.Points.empty())
  {
    lo = hi = mesh.Points[0];
    for (const Eigen::Vector3d& p : mesh.Points)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  // About one tetrahedron per bucket.
  const Eigen::Vector3d size = (hi - lo).cwiseMax(1e-12);
  const double cells = std::max(1, mesh.NumberOfTetrahedra());
  const double h = std::cbrt(size.prod() / cells);
  for (int d = 0; d < 3; ++d)
  {
    this->Dimensions[d] = std::clamp(static_cast<int>(std::ceil(size[d] / h)), 1, 512);
  }
  this->Origin = lo;
  for (int d = 0; d < 3; ++d)
  {
    this->Spacing[d] = size[d] / this->Dimensions[d];
  }

  const long long buckets = static_cast<long long>(this->Dimensions[0]) * this->Dimensions[1] * this->Dimensions[2];
  this->BucketStart.assign(buckets + 1, 0);
  auto range = [this](const std::array<int, 4>& tet, int lo3[3], int hi3[3]) {
    Eigen::Vector3d a = this->Mesh.Points[tet[0]], b = a;
    for (int k = 1; k < 4; ++k)
    {
      a = a.cwiseMin(this->Mesh.Points[tet[k]]);
      b = b.cwiseMax(this->Mesh.Points[tet[k]]);
    }
    for (int d = 0; d < 3; ++d)
    {
      lo3[d] = std::clamp(static_cast<int>(std::floor((a[d] - this->Origin[d]) / this->Spacing[d])), 0, this->Dimensions[d] - 1);
      hi3[d] = std::clamp(static_cast<int>(std::floor((b[d] - this->Origin[d]) / this->Spacing[d])), 0, this->Dimensions[d] - 1);
    }
  };
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<int> fill;
    if (pass == 1)
    {
      for (long long b = 0; b < buckets; ++b)
      {
        this->BucketStart[b + 1] += this->BucketStart[b];
      }
      this->BucketTets.resize(this->BucketStart[buckets]);
      fill.assign(this->BucketStart.begin(), this->BucketStart.end() - 1);
    }
    for (int t = 0; t < mesh.NumberOfTetrahedra(); ++t)
    {
      int lo3[3], hi3[3];
      range(mesh.Tetrahedra[t], lo3, hi3);
      for (int i = lo3[0]; i <= hi3[0]; ++i)
        for (int j = lo3[1]; j <= hi3[1]; ++j)
          for (int k = lo3[2]; k <= hi3[2]; ++k)
          {
            const long long b = this->BucketIndex(i, j, k);
            if (pass == 0)
              ++this->BucketStart[b + 1];
            else
              this->BucketTets[fill[b]++] = t;
          }
    }
  }
}

long long TetMeshLocator::BucketIndex(int i, int j, int k) const
{
  return (static_cast<long long>(k) * this->Dimensions[1] + j) * this->Dimensions[0] + i;
}

int TetMeshLocator::FindTetrahedron(const Eigen::Vector3d& point, double tolerance) const
{
  int ijk[3];
  for (int d = 0; d < 3; ++d)
  {
    const double u = (point[d] - this->Origin[d]) / this->Spacing[d];
    if (u < -1e-9 * this->Dimensions[d] || u > this->Dimensions[d] * (1 + 1e-9))
    {
      return -1;
    }
    ijk[d] = std::clamp(static_cast<int>(std::floor(u)), 0, this->Dimensions[d] - 1);
  }
  const long long b = this->BucketIndex(ijk[0], ijk[1], ijk[2]);
  for (int s = this->BucketStart[b]; s < this->BucketStart[b + 1]; ++s)
  {
    const int t = this->BucketTets[s];
    const auto& tet = this->Mesh.Tetrahedra[t];
    const Eigen::Vector3d& a = this->Mesh.Points[tet[0]];
    Eigen::Matrix3d m;
    m.col(0) = this->Mesh.Points[tet[1]] - a;
    m.col(1) = this->Mesh.Points[tet[2]] - a;
    m.col(2) = this->Mesh.Points[tet[3]] - a;
    const double det = m.determinant();
    if (det == 0)
    {
      continue;
    }
    const Eigen::Vector3d w = m.inverse() * (point - a);
    if (w.minCoeff() >= -tolerance && w.sum() <= 1 + tolerance)
    {
      return t;
    }
  }
  return -1;
}

} // namespace fc
