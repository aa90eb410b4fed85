#pragma once
// Pairs of triangles of a surface that cross each other. TetGen 1.5 as
// packaged crashes on a self-intersecting surface, and its own check (-d)
// costs about half a second on the aorta; this uniform-grid search with an
// exact-topology triangle-triangle test is much cheaper.
#include "Progress.h"

#include <vtkPolyData.h>

#include <Eigen/Core>
#include <array>
#include <vector>

namespace fc {

struct TriangleIntersection {
  int TriangleA = -1;
  int TriangleB = -1;
  Eigen::Vector3d Point = Eigen::Vector3d::Zero(); // a point near where they cross
};

// Pairs of triangles that share more than their common vertices or edge:
// crossing triangles, a vertex or edge piercing another triangle, coplanar
// overlaps, triangles folded onto a neighbour across a shared edge or vertex,
// and duplicated triangles. Neighbours that only share a vertex or an edge
// are not reported. Stops after maxPairs pairs.
std::vector<TriangleIntersection> FindSelfIntersections(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 3>>& triangles, size_t maxPairs = 1000, const Progress& progress = Progress());

// The same for the triangles of a surface (cells of three points; triangle
// indices are cell ids).
std::vector<TriangleIntersection> FindSelfIntersections(vtkPolyData* surface, size_t maxPairs = 1000,
  const Progress& progress = Progress());

} // namespace fc
