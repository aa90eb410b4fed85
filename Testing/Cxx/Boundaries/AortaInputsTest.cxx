// The real aorta in every form: the closed surface, the open-ended surface
// and the labelmap each give exactly its three ends, the widest (the inlet)
// at the top: largest y in VMTK's RAS files, smallest y in the labelmap's LPS.
#include "SurfaceCheck.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"
#include "VesselInput.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>

namespace {

// The open-ended aorta as SimVascular would save it: each rim closed by a
// flat fan (ModelFaceID 5, 3, 4 in rim order), the wall in two faces split at
// y = 140 mm (1 above, 2 below): five faces, two of them walls.
vtkSmartPointer<vtkPolyData> FiveFaceAorta(const std::string& open)
{
  const vtkSmartPointer<vtkPolyData> wall = fc::ReadSurface(open);
  auto model = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->DeepCopy(wall->GetPoints());
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIntArray> faces;
  faces->SetName("ModelFaceID");
  vtkIdType npts;
  const vtkIdType* pts;
  wall->GetPolys()->InitTraversal();
  while (wall->GetPolys()->GetNextCell(npts, pts))
  {
    double y = 0;
    for (vtkIdType k = 0; k < npts; ++k)
    {
      y += wall->GetPoint(pts[k])[1] / npts;
    }
    triangles->InsertNextCell(npts, pts);
    faces->InsertNextValue(y > 140 ? 1 : 2);
  }
  const int capIds[3] = { 5, 3, 4 };
  int rim = 0;
  for (const std::vector<vtkIdType>& loop : fc::FindOpenRims(wall))
  {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    for (vtkIdType id : loop)
    {
      center += Eigen::Vector3d(wall->GetPoint(id)) / static_cast<double>(loop.size());
    }
    const vtkIdType c = points->InsertNextPoint(center.data());
    for (size_t i = 0; i < loop.size(); ++i)
    {
      // Against the rim's direction, so the cap faces out.
      const vtkIdType triangle[3] = { c, loop[(i + 1) % loop.size()], loop[i] };
      triangles->InsertNextCell(3, triangle);
      faces->InsertNextValue(capIds[std::min(rim, 2)]);
    }
    ++rim;
  }
  model->SetPoints(points);
  model->SetPolys(triangles);
  model->GetCellData()->AddArray(faces);
  return fc::PrepareSurface(model, "five-face aorta");
}

} // namespace

int main()
{
  const std::string closed = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  const std::string open = fctest::SharedDataFile("vmtk/aorta-surface-open-ends.stl");
  const std::string labelmap = fctest::SharedDataFile("vmtk/aorta-segmentation.nrrd");
  FC_REQUIRE_SHARED_DATA(closed);
  FC_REQUIRE_SHARED_DATA(open);
  FC_REQUIRE_SHARED_DATA(labelmap);
  // The ends VMTK's test uses, in the files' RAS coordinates.
  const Eigen::Vector3d inlet(221.48, 181.08, 22.50), outlet1(235.55, 98.44, 30.27), outlet2(209.18, 100.82, 33.00);
  const Eigen::Vector3d toLps(-1, -1, 1);

  fc::VesselInputOptions automatic;
  automatic.AutoEndpoints = true;
  for (const std::string& path : { closed, open, labelmap })
  {
    const fc::VesselInput input = fc::ReadVesselInput(path, automatic);
    for (const std::string& note : input.Notes)
    {
      std::printf("%s: %s\n", path.c_str(), note.c_str());
    }
    FC_CHECK(input.Endpoints.size() == 3);
    const Eigen::Vector3d flip = input.FromLabelmap ? toLps : Eigen::Vector3d::Ones();
    // Within 6 mm (about a radius) of the ends VMTK's test uses.
    FC_CHECK((input.Endpoints[0] - inlet.cwiseProduct(flip)).norm() < 6);
    const double o1 = std::min((input.Endpoints[1] - outlet1.cwiseProduct(flip)).norm(), (input.Endpoints[2] - outlet1.cwiseProduct(flip)).norm());
    const double o2 = std::min((input.Endpoints[1] - outlet2.cwiseProduct(flip)).norm(), (input.Endpoints[2] - outlet2.cwiseProduct(flip)).norm());
    FC_CHECK(o1 < 6 && o2 < 6);
  }

  // Two walls and three caps, no endpoints and no flag: the caps by their
  // shape (issue 13: "every face but the largest" took the second wall for
  // a cap and stopped at a rim no point was near).
  const vtkSmartPointer<vtkPolyData> fiveFaces = FiveFaceAorta(open);
  FC_CHECK(fc::AnalyseSurface(fiveFaces).IsClosedManifoldSingleComponent());
  const fc::VesselInput fromCaps = fc::ResolveEndpoints(fiveFaces, fc::VesselInputOptions(), "five-face aorta");
  bool walls = false;
  for (const std::string& note : fromCaps.Notes)
  {
    std::printf("five-face aorta: %s\n", note.c_str());
    walls = walls || note.find("wall: ModelFaceID 1 2 (merged into one wall)") != std::string::npos;
  }
  FC_CHECK(walls && fromCaps.Endpoints.size() == 3 && fc::FindOpenRims(fromCaps.Surface).size() == 3);
  FC_CHECK((fromCaps.Endpoints[0] - inlet).norm() < 6);
  const double c1 = std::min((fromCaps.Endpoints[1] - outlet1).norm(), (fromCaps.Endpoints[2] - outlet1).norm());
  const double c2 = std::min((fromCaps.Endpoints[1] - outlet2).norm(), (fromCaps.Endpoints[2] - outlet2).norm());
  FC_CHECK(c1 < 6 && c2 < 6);
  // VMTK's points given on the same model: the three caps open.
  fc::VesselInputOptions given;
  given.Inlet = inlet;
  given.Outlets = { outlet1, outlet2 };
  const fc::VesselInput fromPoints = fc::ResolveEndpoints(fiveFaces, given, "five-face aorta");
  FC_CHECK(fc::FindOpenRims(fromPoints.Surface).size() == 3 && fromPoints.Endpoints[0] == inlet);
  return EXIT_SUCCESS;
}
