#pragma once
// An open vessel end whose rim is not planar (clipped by hand, a ragged
// segmentation end): a flat cap across a warped rim can cut the wall. Such an
// end is trimmed back to a clean plane cut perpendicular to the local vessel
// axis just inside the rim, and every cap is checked against the wall.
#include "Progress.h"
#include "TriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace fc {

// A closed loop's mean plane: its mean point, the unit area vector of the
// loop as given (UnitZ for a loop of no area) and sqrt(area / pi).
struct RimPlane {
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  Eigen::Vector3d Normal = Eigen::Vector3d::UnitZ();
  double Radius = 0;
};
RimPlane FitRimPlane(const std::vector<Eigen::Vector3d>& loop);

// Largest distance of a rim point from the rim's mean plane, over the rim's
// radius (sqrt(area / pi)): 0 for a planar rim, tilted or not.
double RimWarp(const TriangleMesh& mesh, const std::vector<int>& rim);

// A triangle labelled capLabel that crosses a wall triangle (pairs sharing a
// point are not tested); sets *where to a point near the crossing.
bool CapCrossesWall(const TriangleMesh& mesh, int capLabel, Eigen::Vector3d* where);

// Cuts the open end bounded by rim (point ids in wall direction) with a plane
// perpendicular to the vessel axis there, just inside the rim's deepest
// point, and removes what lies beyond. Returns the new, planar rim in wall
// direction; empty, with mesh unchanged, when no clean cut was found.
std::vector<int> TrimOpenEnd(TriangleMesh& mesh, const std::vector<int>& rim, const Progress& progress = {});

} // namespace fc
