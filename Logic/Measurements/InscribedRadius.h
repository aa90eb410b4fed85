#pragma once
// Maximum inscribed sphere radius along the centerline: the distance from each
// centerline point to the nearest point of the vessel wall.
#include "CenterlineResult.h"
#include "Progress.h"

class vtkPolyData;

namespace fc {

// Fills CenterlineBranch::Radius of every branch. The wall is the set of
// polygons whose "BoundaryId" cell value is fc::WallId when that cell array
// exists (caps excluded, so a point near an outlet is not measured to its cap),
// otherwise every polygon of the surface.
// Throws InputError when the surface is missing or has no wall polygons.
void ComputeInscribedRadius(CenterlineResult& result, vtkPolyData* surface, const Progress& progress = Progress());

} // namespace fc
