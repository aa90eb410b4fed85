#pragma once
// The tetrahedral mesh of the lumen: what TetGen produces and the solver,
// the isobar extraction and the outputs read. Plain arrays, no VTK, so the
// numerical stages stay independent of any toolkit.
#include "Boundary.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace fc {

struct TetMesh {
  std::vector<Eigen::Vector3d> Points;          // millimetres, file coordinates
  std::vector<std::array<int, 4>> Tetrahedra;   // positively oriented (volume > 0)
  std::vector<std::array<int, 3>> Faces;        // boundary triangles, normals out of the lumen
  std::vector<int> FaceBoundaryIds;             // WallId, InletId, FirstOutletId + k
  BoundaryList Boundaries;                      // inlet first, then outlets

  int NumberOfPoints() const { return static_cast<int>(this->Points.size()); }
  int NumberOfTetrahedra() const { return static_cast<int>(this->Tetrahedra.size()); }

  // Signed volume of tetrahedron t (positive for the stored orientation).
  double TetrahedronVolume(int t) const;
  // Sum of all tetrahedron volumes.
  double Volume() const;
  // Area of boundary faces with the given id.
  double BoundaryArea(int boundaryId) const;
};

} // namespace fc
