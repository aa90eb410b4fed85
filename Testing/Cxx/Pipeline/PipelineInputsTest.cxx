// Issue 13, items 3 and 4, end to end: inputs as other tools give them, run
// with no extra flags. SimVascular-style models with several wall faces (and
// one), with and without given endpoints; labelmaps with specks, one-voxel
// bridges, diagonal-only contacts and holes; a thresholded grey image with
// noise; surfaces with stray pieces or holes in the wall; flat-ended models
// decimated to a few hundred triangles (a wall of long slivers). Each gives one path per outlet, every
// point inside the lumen, path ends within one radius of the vessel ends,
// and a mean distance to the true axis within 1 % of R on surfaces, 3 % on
// labelmaps (their staircase, as the voxelized-phantom tests allow).
#include "BinaryLabelmap.h"
#include "BranchingPhantoms.h"
#include "FlowCenterlinePipeline.h"
#include "InputPhantoms.h"
#include "NamedPhantoms.h"
#include "PhantomModifiers.h"
#include "PipelineAccuracy.h"
#include "SurfaceCheck.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"
#include "VesselInput.h"

#include <vtkCleanPolyData.h>
#include <vtkCylinderSource.h>
#include <vtkLinearSubdivisionFilter.h>
#include <vtkQuadricDecimation.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include <cstring>

