#pragma once
// Local vessel radius at each vertex of a capped surface, the basis of the
// mesh size field.
#include "CappedSurface.h"

#include <vector>

namespace fc {

// Half the distance from each wall vertex to the opposite wall along the
// inward normal, clamped and smoothed over neighbouring vertices; cap-only
// vertices get their cap's radius. boundaryIds: one tag per triangle.
std::vector<double> EstimateLocalRadius(vtkPolyData* surface, const std::vector<int>& boundaryIds,
  const BoundaryList& boundaries);

} // namespace fc
