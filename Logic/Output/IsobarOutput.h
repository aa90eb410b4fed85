#pragma once
// isobars.vtp: a few isobaric surfaces of the pressure field for the report's
// picture (the pieces the centerline was built from are far too many to see).
#include "TetMesh.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <string>
#include <vector>

namespace fc {

// numberOfLevels uniform levels between the extreme pressures (paper eq. 7),
// triangles with cell arrays Level, Piece, Pressure. InputError for a pressure
// array that does not match the mesh or numberOfLevels < 2.
vtkSmartPointer<vtkPolyData> BuildIsobarSurfaces(const TetMesh& mesh, const std::vector<double>& pressure,
  int numberOfLevels = 24);
void WriteIsobarSurfaces(const TetMesh& mesh, const std::vector<double>& pressure, const std::string& path,
  int numberOfLevels = 24);

} // namespace fc
