#pragma once
// Isobaric surfaces of a piecewise-linear pressure field by marching
// tetrahedra (paper 3.3), split into connected pieces.
#include "IsobarSet.h"

#include "Progress.h"
#include "TetMesh.h"

#include <vector>

namespace fc {

// Extracts the isosurfaces of `pressure` (one value per mesh point) at the
// given levels (strictly ascending). A vertex whose pressure equals a level
// counts as above it, so every tetrahedron yields a closed-up, consistent
// surface. Each tetrahedron is visited once and only the levels within its
// pressure range are computed: the work is proportional to the output.
// Pieces are the connected components (through shared edge vertices) of each
// level; triangle normals point downstream (towards lower pressure).
// meshFaces: FindTetFaces(mesh) when known (IsobarSet::MeshFaces of an
// earlier extraction on the same mesh); found here otherwise.
// Throws fc::InputError for a pressure array of the wrong size, non-finite
// values or unsorted levels.
IsobarSet ExtractIsobars(const TetMesh& mesh, const std::vector<double>& pressure,
  const std::vector<double>& levels, const Progress& progress = Progress(),
  std::shared_ptr<const TetFaces> meshFaces = nullptr);

} // namespace fc
