#pragma once
// Every input a clinician has, turned into a surface and its endpoints:
// a surface file (closed, open-ended, or with ModelFaceID caps) or a labelmap
// / segmentation / grey-level volume, with endpoints given, read from a file
// by the caller, or found here.
#include "LabelmapReader.h"
#include "LabelmapSurface.h"
#include "Progress.h"
#include "VesselEnds.h"

#include <Eigen/Core>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

namespace fc {

struct VesselInputOptions {
  LabelmapReadOptions Labelmap;               // --segment, --label, --threshold
  LabelmapSurfaceParameters LabelmapSurface;
  std::optional<Eigen::Vector3d> Inlet;       // --inlet (or the inlet of --endpoints)
  std::vector<Eigen::Vector3d> Outlets;       // --outlet (or the outlets of --endpoints)
  bool AutoEndpoints = false;                 // --auto-endpoints
  std::vector<int> CapIds;                    // --cap-ids
};

struct VesselInput {
  vtkSmartPointer<vtkPolyData> Surface;       // ready for the pipeline (PrepareSurface applied)
  std::vector<Eigen::Vector3d> Endpoints;     // inlet first, then outlets
  std::vector<VesselEnd> DetectedEnds;        // ends found here (rims, caps, tips), widest first
  bool EndpointsDetected = false;
  bool FromLabelmap = false;
  std::vector<std::string> Notes;             // decisions made on the user's behalf, for the user
};

// A point of a Slicer point list, in file coordinates (LPS).
struct MarkedPoint {
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  bool Selected = true;
};

// SlicerVMTK's convention: the unselected point is the inlet, the selected
// ones are the outlets; when every point is selected the first is the inlet.
// Sets options.Inlet and options.Outlets. Throws InputError naming what when
// there are fewer than two points or more than one unselected point.
void SetEndpointsFromMarkedPoints(const std::vector<MarkedPoint>& points, VesselInputOptions& options, const std::string& what);

// Reads path: a labelmap format (IsLabelmapFile) through ITK, anything else
// as a surface (ReadSurface). Then ResolveEndpoints.
VesselInput ReadVesselInput(const std::string& path, const VesselInputOptions& options, const Progress& progress = {});

// The lumen surface of a labelmap (ExtractLabelmapSurface: the piece the
// endpoints lie in, or the largest), then ResolveEndpoints; the labelmap's
// notes come first.
VesselInput LabelmapVesselInput(const BinaryLabelmap& labelmap, const VesselInputOptions& options, const std::string& what,
  const Progress& progress = {});

// Endpoints for a prepared surface, in this order of precedence: the given
// inlet and outlets (on a ModelFaceID model, the caps they are near open);
// ModelFaceID caps (--cap-ids, or the faces shaped like flat caps when the
// model has several faces); open rims (widest = inlet unless an inlet is
// given); with AutoEndpoints, the tips of a closed surface. Small stray
// pieces beside the vessel are dropped with a note (KeepVesselComponent: the
// piece the endpoints are on, else the largest), and small holes in its wall
// closed with a note (FillWallHoles). Throws InputError naming
// what when a closed surface has no endpoints and no --auto-endpoints, when
// two large pieces leave the vessel unsure, when outlets are given without an
// inlet, or when fewer than two ends are found.
VesselInput ResolveEndpoints(vtkSmartPointer<vtkPolyData> surface, const VesselInputOptions& options,
  const std::string& what, const Progress& progress = {});

} // namespace fc
