#pragma once
// The tetrahedron quality of paper eq. 5-6, used to drop the slivers of a
// Delaunay tetrahedralization of the pressure samples.
#include "TetMesh.h"

#include <Eigen/Core>

namespace fc {

// q = 12 / sqrt(2) * V / l_rms^3, l_rms = sqrt(mean of the six squared edge
// lengths). 1 for the regular tetrahedron, 0 for a flat one, negative when
// inverted (signed volume). 0 for a tetrahedron with all corners equal.
double TetrahedronQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
  const Eigen::Vector3d& c, const Eigen::Vector3d& d);

// The mesh with only the tetrahedra of quality > minimumQuality (points,
// boundaries kept; boundary faces dropped since they no longer match).
// Throws fc::InputError when minimumQuality is outside [0, 1).
TetMesh FilterTetrahedraByQuality(const TetMesh& mesh, double minimumQuality);

} // namespace fc