namespace {

constexpr int Resolution = 24;

struct Case {
  const char* Name;
  const fc::Phantom* Truth;
  std::vector<Eigen::Vector3d> Junctions;
  double MaxMeanError; // fraction of R
  bool Labelmap;
};

bool Check(const Case& c, const fc::VesselInput& input, const fc::PipelineResult& run)
{
  const fc::Phantom& phantom = *c.Truth;
  const fc::CenterlineResult& result = run.Centerline;
  const double r = phantom.NominalRadius;
  const int outlets = static_cast<int>(phantom.Endpoints.size()) - 1;
  // Away from the junctions; on labelmaps also from the ends, where the cut
  // planes meet the staircase.
  const fctest::PhantomError e = fctest::MeasurePhantomError(result, phantom, c.Junctions, 2.0 * r, c.Labelmap ? 1.5 * r : 0);
  const size_t outside = fc::FindPointsOutsideLumen(result, run.Mesh).size();
  for (const std::string& note : input.Notes)
  {
    std::printf("note: %s\n", note.c_str());
  }
  // Path ends within one radius of the vessel ends: of the true ends, or on
  // a labelmap (whose ends come closed and flat from the voxels) of the caps
  // the boundary cutter put there; how far those caps lie inside the true
  // ends is the cutter's business (issue 13, item 1), printed here.
  int endsOff = 0;
  double worstEnd = 0, worstCap = 0;
  for (const fc::Boundary& cap : run.Capped.Boundaries)
  {
    double best = 1e300;
    for (size_t k = 0; k < phantom.Endpoints.size(); ++k)
    {
      best = std::min(best, (cap.Center - phantom.Endpoints[k]).norm() / phantom.Capped.Boundaries[k].Radius);
    }
    worstCap = std::max(worstCap, best);
  }
  for (const fc::Boundary& b : result.Boundaries)
  {
    if (b.Id < fc::FirstOutletId)
    {
      continue;
    }
    const std::vector<Eigen::Vector3d> path = result.PathPoints(b.Id);
    if (path.size() < 2)
    {
      ++endsOff;
      continue;
    }
    for (const Eigen::Vector3d& end : { path.front(), path.back() })
    {
      double best = 1e300;
      if (c.Labelmap)
      {
        for (const fc::Boundary& cap : run.Capped.Boundaries)
        {
          best = std::min(best, (end - cap.Center).norm() / cap.Radius);
        }
      }
      else
      {
        for (size_t k = 0; k < phantom.Endpoints.size(); ++k)
        {
          best = std::min(best, (end - phantom.Endpoints[k]).norm() / phantom.Capped.Boundaries[k].Radius);
        }
      }
      endsOff += best <= 1.0 ? 0 : 1;
      worstEnd = std::max(worstEnd, best);
    }
  }
  std::printf("%s: caps up to %.2f radii from the true ends\n", c.Name, worstCap);
  std::printf("%s: %d paths / %d outlets, %zu points outside, %d path ends off (worst %.2f radii from its end%s), error mean %.3f %% R, max %.3f %% R (%d points)\n",
    c.Name, fctest::CountPaths(result), outlets, outside, endsOff, worstEnd, c.Labelmap ? "'s cap" : "", 100 * e.Mean / r, 100 * e.Max / r, e.Points);
  bool ok = true;
  auto require = [&](bool condition, const char* what) {
    if (!condition)
    {
      std::fprintf(stderr, "%s: %s\n", c.Name, what);
      ok = false;
    }
  };
  require(fctest::CountPaths(result) == outlets, "not one path per outlet");
  require(outside == 0, "centerline points outside the lumen");
  require(endsOff == 0, "a path end farther than one radius from the vessel end");
  require(e.Points > 0 && e.Mean <= c.MaxMeanError * r, "mean error above the bound");
  return ok;
}

fc::PipelineResult Run(const fc::VesselInput& input, bool labelmap)
{
  fc::PipelineParameters parameters;
  parameters.Endpoints = input.Endpoints;
  if (!labelmap)
  {
    // The phantom surfaces are clean and coarse: keep them as they are.
    parameters.Mesh.CellsAcrossDiameter = 6;
    parameters.Mesh.MinimumCellsAcrossDiameter = 2;
    parameters.Mesh.CheckSelfIntersections = false;
  }
  fc::FlowCenterlinePipeline pipeline;
  return pipeline.Run(input.Surface, parameters);
}

fc::VesselInputOptions GivenEndpoints(const fc::Phantom& phantom)
{
  fc::VesselInputOptions options;
  options.Inlet = phantom.Endpoints[0];
  options.Outlets.assign(phantom.Endpoints.begin() + 1, phantom.Endpoints.end());
  return options;
}

bool HasNote(const fc::VesselInput& input, const char* text)
{
  for (const std::string& note : input.Notes)
  {
    if (note.find(text) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

const std::vector<Eigen::Vector3d> Junction{ { 0, 0, 6.0 } };

int ModelFacesOneWall()
{
  const fc::Phantom y = fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 6.0, 6.0, Resolution);
  fctest::ModelFaceLayout layout;
  layout.CapIds = { 2, 3, 4 };
  layout.WallIds = { 1 };
  const fc::VesselInput input = fc::ResolveEndpoints(fctest::WithModelFaces(y, layout), {}, "Y, one wall face");
  FC_CHECK(input.Endpoints.size() == 3 && fc::FindOpenRims(input.Surface).size() == 3);
  FC_CHECK(Check({ "ModelFaceID, one wall", &y, Junction, 0.01, false }, input, Run(input, false)));
  return EXIT_SUCCESS;
}

// Four wall faces (one per vessel), a ring and a patch of wall smaller than
// every cap, ids in no order: the caps by their shape.
int ModelFacesWalls()
{
  const fc::Phantom tri = fc::MakeTrifurcation(1.0, { 0.8, 0.6, 0.5 }, 6.0, 6.0, Resolution);
  fctest::ModelFaceLayout layout;
  layout.CapIds = { 9, 1, 5, 3 };
  layout.WallIds = { 7, 2, 11, 4 };
  layout.RingId = 6;
  layout.PatchId = 8;
  const fc::VesselInput input = fc::ResolveEndpoints(fctest::WithModelFaces(tri, layout), {}, "trifurcation, four walls");
  FC_CHECK(input.Endpoints.size() == 4 && HasNote(input, "merged into one wall"));
  FC_CHECK(Check({ "ModelFaceID, several walls", &tri, Junction, 0.01, false }, input, Run(input, false)));
  return EXIT_SUCCESS;
}

// The same kind of model with the endpoints given: the caps they are on open.
int ModelFacesWallsGiven()
{
  const fc::Phantom y = fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 6.0, 6.0, Resolution);
  fctest::ModelFaceLayout layout;
  layout.CapIds = { 6, 2, 4 };
  layout.WallIds = { 5, 3, 1 };
  const fc::VesselInput input = fc::ResolveEndpoints(fctest::WithModelFaces(y, layout), GivenEndpoints(y), "Y, three walls");
  FC_CHECK(fc::FindOpenRims(input.Surface).size() == 3 && HasNote(input, "ModelFaceID 6 2 4"));
  FC_CHECK(Check({ "ModelFaceID, several walls, endpoints given", &y, Junction, 0.01, false }, input, Run(input, false)));
  return EXIT_SUCCESS;
}

// A two-cap phantom opened at both ends (its caps as ModelFaceID faces,
// removed): the surface a modelling tool exports.
vtkSmartPointer<vtkPolyData> OpenSurface(const fc::Phantom& phantom)
{
  fctest::ModelFaceLayout layout;
  layout.CapIds = { 2, 3 };
  layout.WallIds = { 1 };
  std::vector<fc::VesselEnd> caps;
  const vtkSmartPointer<vtkPolyData> open = fc::RemoveCapFaces(fctest::WithModelFaces(phantom, layout), {}, caps, "phantom");
  return fc::PrepareSurface(open, "open phantom");
}

// Stray closed and open pieces beside a closed Y (points given) and beside
// an open-ended stenosis (no points: its rims).
int SurfaceStrays()
{
  const fc::Phantom y = fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 6.0, 6.0, Resolution);
  const fc::VesselInput input = fc::ResolveEndpoints(fctest::WithStrayPieces(y, 5, 17), GivenEndpoints(y), "Y with strays");
  FC_CHECK(HasNote(input, "separate components; kept the one the endpoints are on"));
  FC_CHECK(Check({ "surface with stray pieces", &y, Junction, 0.01, false }, input, Run(input, false)));

  const fc::Phantom stenosis = fc::MakeStenosisTube(1.0, 12.0, 0.7, 4.0, Resolution);
  fc::Phantom openStenosis = stenosis;
  openStenosis.ClosedSurface = OpenSurface(stenosis);
  const fc::VesselInput rims = fc::ResolveEndpoints(fctest::WithStrayPieces(openStenosis, 4, 5), {}, "open stenosis with strays");
  FC_CHECK(rims.Endpoints.size() == 2 && HasNote(rims, "kept the largest"));
  FC_CHECK(Check({ "open surface with stray pieces", &stenosis, {}, 0.01, false }, rims, Run(rims, false)));
  return EXIT_SUCCESS;
}

// Models decimated hard, as planning tools and Slicer's decimation leave
// them: the flat ends kept, the wall long slivers from end to end. Meshed
// with the defaults (the wall is remeshed, SurfaceRemeshing.h); TetGen's
// own refinement of such walls once left long tetrahedra that made every
// isobar look narrower than a cell.
int Decimated()
{
  auto decimated = [](const fc::Phantom& phantom, vtkIdType triangles) {
    vtkSmartPointer<vtkPolyData> result = fctest::DecimatedTo(phantom.ClosedSurface, triangles);
    std::printf("decimated %s: %lld triangles\n", phantom.Name.c_str(), static_cast<long long>(result->GetNumberOfPolys()));
    return result;
  };
  auto run = [](const fc::VesselInput& input) {
    fc::PipelineParameters parameters;
    parameters.Endpoints = input.Endpoints;
    fc::FlowCenterlinePipeline pipeline;
    return pipeline.Run(input.Surface, parameters);
  };
  const fc::Phantom tube = fc::MakeStraightTube(1.0, 20.0, 32);
  const fc::VesselInput tubeInput = fc::ResolveEndpoints(decimated(tube, 200), GivenEndpoints(tube), "decimated tube");
  FC_CHECK(Check({ "decimated tube", &tube, {}, 0.01, false }, tubeInput, run(tubeInput)));
  // A cylinder subdivided, then decimated by 90 % (turned onto z before or
  // after): TetGen leaves long tetrahedra along its slivers, many but each
  // cut in a thin strip, and their mean size was larger than every isobar's
  // radius, their plain median too when turned first.
  fc::Phantom centred = tube; // z from -10 to 10, as the source lies
  for (Eigen::Vector3d& p : centred.Endpoints) p.z() -= 10;
  for (auto& line : centred.TrueCenterline)
    for (Eigen::Vector3d& p : line) p.z() -= 10;
  for (bool turnFirst : { false, true })
  {
    vtkNew<vtkCylinderSource> cylinder;
    cylinder->SetRadius(1.0);
    cylinder->SetHeight(20.0);
    cylinder->SetResolution(32);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(cylinder->GetOutputPort());
    vtkNew<vtkLinearSubdivisionFilter> subdivide;
    subdivide->SetInputConnection(triangles->GetOutputPort());
    subdivide->SetNumberOfSubdivisions(3);
    vtkNew<vtkCleanPolyData> clean;
    clean->SetInputConnection(subdivide->GetOutputPort());
    vtkNew<vtkTransform> alongZ; // the source's axis is y
    alongZ->RotateX(90);
    vtkNew<vtkTransformPolyDataFilter> turn;
    turn->SetTransform(alongZ);
    vtkNew<vtkQuadricDecimation> decimate;
    decimate->SetTargetReduction(0.9);
    decimate->VolumePreservationOn();
    vtkAlgorithm* last = nullptr;
    if (turnFirst)
    {
      turn->SetInputConnection(clean->GetOutputPort());
      decimate->SetInputConnection(turn->GetOutputPort());
      last = decimate;
    }
    else
    {
      decimate->SetInputConnection(clean->GetOutputPort());
      turn->SetInputConnection(decimate->GetOutputPort());
      last = turn;
    }
    last->Update();
    vtkPolyData* surface = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
    const std::string name = std::string("decimated cylinder, turned ") + (turnFirst ? "first" : "after");
    std::printf("%s: %lld triangles\n", name.c_str(), static_cast<long long>(surface->GetNumberOfPolys()));
    const fc::VesselInput input = fc::ResolveEndpoints(surface, GivenEndpoints(centred), name);
    FC_CHECK(Check({ name.c_str(), &centred, {}, 0.01, false }, input, run(input)));
  }
  const fc::Phantom y = fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 6.0, 6.0, 32);
  const fc::VesselInput yInput = fc::ResolveEndpoints(decimated(y, 600), GivenEndpoints(y), "decimated Y");
  FC_CHECK(Check({ "decimated Y", &y, Junction, 0.01, false }, yInput, run(yInput)));
  // A 70 % stenosis decimated by 95 %: the size field changes fastest here,
  // and an interior grown too fast from the remeshed wall put it 2.2 % of R
  // off its axis.
  const fc::Phantom stenosis = fc::MakeNamedPhantom("stenosis");
  const fc::VesselInput stenosisInput =
    fc::ResolveEndpoints(decimated(stenosis, 800), GivenEndpoints(stenosis), "decimated stenosis");
  FC_CHECK(Check({ "decimated stenosis", &stenosis, {}, 0.01, false }, stenosisInput, run(stenosisInput)));
  // Three branches from one point: the remeshed wall meets itself at the
  // crotches, where a careless remesh folds or crosses.
  const fc::Phantom trifurcation = fc::MakeNamedPhantom("trifurcation");
  const fc::VesselInput triInput =
    fc::ResolveEndpoints(decimated(trifurcation, 800), GivenEndpoints(trifurcation), "decimated trifurcation");
  FC_CHECK(Check({ "decimated trifurcation", &trifurcation, Junction, 0.01, false }, triInput, run(triInput)));
  return EXIT_SUCCESS;
}

