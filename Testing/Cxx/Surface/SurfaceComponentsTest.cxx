// Stray pieces of a surface: a vessel-sized sphere with three specks beside
// it keeps the sphere (the largest, or the one the points are on) with a note
// naming how many pieces went and their size, the cell array follows the
// kept triangles; two comparable pieces are an error naming both, points or
// not.
#include "Errors.h"
#include "SurfaceComponents.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkSphereSource.h>

namespace {

vtkSmartPointer<vtkPolyData> Sphere(double x, double radius, int faceId)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(x, 0, 0);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  sphere->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(sphere->GetOutput());
  vtkNew<vtkIntArray> faces;
  faces->SetName("ModelFaceID");
  for (vtkIdType c = 0; c < copy->GetNumberOfCells(); ++c)
  {
    faces->InsertNextValue(faceId);
  }
  copy->GetCellData()->AddArray(faces);
  return copy;
}

vtkSmartPointer<vtkPolyData> Join(const std::vector<vtkSmartPointer<vtkPolyData>>& pieces)
{
  vtkNew<vtkAppendPolyData> append;
  for (const auto& piece : pieces)
  {
    append->AddInputData(piece);
  }
  append->Update();
  return fc::PrepareSurface(append->GetOutput(), "pieces");
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions([] {
    const vtkSmartPointer<vtkPolyData> specks = Join({ Sphere(0, 2, 1), Sphere(4, 0.2, 2), Sphere(-4, 0.3, 3), Sphere(0, 0.1, 4) });
    std::vector<fc::SurfaceComponent> components;
    fc::LabelSurfaceComponents(specks, components);
    FC_CHECK(components.size() == 4);

    const fc::KeptComponent largest = fc::KeepVesselComponent(specks, {}, "specks");
    FC_CHECK(largest.Notes.size() == 1);
    std::printf("note: %s\n", largest.Notes.front().c_str());
    FC_CHECK(largest.Notes.front().find("4 separate components; kept the largest") != std::string::npos);
    FC_CHECK(largest.Notes.front().find("dropped 3 other piece(s)") != std::string::npos);
    FC_CHECK(largest.Surface->GetNumberOfCells() == Sphere(0, 2, 1)->GetNumberOfCells());
    vtkDataArray* faces = largest.Surface->GetCellData()->GetArray("ModelFaceID");
    FC_CHECK(faces && faces->GetRange()[0] == 1 && faces->GetRange()[1] == 1);

    // Points on the sphere choose it too; one on a speck is outvoted.
    const fc::KeptComponent chosen = fc::KeepVesselComponent(specks, { { 2, 0, 0 }, { -2, 0, 0 }, { 4.2, 0, 0 } }, "specks");
    FC_CHECK(chosen.Surface->GetNumberOfCells() == largest.Surface->GetNumberOfCells());
    FC_CHECK(chosen.Notes.front().find("kept the one the endpoints are on") != std::string::npos);
    // Points on a speck only: the sphere is far larger, not for us to drop.
    FC_CHECK_THROWS(fc::KeepVesselComponent(specks, { { 4.2, 0, 0 }, { 3.8, 0, 0 } }, "specks"), fc::InputError);

    // One piece: the input itself, no note.
    const vtkSmartPointer<vtkPolyData> one = Join({ Sphere(0, 2, 1) });
    const fc::KeptComponent alone = fc::KeepVesselComponent(one, {}, "one");
    FC_CHECK(alone.Surface == one && alone.Notes.empty());

    // Two comparable pieces: an error naming both, with points or without.
    const vtkSmartPointer<vtkPolyData> two = Join({ Sphere(0, 2, 1), Sphere(10, 1.5, 2) });
    FC_CHECK_THROWS(fc::KeepVesselComponent(two, {}, "two"), fc::InputError);
    FC_CHECK_THROWS(fc::KeepVesselComponent(two, { { 2, 0, 0 } }, "two"), fc::InputError);
    try
    {
      fc::KeepVesselComponent(two, {}, "two");
    }
    catch (const fc::InputError& error)
    {
      const std::string message = error.what();
      FC_CHECK(message.find("2 separate components, two of them large") != std::string::npos);
      FC_CHECK(message.find("near (10.") != std::string::npos || message.find("near (8.") != std::string::npos ||
        message.find("near (9.") != std::string::npos || message.find("near (11.") != std::string::npos);
    }
    return EXIT_SUCCESS;
  });
}
