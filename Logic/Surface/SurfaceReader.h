#pragma once
// Reads a vessel surface from STL (ASCII or binary), VTP, OBJ or PLY and
// returns it ready for the later stages: triangles only, duplicate points
// merged, zero-area triangles removed, consistently oriented with point and
// cell normals (pointing outward when the surface is closed).
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace fc {

// Throws fc::InputError naming the file and the problem: missing, empty,
// unreadable or truncated file, unknown extension, no triangles, NaN or
// infinite coordinates. Keeps the cell array "ModelFaceID" when present;
// other point and cell arrays are dropped.
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path);

// The cleaning part of ReadSurface, for surfaces that come from memory
// (a Slicer model node). what names the surface in error messages.
vtkSmartPointer<vtkPolyData> PrepareSurface(vtkPolyData* input, const std::string& what);

} // namespace fc
