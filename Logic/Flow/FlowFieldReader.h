#pragma once
// The way back from a flow.vtu grid (NewFlowFieldGrid, or a saved file) to the
// lumen mesh and its pressure, so the solver and the centerline stage can
// start from a grid alone: re-tuning the tree re-reads the flow, it does not
// re-mesh and re-solve.
//
// The grid carries the inlet and outlets in field data, one tuple per
// boundary, inlet first: BoundaryIds (int), BoundaryNames (string),
// BoundaryCenters, BoundaryNormals, BoundaryRequestedPoints (3 components, mm),
// BoundaryAreas (mm^2), BoundaryRadii (mm). A grid without them (flow.vtu
// written before they existed) gets boundaries measured from its cap
// triangles: area centroid, area-weighted outward normal, area.
#include "Boundary.h"
#include "TetMesh.h"

#include <string>
#include <vector>

class vtkFieldData;
class vtkUnstructuredGrid;

namespace fc {

void AddBoundaryFieldData(vtkFieldData* fieldData, const BoundaryList& boundaries);

// Tetrahedra (VTK_TETRA cells, in order), boundary faces (VTK_TRIANGLE cells
// with cell data BoundaryId >= 0, in order) and boundaries of the grid. `what`
// names the grid in messages. Throws InputError for a grid without points,
// tetrahedra, BoundaryId, an inlet or an outlet.
TetMesh TetMeshFromFlowFieldGrid(vtkUnstructuredGrid* grid, const std::string& what);

// Point data "pressure" (Pa), one value per point. Throws InputError when it is
// missing or does not match the points.
std::vector<double> PressureFromFlowFieldGrid(vtkUnstructuredGrid* grid, const std::string& what);

} // namespace fc
