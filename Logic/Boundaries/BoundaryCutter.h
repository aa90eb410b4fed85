#pragma once
// Turns a vessel surface and the user's inlet and outlet points into the
// capped surface the mesher needs. An end that is already open (a rim near
// the point) is closed with a flat cap; a closed end is cut with a plane
// across the vessel a little inside its tip, and the section is capped.
#include "CappedSurface.h"
#include "Progress.h"

#include <Eigen/Core>

#include <vtkPolyData.h>

#include <vector>

namespace fc {

// endpoints: the inlet first, then the outlets, each on or near its vessel
// end, or inside the lumen a little before it (within 3.5 radii of the tip,
// VesselTip.h). Returns the surface with "BoundaryId" (0 wall, 1 inlet, 2.. outlets)
// and one Boundary per endpoint in the same order. Throws fc::InputError
// naming the endpoint (role and coordinates) when a point is not near the
// surface, two points share one end, an end cannot be cut cleanly, fewer than
// two points are given, or the result is not one closed manifold surface.
CappedSurface CutAndCapBoundaries(vtkPolyData* surface, const std::vector<Eigen::Vector3d>& endpoints,
  const Progress& progress = {});

// "inlet", "outlet 1", ... for endpoint index k (0 = inlet).
std::string BoundaryName(size_t k);

} // namespace fc
