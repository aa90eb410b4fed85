// Endpoints without clicking: the tips of closed phantoms (exactly 3 on the Y,
// 4 on the trifurcation, widest = inlet), ModelFaceID caps, open rims, and
// Slicer point lists read as SlicerVMTK reads them.
#include "BranchingPhantoms.h"
#include "CappedSurface.h"
#include "Errors.h"
#include "Markups.h"
#include "ModelFaces.h"
#include "Pipeline/InputPhantoms.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"
#include "VesselEnds.h"
#include "VesselInput.h"
#include "SurfaceCheck.h"

#include <vtkAppendPolyData.h>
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

  // ModelFaceID caps: the faces shaped like flat caps, widest first; or as listed.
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

  // Several wall faces, one per vessel as SimVascular writes them, ids out of
  // order, and two more wall faces smaller than every cap (a ring by the
  // inlet, a patch on the trunk): the caps are told by their shape.
  fctest::ModelFaceLayout layout;
  layout.CapIds = { 9, 1, 5, 3 };
  layout.WallIds = { 7, 2, 11, 4 };
  layout.RingId = 6;
  layout.PatchId = 8;
  const vtkSmartPointer<vtkPolyData> walls = fctest::WithModelFaces(tri, layout);
  FC_CHECK(fc::ModelFaceIds(walls).size() == 10);
  double smallestCap = 1e300, largestSmallWall = 0; // the patch's area
  for (const fc::ModelFace& face : fc::ClassifyModelFaces(walls))
  {
    std::printf("%s\n", face.Describe().c_str());
    const bool cap = std::find(layout.CapIds.begin(), layout.CapIds.end(), face.Id) != layout.CapIds.end();
    FC_CHECK(face.IsCap == cap);
    smallestCap = cap ? std::min(smallestCap, face.Area) : smallestCap;
    largestSmallWall = face.Id == layout.PatchId ? face.Area : largestSmallWall;
  }
  FC_CHECK(largestSmallWall > 0 && largestSmallWall < smallestCap); // no rule by size tells these caps
  const vtkSmartPointer<vtkPolyData> wallsOpen = fc::RemoveCapFaces(walls, {}, caps, "phantom");
  FC_CHECK(caps.size() == 4 && caps.front().FaceId == 9);
  FC_CHECK(MatchesEnds(caps, tri));
  FC_CHECK(fc::FindOpenEnds(wallsOpen).size() == 4);
  fc::VesselInputOptions noPoints;
  const fc::VesselInput fromWalls = fc::ResolveEndpoints(walls, noPoints, "five walls");
  FC_CHECK(fromWalls.Endpoints.size() == 4 && (fromWalls.Endpoints[0] - tri.Endpoints[0]).norm() < 0.05);
  FC_CHECK(fc::ModelFaceIds(fromWalls.Surface).empty()); // one wall
  bool named = false;
  for (const std::string& note : fromWalls.Notes)
  {
    std::printf("note: %s\n", note.c_str());
    named = named || note.find("wall: ModelFaceID 2 4 6 7 8 11 (merged into one wall)") != std::string::npos;
  }
  FC_CHECK(named);
  // The Y with one wall face per vessel.
  fctest::ModelFaceLayout yLayout;
  yLayout.CapIds = { 4, 2, 6 };
  yLayout.WallIds = { 3, 1, 5 };
  const fc::VesselInput yWalls = fc::ResolveEndpoints(fctest::WithModelFaces(y, yLayout), noPoints, "Y walls");
  FC_CHECK(yWalls.Endpoints.size() == 3 && (yWalls.Endpoints[0] - y.Endpoints[0]).norm() < 0.05);
  FC_CHECK(fc::FindOpenEnds(yWalls.Surface).size() == 3);
  // Points given on the model: the caps they are on open, the others stay.
  fc::VesselInputOptions onCaps;
  onCaps.Inlet = tri.Endpoints[0];
  onCaps.Outlets = { tri.Endpoints[1], tri.Endpoints[3] };
  const fc::VesselInput givenOnWalls = fc::ResolveEndpoints(walls, onCaps, "five walls");
  FC_CHECK(givenOnWalls.Endpoints.size() == 3 && givenOnWalls.Endpoints[0] == tri.Endpoints[0]);
  FC_CHECK(fc::FindOpenEnds(givenOnWalls.Surface).size() == 3);
  FC_CHECK(!givenOnWalls.Notes.empty() && givenOnWalls.Notes.back().find("ModelFaceID 9 1 3") != std::string::npos);
  // Faces that are no caps (the cap triangles given a wall id): not used, with
  // a note; a closed surface then needs points or --auto-endpoints.
  fctest::ModelFaceLayout noCaps;
  noCaps.CapIds = { 7, 2, 2 };
  noCaps.WallIds = { 7, 2, 4 };
  const vtkSmartPointer<vtkPolyData> uncapped = fctest::WithModelFaces(y, noCaps);
  FC_CHECK_THROWS(fc::RemoveCapFaces(uncapped, {}, caps, "no caps"), fc::InputError);
  FC_CHECK_THROWS(fc::ResolveEndpoints(uncapped, noPoints, "no caps"), fc::InputError);
  fc::VesselInputOptions automaticNoCaps;
  automaticNoCaps.AutoEndpoints = true;
  const fc::VesselInput tips = fc::ResolveEndpoints(uncapped, automaticNoCaps, "no caps");
  FC_CHECK(tips.Endpoints.size() == 3 && tips.Notes.front().find("not used") != std::string::npos);

  // Stray pieces beside a surface: dropped with a note, whether the points
  // are given or not; two comparable pieces without points: an error.
  const vtkSmartPointer<vtkPolyData> strays = fctest::WithStrayPieces(y, 6, 3);
  const fc::VesselInput withoutStrays = fc::ResolveEndpoints(strays, automaticNoCaps, "strays");
  FC_CHECK(withoutStrays.Endpoints.size() == 3 && fc::AnalyseSurface(withoutStrays.Surface).NumberOfComponents == 1);
  FC_CHECK(withoutStrays.Notes.front().find("the surface has 8 separate components") != std::string::npos);
  std::printf("note: %s\n", withoutStrays.Notes.front().c_str());
  fc::VesselInputOptions yPoints;
  yPoints.Inlet = y.Endpoints[0];
  yPoints.Outlets = { y.Endpoints[1], y.Endpoints[2] };
  const fc::VesselInput strayPoints = fc::ResolveEndpoints(strays, yPoints, "strays");
  FC_CHECK(fc::AnalyseSurface(strayPoints.Surface).NumberOfComponents == 1 && strayPoints.Notes.size() == 1);
  vtkNew<vtkTransform> aside;
  aside->Translate(20, 0, 0);
  vtkNew<vtkTransformPolyDataFilter> moved;
  moved->SetInputData(y.ClosedSurface);
  moved->SetTransform(aside);
  vtkNew<vtkAppendPolyData> twoY;
  twoY->AddInputData(y.ClosedSurface);
  twoY->AddInputConnection(moved->GetOutputPort());
  twoY->Update();
  const vtkSmartPointer<vtkPolyData> pair = fc::PrepareSurface(twoY->GetOutput(), "two Y");
  FC_CHECK_THROWS(fc::ResolveEndpoints(pair, automaticNoCaps, "two Y"), fc::InputError);
  try
  {
    fc::ResolveEndpoints(pair, automaticNoCaps, "two Y");
  }
  catch (const fc::InputError& error)
  {
    std::printf("two Y: %s\n", error.what());
    FC_CHECK(std::string(error.what()).find("2 separate components, two of them large") != std::string::npos);
  }
  FC_CHECK_THROWS(fc::ResolveEndpoints(pair, yPoints, "two Y"), fc::InputError); // even with points on one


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
