#pragma once
// Point-in-mesh queries on a tetrahedral mesh through a uniform bucket grid
// of tetrahedron bounding boxes: no VTK, built in one pass.
#include "TetMesh.h"

#include <Eigen/Core>
#include <vector>

namespace fc {

class TetMeshLocator {
public:
  // Keeps a reference to mesh: it must outlive the locator.
  explicit TetMeshLocator(const TetMesh& mesh);

  // Index of a tetrahedron containing point (barycentric coordinates
  // >= -tolerance), or -1 when the point is outside the mesh.
  int FindTetrahedron(const Eigen::Vector3d& point, double tolerance = 1e-9) const;
  bool Contains(const Eigen::Vector3d& point) const { return this->FindTetrahedron(point) >= 0; }

private:
  long long BucketIndex(int i, int j, int k) const;
  const TetMesh& Mesh;
  Eigen::Vector3d Origin;
  Eigen::Vector3d Spacing;
  int Dimensions[3] = { 1, 1, 1 };
  std::vector<int> BucketStart; // CSR over buckets
  std::vector<int> BucketTets;
};

} // namespace fc
