#pragma once
// The centerline as VTK polydata, the way Slicer and VMTK users load it:
// centerline.vtp (one polyline per branch segment) and paths.vtp (one
// polyline per outlet, inlet to outlet, the trunk repeated as VMTK does).
//
// Point data: Radius (inscribed) with its VMTK alias MaximumInscribedSphereRadius,
// EquivalentRadius, Pressure, Abscissa with its VMTK alias Abscissas. An
// attribute that no branch has is left out; one that only some branches have
// is NaN on the others.
#include "CenterlineResult.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <string>

namespace fc {

// Cell data: BranchId, ParentBranchId (vtkIntArray), EndBoundaryId (-1 inside the tree).
vtkSmartPointer<vtkPolyData> BuildCenterlinePolyData(const CenterlineResult& result);
// Cell data: OutletId (boundary id, vtkIntArray), OutletName (vtkStringArray),
// PathLength (mm); field data OutletNames. Point data also BranchId.
vtkSmartPointer<vtkPolyData> BuildPathsPolyData(const CenterlineResult& result);

// Binary, appended, zlib-compressed vtkXMLPolyDataWriter output written to a
// temporary file beside `path` and renamed into place on success. Throws
// InputError naming the path when the folder is missing or unwritable or the
// writer fails; an existing file is then left untouched.
void WritePolyDataFile(vtkPolyData* polyData, const std::string& path);

void WriteCenterlinePolyData(const CenterlineResult& result, const std::string& path);
void WritePathsPolyData(const CenterlineResult& result, const std::string& path);

} // namespace fc
