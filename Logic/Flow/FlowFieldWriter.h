#pragma once
// flow.vtu: the lumen mesh with the flow on it, for ParaView or Slicer.
// Tetrahedra and boundary triangles in one grid; point data "pressure" (Pa)
// and "velocity" (mm/s); cell data "BoundaryId" (-1 for tetrahedra, the face
// tag for triangles); field data describing the inlet and outlets (see
// FlowFieldReader.h), so the grid alone is enough to solve or to extract the
// centerline again.
#include "FlowField.h"
#include "TetMesh.h"

#include <string>

class vtkUnstructuredGrid;

namespace fc {

// field may be null: the mesh and its boundaries only (the mesher's output).
vtkUnstructuredGrid* NewFlowFieldGrid(const TetMesh& mesh, const FlowField* field);
// Writes atomically; throws InputError naming the path on failure.
void WriteFlowField(const std::string& path, const TetMesh& mesh, const FlowField& field);

} // namespace fc
