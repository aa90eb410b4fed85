#pragma once
// A vessel surface whose inlet and outlets have been cut and closed with flat
// caps: the input of the tetrahedral mesher.
//
// Surface: triangles only, one closed manifold component, normals pointing out
// of the lumen, and a vtkIntArray cell array "BoundaryId" holding fc::WallId,
// fc::InletId or fc::FirstOutletId + k for each triangle.
#include "Boundary.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace fc {

struct CappedSurface {
  vtkSmartPointer<vtkPolyData> Surface;
  BoundaryList Boundaries; // inlet first, then outlets, Ids matching "BoundaryId"
};

constexpr const char* BoundaryIdArrayName = "BoundaryId";

} // namespace fc
