// AnalyseSurface, RequireClosedManifoldSingleComponent and FindOpenRims on
// surfaces with one known defect each: the count and the place are reported.
#include "Errors.h"
#include "SurfaceCheck.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCylinderSource.h>
#include <vtkNew.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>
#include <vtkCleanPolyData.h>

#include <Eigen/Core>
#include <string>

namespace {

vtkSmartPointer<vtkPolyData> Sphere(double cx)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(cx, 0, 0);
  sphere->SetRadius(2);
  sphere->SetThetaResolution(20);
  sphere->SetPhiResolution(12);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(sphere->GetOutput());
  return copy;
}

// The same surface with its triangles given by the function.
template <typename Edit>
vtkSmartPointer<vtkPolyData> Edited(vtkPolyData* input, Edit edit)
{
  vtkNew<vtkCellArray> cells;
  vtkIdType npts;
  const vtkIdType* pts;
  input->GetPolys()->InitTraversal();
  for (vtkIdType c = 0; input->GetPolys()->GetNextCell(npts, pts); ++c)
  {
    vtkIdType ids[3] = { pts[0], pts[1], pts[2] };
    if (edit(c, ids))
    {
      cells->InsertNextCell(3, ids);
    }
  }
  vtkSmartPointer<vtkPolyData> output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(input->GetPoints());
  output->SetPolys(cells);
  return output;
}

std::string ErrorOf(vtkPolyData* surface)
{
  return fctest::ErrorMessage<fc::InputError>([&] { fc::RequireClosedManifoldSingleComponent(surface, "test surface"); });
}

using fctest::Contains;

} // namespace

int main()
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(0);
  fc::SurfaceDefects defects = fc::AnalyseSurface(sphere);
  FC_CHECK(defects.IsClosedManifoldSingleComponent());
  FC_CHECK(defects.NumberOfInconsistentEdges == 0);
  FC_CHECK(ErrorOf(sphere).empty());
  FC_CHECK(fc::FindOpenRims(sphere).empty());

  // A hole: triangle 40 removed. Three boundary edges around its centroid.
  vtkIdType npts;
  const vtkIdType* pts;
  sphere->GetCellPoints(40, npts, pts);
  Eigen::Vector3d holeCenter(0, 0, 0);
  for (int k = 0; k < 3; ++k)
  {
    holeCenter += Eigen::Vector3d(sphere->GetPoint(pts[k])) / 3.0;
  }
  vtkSmartPointer<vtkPolyData> holed = Edited(sphere, [](vtkIdType c, vtkIdType*) { return c != 40; });
  defects = fc::AnalyseSurface(holed);
  FC_CHECK(defects.NumberOfBoundaryEdges == 3);
  FC_CHECK((defects.BoundaryEdgeSample - holeCenter).norm() < 1.0);
  std::string message = ErrorOf(holed);
  FC_CHECK(Contains(message, "test surface: the surface is not closed: 3 boundary edges, one near ("));
  const auto rims = fc::FindOpenRims(holed);
  FC_CHECK(rims.size() == 1 && rims[0].size() == 3);

  // Two spheres: two components, the sample on the smaller... here equal; on the other one.
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(Sphere(0));
  append->AddInputData(Sphere(10));
  append->Update();
  defects = fc::AnalyseSurface(append->GetOutput());
  FC_CHECK(defects.NumberOfComponents == 2);
  FC_CHECK(defects.LargestComponentTriangles == sphere->GetNumberOfPolys());
  FC_CHECK(std::abs(defects.OtherComponentSample.x() - 10) < 2.5 || std::abs(defects.OtherComponentSample.x()) < 2.5);
  message = ErrorOf(append->GetOutput());
  FC_CHECK(Contains(message, "has 2 separate components (largest " + fc::FormatCount(sphere->GetNumberOfPolys()) +
    " triangles; another near ("));

  // A fin: one extra triangle on an existing edge makes it non-manifold.
  vtkNew<vtkPolyData> finned;
  finned->DeepCopy(sphere);
  sphere->GetCellPoints(7, npts, pts);
  const vtkIdType a = pts[0], b = pts[1];
  const Eigen::Vector3d edgeMid = 0.5 * (Eigen::Vector3d(sphere->GetPoint(a)) + Eigen::Vector3d(sphere->GetPoint(b)));
  const vtkIdType tip = finned->GetPoints()->InsertNextPoint(edgeMid.x() * 3, edgeMid.y() * 3, edgeMid.z() * 3);
  const vtkIdType fin[3] = { a, b, tip };
  finned->GetPolys()->InsertNextCell(3, fin);
  defects = fc::AnalyseSurface(finned);
  FC_CHECK(defects.NumberOfNonManifoldEdges == 1);
  FC_CHECK((defects.NonManifoldEdgeSample - edgeMid).norm() < 1e-9);
  message = ErrorOf(finned);
  FC_CHECK(Contains(message, "is not manifold: 1 edge is shared by more than two triangles, one near " +
    fc::FormatPoint(edgeMid.data())));

  // One triangle turned over: its three edges run the same way as their neighbours'.
  vtkSmartPointer<vtkPolyData> flipped = Edited(sphere, [](vtkIdType c, vtkIdType* ids) {
    if (c == 100)
      std::swap(ids[1], ids[2]);
    return true;
  });
  defects = fc::AnalyseSurface(flipped);
  FC_CHECK(defects.NumberOfInconsistentEdges == 3);
  FC_CHECK(Contains(ErrorOf(flipped), "not consistently oriented"));

  // An open tube: two rims, each a loop around one end.
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetRadius(1);
  cylinder->SetHeight(4);
  cylinder->SetResolution(16);
  cylinder->CappingOff();
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputConnection(cylinder->GetOutputPort());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangulate->GetOutputPort());
  clean->Update();
  vtkPolyData* tube = clean->GetOutput();
  const auto tubeRims = fc::FindOpenRims(tube);
  FC_CHECK(tubeRims.size() == 2);
  for (const auto& rim : tubeRims)
  {
    FC_CHECK(rim.size() == 16);
    const double y = tube->GetPoint(rim[0])[1];
    for (vtkIdType id : rim)
    {
      FC_CHECK_NEAR(tube->GetPoint(id)[1], y, 1e-9);
    }
  }
  message = ErrorOf(tube);
  FC_CHECK(Contains(message, "not closed: 32 boundary edges"));
  FC_CHECK(fc::FormatCount(12000) == "12,000" && fc::FormatCount(999) == "999" && fc::FormatCount(1234567) == "1,234,567");
  return EXIT_SUCCESS;
}
