#include "InscribedRadius.h"
#include "Errors.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>

#include <cmath>

namespace fc {

namespace {
// Same name as fc::BoundaryIdArrayName (Boundaries/CappedSurface.h); spelled
// here so this stage does not depend on the cutting stage.
constexpr const char* BoundaryIdArrayName = "BoundaryId";

vtkSmartPointer<vtkPolyData> ExtractWall(vtkPolyData* surface)
{
  vtkDataArray* boundaryIds = surface->GetCellData()->GetArray(BoundaryIdArrayName);
  auto wall = vtkSmartPointer<vtkPolyData>::New();
  wall->SetPoints(surface->GetPoints());
  wall->AllocateEstimate(surface->GetNumberOfCells(), 3);
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    const int type = surface->GetCellType(c);
    if (type != VTK_TRIANGLE && type != VTK_QUAD && type != VTK_POLYGON && type != VTK_TRIANGLE_STRIP)
    {
      continue;
    }
    if (boundaryIds && static_cast<int>(boundaryIds->GetComponent(c, 0)) != WallId)
    {
      continue;
    }
    surface->GetCellPoints(c, cellPoints);
    wall->InsertNextCell(type, cellPoints);
  }
  return wall;
}
} // namespace

void ComputeInscribedRadius(CenterlineResult& result, vtkPolyData* surface, const Progress& progress)
{
  if (!surface || !surface->GetPoints() || surface->GetNumberOfCells() == 0)
  {
    throw InputError("inscribed radius: the vessel surface is empty");
  }
  vtkSmartPointer<vtkPolyData> wall = ExtractWall(surface);
  if (wall->GetNumberOfCells() == 0)
  {
    throw InputError(std::string("inscribed radius: the vessel surface has no wall polygons (no cell with ") +
      BoundaryIdArrayName + " = " + std::to_string(WallId) + ")");
  }
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(wall);
  locator->BuildLocator();

  size_t done = 0;
  for (CenterlineBranch& branch : result.Branches)
  {
    branch.Radius.resize(branch.Points.size());
    for (size_t i = 0; i < branch.Points.size(); ++i)
    {
      double x[3] = { branch.Points[i].x(), branch.Points[i].y(), branch.Points[i].z() };
      double closest[3];
      vtkIdType cellId = -1;
      int subId = 0;
      double distance2 = 0;
      locator->FindClosestPoint(x, closest, cellId, subId, distance2);
      if (cellId < 0)
      {
        throw ComputeError("inscribed radius: no wall polygon found near centerline point " + FormatPoint(x));
      }
      branch.Radius[i] = std::sqrt(distance2);
      if (++done % 1024 == 0)
      {
        progress.Check();
      }
    }
  }
}

} // namespace fc