// Holes in the side of the wall (a few triangles lost) are closed, with a
// note, whether the endpoints are given (a closed Y) or taken from the open
// rims (an open stenosis tube): neither counts them as vessel ends.
int WallHoles()
{
  const fc::Phantom y = fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 6.0, 6.0, Resolution);
  const vtkSmartPointer<vtkPolyData> holed = fctest::WithWallHoles(y.ClosedSurface, y, 3, 0.3, 7);
  FC_CHECK(fc::FindOpenRims(holed).size() == 3);
  const fc::VesselInput input = fc::ResolveEndpoints(holed, GivenEndpoints(y), "Y with holes");
  FC_CHECK(HasNote(input, "closed 3 small holes in the vessel wall"));
  FC_CHECK(fc::FindOpenRims(input.Surface).empty());
  FC_CHECK(Check({ "closed surface with holes in the wall", &y, Junction, 0.01, false }, input, Run(input, false)));

  const fc::Phantom stenosis = fc::MakeStenosisTube(1.0, 12.0, 0.7, 4.0, Resolution);
  const vtkSmartPointer<vtkPolyData> openHoled = fctest::WithWallHoles(OpenSurface(stenosis), stenosis, 2, 0.4, 3);
  FC_CHECK(fc::FindOpenRims(openHoled).size() == 4);
  const fc::VesselInput rims = fc::ResolveEndpoints(openHoled, {}, "open stenosis with holes");
  FC_CHECK(rims.Endpoints.size() == 2 && HasNote(rims, "closed 2 small holes in the vessel wall"));
  FC_CHECK(fc::FindOpenRims(rims.Surface).size() == 2);
  FC_CHECK(Check({ "open surface with holes in the wall", &stenosis, {}, 0.01, false }, rims, Run(rims, false)));
  return EXIT_SUCCESS;
}

