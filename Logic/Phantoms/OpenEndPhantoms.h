#pragma once
// Vessel surfaces opened at their ends by a cut that is not a plane across
// the vessel, as a hand-clipped model or a ragged segmentation end gives
// them: a tilted plane, a warped (wavy) cut, or a saw-tooth.
#include "MarchingCubesPhantoms.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace fc {

enum class RimShape {
  Tilted,   // a plane tilted 25 degrees off the cross-section
  Warped,   // a cross-section bent by a two-lobed wave of amplitude 0.35 R
  SawTooth, // six teeth of height 0.5 R around the vessel
};

// The phantom's surface with each end cut away `depth` (in end radii) inside
// the end along the axis, along a rim of the given shape; the cut follows
// the surface's triangles exactly (vtkClipPolyData), so the surface stays
// manifold and open at one rim per end.
vtkSmartPointer<vtkPolyData> OpenVesselEnds(const MarchingCubesPhantom& phantom, RimShape shape, double depth = 1.0);

} // namespace fc
