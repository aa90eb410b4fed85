#pragma once
// Tetrahedral mesh of the lumen enclosed by a capped surface (TetGen 1.5).
#include "CappedSurface.h"
#include "MeshParameters.h"
#include "Progress.h"
#include "TetMesh.h"

#include <Eigen/Core>
#include <vector>

namespace fc {

// Quality tetrahedral mesh of the closed capped surface. Boundary faces keep
// the surface's BoundaryId tags (wall, inlet, outlets) and face outward;
// tetrahedra are positively oriented; Boundaries are copied from the surface.
// Throws InputError for a surface without triangles or tags, ComputeError when
// TetGen fails (e.g. the surface intersects itself).
TetMesh MeshLumen(const CappedSurface& surface, const MeshParameters& parameters = MeshParameters(),
  const Progress& progress = Progress());

// Delaunay tetrahedralization of a point cloud (no boundary constraints). The
// convex hull faces are returned as WallId faces; no Boundaries.
TetMesh DelaunayTetrahedralize(const std::vector<Eigen::Vector3d>& points);

} // namespace fc
