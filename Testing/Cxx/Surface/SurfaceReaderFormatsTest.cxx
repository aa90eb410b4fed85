// Every supported format round-trips through ReadSurface: same triangles,
// points merged, closed, normals outward, ModelFaceID kept (VTP).
#include "SurfaceCheck.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkReverseSense.h>
#include <vtkSTLWriter.h>
#include <vtkSphereSource.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>

namespace {

int CheckSphere(vtkPolyData* surface, vtkIdType expectedTriangles, vtkIdType expectedPoints, const char* format)
{
  std::printf("%s: %lld points, %lld triangles\n", format, static_cast<long long>(surface->GetNumberOfPoints()),
    static_cast<long long>(surface->GetNumberOfPolys()));
  FC_CHECK(surface->GetNumberOfPolys() == expectedTriangles);
  FC_CHECK(surface->GetNumberOfPoints() == expectedPoints);
  const fc::SurfaceDefects defects = fc::AnalyseSurface(surface);
  FC_CHECK(defects.IsClosedManifoldSingleComponent());
  FC_CHECK(defects.NumberOfInconsistentEdges == 0);
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  FC_CHECK(normals != nullptr);
  // On a sphere about the origin every point normal points away from it.
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3], n[3];
    surface->GetPoint(i, p);
    normals->GetTuple(i, n);
    FC_CHECK(p[0] * n[0] + p[1] * n[1] + p[2] * n[2] > 0);
  }
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(5);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  vtkPolyData* source = sphere->GetOutput();
  const vtkIdType triangles = source->GetNumberOfPolys();
  const vtkIdType points = source->GetNumberOfPoints();

  // Reversed triangles, to see that the reader orients them outward again,
  // and a face id array that must survive.
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(source);
  reverse->ReverseCellsOn();
  reverse->Update();
  vtkNew<vtkPolyData> inverted;
  inverted->DeepCopy(reverse->GetOutput());
  inverted->GetPointData()->Initialize();
  vtkNew<vtkIntArray> faceIds;
  faceIds->SetName("ModelFaceID");
  for (vtkIdType c = 0; c < inverted->GetNumberOfCells(); ++c)
  {
    faceIds->InsertNextValue(c % 3 + 1);
  }
  inverted->GetCellData()->AddArray(faceIds);

  {
    vtkNew<vtkSTLWriter> writer;
    writer->SetInputData(inverted);
    writer->SetFileName(fctest::OutputFile("sphere-ascii.stl").c_str());
    writer->SetFileTypeToASCII();
    FC_CHECK(writer->Write() == 1);
    writer->SetFileName(fctest::OutputFile("sphere-binary.STL").c_str());
    writer->SetFileTypeToBinary();
    FC_CHECK(writer->Write() == 1);
  }
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(inverted);
    writer->SetFileName(fctest::OutputFile("sphere.vtp").c_str());
    FC_CHECK(writer->Write() == 1);
  }
  {
    vtkNew<vtkOBJWriter> writer;
    writer->SetInputData(inverted);
    writer->SetFileName(fctest::OutputFile("sphere.obj").c_str());
    FC_CHECK(writer->Write() == 1);
  }
  {
    vtkNew<vtkPLYWriter> writer;
    writer->SetInputData(inverted);
    writer->SetFileName(fctest::OutputFile("sphere.ply").c_str());
    FC_CHECK(writer->Write() == 1);
    writer->SetFileTypeToASCII();
    writer->SetFileName(fctest::OutputFile("sphere-ascii.ply").c_str());
    FC_CHECK(writer->Write() == 1);
    // The writer insists on a lower-case extension; the reader must not.
    FC_CHECK(std::rename(fctest::OutputFile("sphere-ascii.ply").c_str(), fctest::OutputFile("sphere-ascii.Ply").c_str()) == 0);
  }

  const char* files[] = { "sphere-ascii.stl", "sphere-binary.STL", "sphere.vtp", "sphere.obj", "sphere.ply", "sphere-ascii.Ply" };
  for (const char* file : files)
  {
    vtkSmartPointer<vtkPolyData> surface = fc::ReadSurface(fctest::OutputFile(file));
    if (CheckSphere(surface, triangles, points, file) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
  }

  vtkSmartPointer<vtkPolyData> vtp = fc::ReadSurface(fctest::OutputFile("sphere.vtp"));
  vtkDataArray* kept = vtp->GetCellData()->GetArray("ModelFaceID");
  FC_CHECK(kept != nullptr);
  FC_CHECK(kept->GetNumberOfTuples() == triangles);
  FC_CHECK(kept->GetRange()[0] == 1 && kept->GetRange()[1] == 3);

  // A quad mesh with a duplicated point and a zero-area triangle comes back
  // as clean triangles.
  vtkNew<vtkPoints> quadPoints;
  quadPoints->InsertNextPoint(0, 0, 0);
  quadPoints->InsertNextPoint(1, 0, 0);
  quadPoints->InsertNextPoint(1, 1, 0);
  quadPoints->InsertNextPoint(0, 1, 0);
  quadPoints->InsertNextPoint(1, 1, 1e-12); // duplicate of point 2
  quadPoints->InsertNextPoint(2, 0, 0);
  vtkNew<vtkCellArray> cells;
  const vtkIdType quad[4] = { 0, 1, 4, 3 };
  const vtkIdType line[3] = { 0, 1, 5 }; // zero area
  const vtkIdType other[3] = { 1, 5, 2 };
  cells->InsertNextCell(4, quad);
  cells->InsertNextCell(3, line);
  cells->InsertNextCell(3, other);
  vtkNew<vtkPolyData> messy;
  messy->SetPoints(quadPoints);
  messy->SetPolys(cells);
  vtkSmartPointer<vtkPolyData> clean = fc::PrepareSurface(messy, "messy");
  FC_CHECK(clean->GetNumberOfPolys() == 3);
  FC_CHECK(clean->GetNumberOfPoints() == 5);
  return EXIT_SUCCESS;
}
