// Endpoints without clicking: the tips of closed phantoms (exactly 3 on the Y,
// 4 on the trifurcation, widest = inlet), ModelFaceID caps, open rims, and
// Slicer point lists read as SlicerVMTK reads them.
#include "BranchingPhantoms.h"
#include "CappedSurface.h"
#include "Errors.h"
#include "Markups.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"
#include "VesselEnds.h"
#include "VesselInput.h"

#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <fstream>

namespace {

// Every true end has exactly one detected end within one radius.
bool MatchesEnds(const std::vector<fc::VesselEnd>& found, const fc::Phantom& phantom)
{
  if (found.size() != phantom.Endpoints.size())
  {
    return false;
  }
  for (size_t k = 0; k < phantom.Endpoints.size(); ++k)
  {
    int near = 0;
    for (const fc::VesselEnd& end : found)
    {
      near += (end.Point - phantom.Endpoints[k]).norm() < 1.0 * phantom.NominalRadius ? 1 : 0;
    }
    if (near != 1)
    {
      return false;
    }
  }
  return true;
}

// The phantom with its caps labelled as SimVascular does (wall 1, caps 2..).
vtkSmartPointer<vtkPolyData> WithModelFaceIds(const fc::Phantom& phantom)
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(phantom.Capped.Surface);
  vtkDataArray* boundary = surface->GetCellData()->GetArray(fc::BoundaryIdArrayName);
  vtkNew<vtkIntArray> faces;
  faces->SetName("ModelFaceID");
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    faces->InsertNextValue(static_cast<int>(boundary->GetComponent(c, 0)) + 1);
  }
  surface->GetCellData()->RemoveArray(fc::BoundaryIdArrayName);
  surface->GetCellData()->AddArray(faces);
  return fc::PrepareSurface(surface, "phantom with ModelFaceID");
}

} // namespace

