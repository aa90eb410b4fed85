#include "IsobarOutput.h"
#include "CenterlinePolyData.h"
#include "Errors.h"
#include "IsobarLevels.h"
#include "IsobarPolyData.h"
#include "MarchingTetrahedra.h"

#include <algorithm>

namespace fc {

vtkSmartPointer<vtkPolyData> BuildIsobarSurfaces(const TetMesh& mesh, const std::vector<double>& pressure,
  int numberOfLevels)
{
  if (pressure.empty())
  {
    throw InputError("isobars: the pressure field is empty");
  }
  const auto range = std::minmax_element(pressure.begin(), pressure.end());
  if (!(*range.second > *range.first))
  {
    throw InputError("isobars: the pressure field is constant");
  }
  const std::vector<double> levels = UniformPressureLevels(*range.first, *range.second, numberOfLevels);
  return IsobarsToPolyData(ExtractIsobars(mesh, pressure, levels));
}

void WriteIsobarSurfaces(const TetMesh& mesh, const std::vector<double>& pressure, const std::string& path,
  int numberOfLevels)
{
  WritePolyDataFile(BuildIsobarSurfaces(mesh, pressure, numberOfLevels), path);
}

} // namespace fc
