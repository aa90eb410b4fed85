#pragma once
// Rims left by a cut (or by whoever opened the surface) often have a few very
// short edges, where the plane passed close to a mesh point. A cap built on
// such a rim would need slivers there, so those edges are collapsed first.
#include "TriangleMesh.h"

#include <vector>

namespace fc {

// Collapses rim edges shorter than minimumLength into their midpoints while
// the wall stays manifold and no wall triangle folds over. rim: point ids in
// wall direction; returns the shortened rim. Removed triangles disappear from
// mesh; points stay (unused).
std::vector<int> CollapseShortRimEdges(TriangleMesh& mesh, std::vector<int> rim, double minimumLength);

// Mean length of the rim's own edges (closed loop).
double MeanRimEdgeLength(const TriangleMesh& mesh, const std::vector<int>& rim);

// Mean length of the wall edges that touch the rim but do not lie on it: the
// local mesh size a cap should match (the rim's own when there are none).
double MeanEdgeLengthAroundRim(const TriangleMesh& mesh, const std::vector<int>& rim);

} // namespace fc