int main()
{
  const fc::Phantom y = fc::MakeYBifurcation();
  const fc::Phantom tri = fc::MakeTrifurcation();
  const fc::Phantom straight = fc::MakeStraightTube(1.0, 10.0);
  for (const fc::Phantom* phantom : { &y, &tri, &straight })
  {
    const std::vector<fc::VesselEnd> ends = fc::FindClosedSurfaceEnds(phantom->ClosedSurface);
    std::printf("%s: %zu ends found:", phantom->Name.c_str(), ends.size());
    for (const fc::VesselEnd& end : ends)
    {
      std::printf(" (%.2f, %.2f, %.2f) r %.2f;", end.Point[0], end.Point[1], end.Point[2], end.Radius);
    }
    std::printf("\n");
    FC_CHECK(MatchesEnds(ends, *phantom));
    // Widest first: the parent (radius 1) is the inlet (a straight tube has two alike).
    FC_CHECK(phantom == &straight || (ends.front().Point - phantom->Endpoints.front()).norm() < phantom->NominalRadius);
    FC_CHECK_NEAR(ends.front().Radius, phantom->NominalRadius, 0.2 * phantom->NominalRadius);
  }

  // ModelFaceID caps: every face but the wall, widest first; or as listed.
  const vtkSmartPointer<vtkPolyData> labelled = WithModelFaceIds(tri);
  FC_CHECK(fc::ModelFaceIds(labelled).size() == 5);
  std::vector<fc::VesselEnd> caps;
  const vtkSmartPointer<vtkPolyData> open = fc::RemoveCapFaces(labelled, {}, caps, "phantom");
  FC_CHECK(caps.size() == 4 && caps.front().FaceId == 2);
  FC_CHECK(MatchesEnds(caps, tri));
  FC_CHECK(fc::FindOpenEnds(open).size() == 4);
  fc::RemoveCapFaces(labelled, { 4, 2, 3 }, caps, "phantom");
  FC_CHECK(caps.size() == 3 && caps.front().FaceId == 4);
  FC_CHECK_THROWS(fc::RemoveCapFaces(labelled, { 2, 9 }, caps, "phantom"), fc::InputError);  // absent id
  FC_CHECK_THROWS(fc::RemoveCapFaces(labelled, { 2 }, caps, "phantom"), fc::InputError);     // one cap
  FC_CHECK_THROWS(fc::RemoveCapFaces(labelled, { 2, 2 }, caps, "phantom"), fc::InputError);  // twice
  FC_CHECK_THROWS(fc::RemoveCapFaces(y.ClosedSurface, { 2, 3 }, caps, "phantom"), fc::InputError); // no ModelFaceID

  // ResolveEndpoints in each case.
  fc::VesselInputOptions none;
  const fc::VesselInput fromCaps = fc::ResolveEndpoints(labelled, none, "phantom");
  FC_CHECK(fromCaps.Endpoints.size() == 4 && (fromCaps.Endpoints[0] - tri.Endpoints[0]).norm() < 0.05);
  const fc::VesselInput fromRims = fc::ResolveEndpoints(open, none, "open phantom");
  FC_CHECK(fromRims.Endpoints.size() == 4 && (fromRims.Endpoints[0] - tri.Endpoints[0]).norm() < 0.05);
  fc::VesselInputOptions inletGiven;
  inletGiven.Inlet = tri.Endpoints[2];
  const fc::VesselInput chosenInlet = fc::ResolveEndpoints(open, inletGiven, "open phantom");
  FC_CHECK(chosenInlet.Endpoints.size() == 4 && chosenInlet.Endpoints[0] == tri.Endpoints[2]);
  FC_CHECK_THROWS(fc::ResolveEndpoints(y.ClosedSurface, none, "closed phantom"), fc::InputError); // nothing to go on
  fc::VesselInputOptions automatic;
  automatic.AutoEndpoints = true;
  const fc::VesselInput automaticY = fc::ResolveEndpoints(y.ClosedSurface, automatic, "closed phantom");
  FC_CHECK(automaticY.Endpoints.size() == 3);
  // The same Y in metres: it runs, with a note that the file may be in metres.
  vtkNew<vtkTransform> toMetres;
  toMetres->Scale(0.001, 0.001, 0.001);
  vtkNew<vtkTransformPolyDataFilter> scale;
  scale->SetInputData(y.ClosedSurface);
  scale->SetTransform(toMetres);
  scale->Update();
  const fc::VesselInput inMetres = fc::ResolveEndpoints(scale->GetOutput(), automatic, "Y in metres");
  FC_CHECK(inMetres.Endpoints.size() == 3 && !inMetres.Notes.empty());
  std::printf("note: %s\n", inMetres.Notes.front().c_str());
  FC_CHECK(inMetres.Notes.front().find("metres") != std::string::npos);
  for (const std::string& note : automaticY.Notes)
  {
    FC_CHECK(note.find("metres") == std::string::npos);
  }
  fc::VesselInputOptions outletsOnly;
  outletsOnly.Outlets = { y.Endpoints[1] };
  FC_CHECK_THROWS(fc::ResolveEndpoints(y.ClosedSurface, outletsOnly, "closed phantom"), fc::InputError);
  FC_CHECK_THROWS(fc::ReadVesselInput("", none), fc::InputError);
  fc::VesselInputOptions labelOnSurface;
  labelOnSurface.Labelmap.Selection.Label = 1;
  FC_CHECK_THROWS(fc::ReadVesselInput(fctest::OutputFile("x.vtp"), labelOnSurface), fc::InputError);

  // A Slicer point list in RAS: unselected = inlet.
  const std::string list = fctest::OutputFile("endpoints-ras.mrk.json");
  std::ofstream(list) << R"({"@schema": "x", "markups": [{"type": "Fiducial", "coordinateSystem": "RAS",
    "controlPoints": [
      {"id": "1", "label": "a", "position": [1, 2, 3], "selected": true, "positionStatus": "defined"},
      {"id": "2", "label": "b", "position": [4, 5, 6], "selected": false, "positionStatus": "defined"},
      {"id": "3", "label": "c", "position": [7, 8, 9], "selected": true, "positionStatus": "defined"}]}]})";
  std::vector<fc::MarkedPoint> marked;
  for (const fc::MarkupsControlPoint& point : fc::ReadPointListMarkups(list))
  {
    marked.push_back({ point.Position, point.Selected });
  }
  fc::VesselInputOptions fromFile;
  fc::SetEndpointsFromMarkedPoints(marked, fromFile, list);
  FC_CHECK(fromFile.Inlet && (*fromFile.Inlet - Eigen::Vector3d(-4, -5, 6)).norm() < 1e-9); // RAS -> LPS
  FC_CHECK(fromFile.Outlets.size() == 2 && (fromFile.Outlets[0] - Eigen::Vector3d(-1, -2, 3)).norm() < 1e-9);
  for (auto& point : marked)
  {
    point.Selected = true;
  }
  fc::SetEndpointsFromMarkedPoints(marked, fromFile, list);
  FC_CHECK((*fromFile.Inlet - Eigen::Vector3d(-1, -2, 3)).norm() < 1e-9); // all selected: the first
  marked[0].Selected = marked[1].Selected = false;
  FC_CHECK_THROWS(fc::SetEndpointsFromMarkedPoints(marked, fromFile, list), fc::InputError); // two inlets
  marked.resize(1);
  FC_CHECK_THROWS(fc::SetEndpointsFromMarkedPoints(marked, fromFile, list), fc::InputError); // one point
  return EXIT_SUCCESS;
}
