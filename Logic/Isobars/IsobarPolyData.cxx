#include "IsobarPolyData.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>

namespace fc {

vtkSmartPointer<vtkPolyData> IsobarsToPolyData(const IsobarSet& isobars)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(isobars.Points.size()));
  for (size_t i = 0; i < isobars.Points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), isobars.Points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> level, piece;
  vtkNew<vtkDoubleArray> pressure;
  level->SetName("Level");
  piece->SetName("Piece");
  pressure->SetName("Pressure");
  const vtkIdType n = static_cast<vtkIdType>(isobars.Triangles.size());
  level->SetNumberOfValues(n);
  piece->SetNumberOfValues(n);
  pressure->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto& t = isobars.Triangles[i];
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
    const IsobarPiece& p = isobars.Pieces[isobars.TrianglePiece[i]];
    level->SetValue(i, p.Level);
    piece->SetValue(i, isobars.TrianglePiece[i]);
    pressure->SetValue(i, p.Pressure);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(polys);
  polyData->GetCellData()->AddArray(level);
  polyData->GetCellData()->AddArray(piece);
  polyData->GetCellData()->AddArray(pressure);
  return polyData;
}

} // namespace fc