fc::VesselInput FromLabels(vtkImageData* labels, const fc::Phantom& phantom, const char* what)
{
  return fc::LabelmapVesselInput(fc::LabelmapFromImageData(labels, what), GivenEndpoints(phantom), what);
}

// Labelmaps at 0.1 R with the defects of a real segmentation.
int LabelmapSpecks()
{
  const fc::Phantom y = fc::MakeYBifurcation();
  vtkSmartPointer<vtkImageData> labels = fctest::Padded(fc::Voxelize(y, 0.1 * y.NominalRadius), 8);
  FC_CHECK(fctest::AddSpecks(labels, 40, 3) == 40);
  FC_CHECK(fctest::AddHoles(labels, 30, 4) == 30);
  const fc::VesselInput input = FromLabels(labels, y, "Y labelmap with specks and holes");
  FC_CHECK(HasNote(input, "other piece(s)") && HasNote(input, "hole(s) enclosed"));
  FC_CHECK(Check({ "labelmap with specks and holes", &y, Junction, 0.03, true }, input, Run(input, true)));
  return EXIT_SUCCESS;
}

// A wider Y (daughters of R 0.7 at 72 degrees). The voxelized trifurcation
// stops at its inlet, a closed flat end, before this pieces matter
// ("the part beyond the plane is not a vessel tip"): issue 13, item 1.
int LabelmapDiagonal()
{
  const fc::Phantom y = fc::MakeYBifurcation(1.0, 0.7, 0.4 * M_PI);
  vtkSmartPointer<vtkImageData> labels = fctest::Padded(fc::Voxelize(y, 0.1 * y.NominalRadius), 8);
  FC_CHECK(fctest::AddDiagonalContacts(labels, 60, 5) == 60);
  const fc::VesselInput input = FromLabels(labels, y, "Y labelmap with diagonal contacts");
  FC_CHECK(HasNote(input, "other piece(s)"));
  FC_CHECK(Check({ "labelmap with diagonal-only contacts", &y, Junction, 0.03, true }, input, Run(input, true)));
  return EXIT_SUCCESS;
}

