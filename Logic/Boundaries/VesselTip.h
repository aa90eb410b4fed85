#pragma once
// An endpoint placed inside the lumen a little before a rounded or flat
// vessel end (as in a slice view), or clicked on the side of the wall there,
// has its nearest surface point on the side wall, not on the end: a cut
// across the surface's normal there would run along the vessel. The end it
// means is found along the vessel's local axis instead.
#include "TriangleMesh.h"

#include <Eigen/Core>

#include <optional>

namespace fc {

struct VesselTip {
  Eigen::Vector3d Point = Eigen::Vector3d::Zero(); // the surface point farthest out along the axis
  int Triangle = -1;                               // a triangle that uses it
  Eigen::Vector3d Axis = Eigen::Vector3d::Zero();  // outward, toward the tip
  double Radius = 0;                               // the vessel's radius at the wall point
};

// From wallPoint (on the surface, outward normal `normal`): the lumen's
// width across it (a ray to the opposite wall), the axis of the surface
// points within three radii of the lumen's centre there (their principal
// direction), and the end of the vessel along it: the side on which the
// surface stops within 3.5 radii. Empty when the ray leaves the surface,
// or when the vessel goes on both ways (the point is not near an end).
std::optional<VesselTip> FindVesselTipNear(const TriangleMesh& mesh, const Eigen::Vector3d& wallPoint,
  const Eigen::Vector3d& normal);

} // namespace fc
