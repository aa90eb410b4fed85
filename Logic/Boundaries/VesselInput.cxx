#include "VesselInput.h"
#include "WallHoles.h"
#include "Errors.h"
#include "ModelFaces.h"
#include "SurfaceComponents.h"
#include "SurfaceReader.h"

#include <cstdio>

namespace fc {

namespace {

std::string Describe(const VesselEnd& end)
{
  char text[160];
  std::snprintf(text, sizeof text, "(%.2f, %.2f, %.2f) radius %.2f", end.Point[0], end.Point[1], end.Point[2], end.Radius);
  return text;
}

void NoteEnds(VesselInput& input, const std::string& kind, bool inletGiven)
{
  std::string text = std::to_string(input.DetectedEnds.size()) + " " + kind + ":";
  for (size_t k = 0; k < input.DetectedEnds.size(); ++k)
  {
    text += (k ? "; " : " ") + Describe(input.DetectedEnds[k]);
  }
  input.Notes.push_back(text);
  if (!inletGiven)
  {
    input.Notes.push_back("inlet: the widest, " + Describe(input.DetectedEnds.front()) + " (give --inlet to choose another)");
  }
}

// Drops the stray pieces beside the vessel (KeepVesselComponent), then closes
// the holes in its wall (FillWallHoles), each with a note.
void KeepVesselPiece(VesselInput& input, const std::vector<Eigen::Vector3d>& points, const std::string& what)
{
  KeptComponent kept = KeepVesselComponent(input.Surface, points, what);
  if (kept.Surface != input.Surface)
  {
    input.Surface = PrepareSurface(kept.Surface, what + " (stray pieces dropped)");
    input.Notes.insert(input.Notes.end(), kept.Notes.begin(), kept.Notes.end());
  }
  if (const WallHoleFilling holes = FillWallHoles(input.Surface, points); holes.Holes > 0)
  {
    input.Surface = holes.Surface;
    input.Notes.push_back(DescribeFilledWallHoles(holes));
  }
}

} // namespace

void SetEndpointsFromMarkedPoints(const std::vector<MarkedPoint>& points, VesselInputOptions& options, const std::string& what)
{
  if (points.size() < 2)
  {
    throw InputError(what + ": " + std::to_string(points.size()) + " point(s); an inlet and at least one outlet are needed");
  }
  int inlet = -1;
  for (size_t k = 0; k < points.size(); ++k)
  {
    if (!points[k].Selected)
    {
      if (inlet >= 0)
      {
        throw InputError(what + ": points " + std::to_string(inlet + 1) + " and " + std::to_string(k + 1) +
          " are both unselected (inlets); one inlet is supported: select the outlets and leave only the inlet unselected");
      }
      inlet = static_cast<int>(k);
    }
  }
  if (inlet < 0)
  {
    inlet = 0;
  }
  options.Inlet = points[inlet].Position;
  options.Outlets.clear();
  for (size_t k = 0; k < points.size(); ++k)
  {
    if (static_cast<int>(k) != inlet)
    {
      options.Outlets.push_back(points[k].Position);
    }
  }
}

VesselInput ResolveEndpoints(vtkSmartPointer<vtkPolyData> surface, const VesselInputOptions& options,
  const std::string& what, const Progress& progress)
{
  VesselInput input;
  input.Surface = surface;
  // Everything is read as millimetres; a vessel smaller than a millimetre
  // overall is most likely a model saved in metres (VMTK's users meet that
  // as a failure, vmtk#433). It still runs: lengths come out in the file's unit.
  const double diagonal = surface ? surface->GetLength() : 0;
  if (diagonal > 0 && diagonal < 1)
  {
    char text[200];
    std::snprintf(text, sizeof(text), "the vessel spans only %.3g mm: if the file is in metres, lengths and radii below are in metres too, and flow figures assume millimetres", diagonal);
    input.Notes.push_back(text);
  }
  if (!options.Outlets.empty() && !options.Inlet)
  {
    throw InputError(what + ": outlets given without an inlet");
  }
  const std::vector<int> faces = ModelFaceIds(surface);
  if (options.Inlet && !options.Outlets.empty())
  {
    if (options.AutoEndpoints)
    {
      input.Notes.push_back("the given inlet and outlets are used; --auto-endpoints ignored");
    }
    input.Endpoints.push_back(*options.Inlet);
    input.Endpoints.insert(input.Endpoints.end(), options.Outlets.begin(), options.Outlets.end());
    if (!options.CapIds.empty() || faces.size() > 1)
    {
      // The caps the points are on open, so the cutter closes them flat
      // where they were instead of cutting into the wall.
      std::vector<VesselEnd> caps;
      vtkSmartPointer<vtkPolyData> open = RemoveCapFacesNear(surface, input.Endpoints, options.CapIds, caps, what);
      if (!caps.empty())
      {
        input.Surface = PrepareSurface(open, what + " (caps removed)");
        std::string text = "the given points are on the cap faces ModelFaceID";
        for (const VesselEnd& cap : caps)
        {
          text += " " + std::to_string(cap.FaceId);
        }
        input.Notes.push_back(text + ": those caps are replaced by flat caps at the same place; every other face is wall");
      }
    }
    KeepVesselPiece(input, input.Endpoints, what);
    return input;
  }

  if (faces.size() > 1 || !options.CapIds.empty())
  {
    const std::vector<ModelFace> described = ClassifyModelFaces(surface);
    std::vector<const ModelFace*> flat;
    for (const ModelFace& face : described)
    {
      if (face.IsCap)
      {
        flat.push_back(&face);
      }
    }
    if (!options.CapIds.empty() || flat.size() >= 2)
    {
      std::vector<VesselEnd> caps;
      vtkSmartPointer<vtkPolyData> open = RemoveCapFaces(surface, options.CapIds, caps, what);
      input.Surface = PrepareSurface(open, what + " (caps removed)");
      input.DetectedEnds = caps;
      input.EndpointsDetected = true;
      input.Endpoints = EndpointsFromEnds(caps, options.Inlet);
      std::string capText, wallText;
      for (const VesselEnd& cap : caps)
      {
        capText += " " + std::to_string(cap.FaceId);
      }
      for (const ModelFace& face : described)
      {
        bool isCap = false;
        for (const VesselEnd& cap : caps)
        {
          isCap = isCap || cap.FaceId == face.Id;
        }
        wallText += isCap ? "" : " " + std::to_string(face.Id);
      }
      input.Notes.push_back("cap faces (ModelFaceID" + capText + ")" + (options.CapIds.empty() ? ", told from the wall by their flat disk shape" : "") +
        "; wall: ModelFaceID" + wallText + (wallText.find(' ', 1) != std::string::npos ? " (merged into one wall)" : ""));
      if (options.CapIds.empty() && !options.Inlet)
      {
        input.Notes.push_back("inlet: the widest cap, ModelFaceID " + std::to_string(caps.front().FaceId) + " (give --cap-ids INLET,OUTLET,... or --inlet to choose)");
      }
      else if (!options.Inlet)
      {
        input.Notes.push_back("inlet: the first cap listed, ModelFaceID " + std::to_string(caps.front().FaceId));
      }
      std::vector<Eigen::Vector3d> centers;
      for (const VesselEnd& cap : caps)
      {
        centers.push_back(cap.Center);
      }
      KeepVesselPiece(input, centers, what);
      return input;
    }
    std::string list;
    for (const ModelFace& face : described)
    {
      list += (list.empty() ? "" : ", ") + face.Describe();
    }
    input.Notes.push_back("the ModelFaceID faces are not used: " + std::to_string(flat.size()) +
      " of them look like a flat cap (" + list + "); give --cap-ids INLET,OUTLET,... to name the caps");
  }

  // Without points, the largest piece; specks beside it are dropped.
  KeepVesselPiece(input, {}, what);
  surface = input.Surface;
  std::vector<VesselEnd> rims = FindOpenEnds(surface);
  if (!rims.empty())
  {
    if (rims.size() < 2)
    {
      throw InputError(what + ": the surface has one open end at " + Describe(rims.front()) +
        "; give --inlet and --outlet points for the closed ends");
    }
    input.DetectedEnds = rims;
    input.EndpointsDetected = true;
    input.Endpoints = EndpointsFromEnds(rims, options.Inlet);
    NoteEnds(input, "open ends", options.Inlet.has_value());
    return input;
  }

  if (!options.AutoEndpoints)
  {
    throw InputError(what + ": a closed surface and no endpoints: give --inlet X,Y,Z --outlet X,Y,Z ..., "
                            "--endpoints FILE.mrk.json or --auto-endpoints");
  }
  std::vector<VesselEnd> ends = FindClosedSurfaceEnds(surface, progress);
  if (ends.size() < 2)
  {
    throw InputError(what + ": --auto-endpoints found " + std::to_string(ends.size()) +
      " vessel end(s); give --inlet and --outlet points");
  }
  input.DetectedEnds = ends;
  input.EndpointsDetected = true;
  input.Endpoints = EndpointsFromEnds(ends, options.Inlet);
  NoteEnds(input, "vessel ends found", options.Inlet.has_value());
  return input;
}

VesselInput ReadVesselInput(const std::string& path, const VesselInputOptions& options, const Progress& progress)
{
  if (path.empty())
  {
    throw InputError("no input surface or labelmap given (see --help)");
  }
  if (!IsLabelmapFile(path))
  {
    if (!options.Labelmap.SegmentName.empty() || options.Labelmap.Selection.Label || options.Labelmap.Selection.Threshold)
    {
      throw InputError(path + ": --segment, --label and --threshold apply to labelmaps and volumes (NRRD, NIfTI, MetaImage), not to surfaces");
    }
    return ResolveEndpoints(ReadSurface(path), options, path, progress);
  }
  return LabelmapVesselInput(ReadBinaryLabelmap(path, options.Labelmap), options, path, progress);
}

VesselInput LabelmapVesselInput(const BinaryLabelmap& labelmap, const VesselInputOptions& options, const std::string& what,
  const Progress& progress)
{
  // The piece the endpoints lie in (the inlet first); without them the largest.
  std::vector<Eigen::Vector3d> endpoints;
  if (options.Inlet)
  {
    endpoints.push_back(*options.Inlet);
    endpoints.insert(endpoints.end(), options.Outlets.begin(), options.Outlets.end());
  }
  LabelmapSurface extracted = ExtractLabelmapSurface(labelmap, options.LabelmapSurface, endpoints, progress);
  const vtkSmartPointer<vtkPolyData> surface = PrepareSurface(extracted.Surface, what + " (labelmap surface)");
  VesselInput input = ResolveEndpoints(surface, options, what, progress);
  input.FromLabelmap = true;
  input.Notes.insert(input.Notes.begin(), extracted.Notes.begin(), extracted.Notes.end());
  return input;
}

} // namespace fc
