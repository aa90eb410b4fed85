#pragma once
// The paper's route to the isobars (3.3): Delaunay-tetrahedralize the
// pressure samples again, drop the slivers (quality q <= q', eq. 5-6) and the
// tetrahedra outside the lumen, and march on what is left.
#include "Progress.h"
#include "TetMesh.h"

namespace fc {

// The tetrahedra of `delaunay` (built on the lumen mesh's points, same order)
// whose quality exceeds minimumQuality and whose centroid lies inside `lumen`:
// the Delaunay of the point cloud fills its convex hull, so a bend or a
// bifurcation gets bridged by tetrahedra outside the vessel.
// Throws fc::InputError when the point sets differ or minimumQuality is
// outside [0, 1).
TetMesh KeepLumenTetrahedra(const TetMesh& delaunay, const TetMesh& lumen, double minimumQuality,
  const Progress& progress = Progress());

// DelaunayTetrahedralize(lumen.Points) (Logic/Mesh/LumenMesher.h) followed by
// KeepLumenTetrahedra. Throws fc::ComputeError when the library was built
// without the Mesh stage, or when the Delaunay step changed the point set.
TetMesh RetetrahedralizePressureSamples(const TetMesh& lumen, double minimumQuality,
  const Progress& progress = Progress());

} // namespace fc
