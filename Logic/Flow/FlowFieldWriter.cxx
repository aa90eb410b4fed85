#include "FlowFieldWriter.h"
#include "Errors.h"
#include "FlowFieldReader.h"
#include "VtkXmlFile.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace fc {

vtkUnstructuredGrid* NewFlowFieldGrid(const TetMesh& mesh, const FlowField* field)
{
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.NumberOfPoints());
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    points->SetPoint(i, mesh.Points[i].data());
  }
  grid->SetPoints(points);
  grid->Allocate(mesh.NumberOfTetrahedra() + static_cast<vtkIdType>(mesh.Faces.size()));
  vtkNew<vtkIntArray> boundaryIds;
  boundaryIds->SetName("BoundaryId");
  for (const auto& tet : mesh.Tetrahedra)
  {
    const vtkIdType ids[4] = { tet[0], tet[1], tet[2], tet[3] };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    boundaryIds->InsertNextValue(-1);
  }
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    const vtkIdType ids[3] = { mesh.Faces[f][0], mesh.Faces[f][1], mesh.Faces[f][2] };
    grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
    boundaryIds->InsertNextValue(mesh.FaceBoundaryIds[f]);
  }
  grid->GetCellData()->AddArray(boundaryIds);
  AddBoundaryFieldData(grid->GetFieldData(), mesh.Boundaries);
  if (field)
  {
    vtkNew<vtkDoubleArray> pressure;
    pressure->SetName("pressure");
    pressure->SetNumberOfValues(mesh.NumberOfPoints());
    vtkNew<vtkDoubleArray> velocity;
    velocity->SetName("velocity");
    velocity->SetNumberOfComponents(3);
    velocity->SetNumberOfTuples(mesh.NumberOfPoints());
    for (int i = 0; i < mesh.NumberOfPoints(); ++i)
    {
      pressure->SetValue(i, field->Pressure[i]);
      velocity->SetTuple(i, field->Velocity[i].data());
    }
    grid->GetPointData()->AddArray(pressure);
    grid->GetPointData()->AddArray(velocity);
    grid->GetPointData()->SetActiveScalars("pressure");
    grid->GetPointData()->SetActiveVectors("velocity");
  }
  return grid;
}

void WriteFlowField(const std::string& path, const TetMesh& mesh, const FlowField& field)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  grid.TakeReference(NewFlowFieldGrid(mesh, &field));
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1); // zlib's fastest: aorta 0.18-0.24 -> 0.11-0.17 s, file +3 % (measured)
  WriteVtkXmlFile(writer, grid, path);
}

} // namespace fc
