#pragma once
// The isobaric surfaces as VTK triangles, for display and reports.
#include "IsobarSet.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace fc {

// Triangles of every piece with cell arrays "Level" (int), "Piece" (int) and
// "Pressure" (double); normals are not stored (triangle order is downstream).
vtkSmartPointer<vtkPolyData> IsobarsToPolyData(const IsobarSet& isobars);

} // namespace fc