int LabelmapBridges()
{
  const fc::Phantom y = fc::MakeYBifurcation();
  vtkSmartPointer<vtkImageData> labels = fctest::Padded(fc::Voxelize(y, 0.1 * y.NominalRadius), 8);
  FC_CHECK(fctest::AddBridgedBlobs(labels, 6, 7) == 6);
  const fc::VesselInput input = FromLabels(labels, y, "Y labelmap with bridged blobs");
  FC_CHECK(HasNote(input, "6 blob(s) joined to the lumen only by a bridge"));
  FC_CHECK(Check({ "labelmap with one-voxel bridges", &y, Junction, 0.03, true }, input, Run(input, true)));
  return EXIT_SUCCESS;
}

// A contrast CT of the Y: noise of 40 HU, 0.2 % salt-and-pepper voxels,
// thresholded at 150 HU as --threshold 150 does.
int ThresholdNoise()
{
  const fc::Phantom y = fc::MakeYBifurcation();
  vtkSmartPointer<vtkImageData> labels = fctest::Padded(fc::Voxelize(y, 0.1 * y.NominalRadius), 8);
  vtkSmartPointer<vtkImageData> grey = fctest::GreyImage(labels, 40, 0.002, 9);
  fc::LabelSelection selection;
  selection.Threshold = std::make_pair(150.0, 1e30);
  const fc::BinaryLabelmap lumen = fc::SelectLumen(grey, selection, "noisy CT");
  const fc::VesselInput input = fc::LabelmapVesselInput(lumen, GivenEndpoints(y), "noisy CT");
  FC_CHECK(HasNote(input, "other piece(s)") && HasNote(input, "hole(s) enclosed"));
  // One connectivity: the kept voxels give one surface piece, nothing to drop.
  FC_CHECK(!HasNote(input, "separate components"));
  FC_CHECK(Check({ "thresholded grey image with noise", &y, Junction, 0.03, true }, input, Run(input, true)));
  return EXIT_SUCCESS;
}

} // namespace

int main(int argc, char* argv[])
{
  const char* which = argc > 1 ? argv[1] : "all";
  return fctest::RunReportingExceptions([&] {
    int status = EXIT_SUCCESS;
    auto run = [&](const char* name, int (*test)()) {
      if (std::strcmp(which, "all") && std::strcmp(which, name)) return;
      if (test() != EXIT_SUCCESS) status = EXIT_FAILURE;
    };
    run("modelfaces-one-wall", ModelFacesOneWall);
    run("modelfaces-walls", ModelFacesWalls);
    run("modelfaces-walls-given", ModelFacesWallsGiven);
    run("surface-strays", SurfaceStrays);
    run("wall-holes", WallHoles);
    run("decimated", Decimated);
    run("labelmap-specks", LabelmapSpecks);
    run("labelmap-diagonal", LabelmapDiagonal);
    run("labelmap-bridges", LabelmapBridges);
    run("threshold-noise", ThresholdNoise);
    return status;
  });
}
