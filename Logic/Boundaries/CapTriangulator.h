#pragma once
// A flat (or nearly flat) cap closing a rim: concentric rings scaled from the
// rim toward its centroid, zipped together, then relaxed and made Delaunay,
// so that the triangles have about the rim's edge length and no slivers.
// TetGen keeps these triangles as they are.
#include <Eigen/Core>

#include <array>
#include <vector>

namespace fc {

struct CapTriangulation {
  bool Valid = false;
  // New points inside the cap; triangles index the rim points first
  // (0 .. rim size - 1) and these points after them.
  std::vector<Eigen::Vector3d> InteriorPoints;
  std::vector<std::array<int, 3>> Triangles; // oriented to close the wall: opposite to the rim's direction
  double MinimumAngle = 0;                   // degrees
};

// rim: the loop in the direction the wall's edges run (as FindOpenRims and
// ApplyPlaneCut give it). The cap's outward normal follows from that order.
CapTriangulation TriangulateCap(const std::vector<Eigen::Vector3d>& rim);

} // namespace fc
