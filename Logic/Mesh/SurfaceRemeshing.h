#pragma once
// A capped surface whose wall is too coarse to mesh as it is, remeshed to the
// size field before TetGen sees it. Decimated models (planning tools, a model
// decimated in Slicer) have walls of long slivers; TetGen's own refinement of
// such a wall (-q without -Y) splits them in place and then has to restore
// the quality of every tetrahedron at a sliver, whatever the size asked for:
// on the benchmark's decimated 12-outlet tree it made 216k tetrahedra at 4
// cells across and still 128k at 2. An isotropic remesh (split, collapse,
// flip, tangential smoothing, projection back onto the input: Botsch and
// Kobbelt, "A remeshing approach to multiresolution modeling", 2004) gives
// TetGen well-shaped triangles of the asked size, which it keeps (-Y).
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <vector>

namespace fc {

struct RemeshedSurface {
  // Triangles with the input's "BoundaryId" of each; null when no remesh
  // could be made that keeps the surface closed and manifold.
  vtkSmartPointer<vtkPolyData> Surface;
  std::vector<int> BoundaryIds; // of each triangle of Surface, as its cell array holds them
  // Each of the input's point fields at the new points, interpolated on the
  // input triangle a point lies on.
  std::vector<std::vector<double>> PointFields;
};

// Remeshes `surface` (a closed, consistently oriented triangle surface) so
// that no edge is longer than maximumEdgeLength (a field on the input points,
// interpolated) and none much shorter than 0.6 of it. Every
// new point lies on the input surface, on a triangle of the same BoundaryId:
// the borders between boundary ids (the rims of the caps) are kept as edges,
// only split. pointFields are further per-point fields carried to the result.
RemeshedSurface RemeshToEdgeLength(vtkPolyData* surface, const std::vector<int>& boundaryIds,
  const std::vector<double>& maximumEdgeLength, const std::vector<std::vector<double>>& pointFields);

} // namespace fc
