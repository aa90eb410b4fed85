#include "VesselInput.h"
#include "Errors.h"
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
  if (options.Inlet && !options.Outlets.empty())
  {
    if (!options.CapIds.empty() || options.AutoEndpoints)
    {
      input.Notes.push_back("the given inlet and outlets are used; --cap-ids / --auto-endpoints ignored");
    }
    input.Endpoints.push_back(*options.Inlet);
    input.Endpoints.insert(input.Endpoints.end(), options.Outlets.begin(), options.Outlets.end());
    return input;
  }

  const std::vector<int> faces = ModelFaceIds(surface);
  if (!options.CapIds.empty() || faces.size() > 1)
  {
    std::vector<VesselEnd> caps;
    vtkSmartPointer<vtkPolyData> open = RemoveCapFaces(surface, options.CapIds, caps, what);
    input.Surface = PrepareSurface(open, what + " (caps removed)");
    input.DetectedEnds = caps;
    input.EndpointsDetected = true;
    input.Endpoints = EndpointsFromEnds(caps, options.Inlet);
    std::string kind = "cap faces (ModelFaceID";
    for (const VesselEnd& cap : caps)
    {
      kind += " " + std::to_string(cap.FaceId);
    }
    input.Notes.push_back(kind + ")");
    if (options.CapIds.empty() && !options.Inlet)
    {
      input.Notes.push_back("inlet: the widest cap, ModelFaceID " + std::to_string(caps.front().FaceId) + " (give --cap-ids INLET,OUTLET,... or --inlet to choose)");
    }
    else if (!options.Inlet)
    {
      input.Notes.push_back("inlet: the first cap listed, ModelFaceID " + std::to_string(caps.front().FaceId));
    }
    return input;
  }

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
  const BinaryLabelmap labelmap = ReadBinaryLabelmap(path, options.Labelmap);
  LabelmapSurface extracted = ExtractLabelmapSurface(labelmap, options.LabelmapSurface, options.Inlet, progress);
  const vtkSmartPointer<vtkPolyData> surface = PrepareSurface(extracted.Surface, path + " (labelmap surface)");
  VesselInput input = ResolveEndpoints(surface, options, path, progress);
  input.FromLabelmap = true;
  input.Notes.insert(input.Notes.begin(), extracted.Notes.begin(), extracted.Notes.end());
  return input;
}

} // namespace fc
