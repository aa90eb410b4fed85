#pragma once
// Where a vessel's ends are when nobody clicked them: the open rims of a
// surface with holes, the labelled caps of a model (ModelFaceID), or the tips
// of a closed surface found from geodesic distances.
#include "Progress.h"

#include <Eigen/Core>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

namespace fc {

struct VesselEnd {
  Eigen::Vector3d Point = Eigen::Vector3d::Zero();  // the endpoint handed to the cutter
  Eigen::Vector3d Center = Eigen::Vector3d::Zero(); // center of the rim, cap or cross-section near the tip
  double Radius = 0;                                // of that rim, cap or cross-section
  int FaceId = -1;                                  // ModelFaceID of a cap, else -1
};

// Every boundary loop of the surface (edges with one triangle), widest first.
std::vector<VesselEnd> FindOpenEnds(vtkPolyData* surface);

// The tips of a closed tubular surface: maxima of the geodesic distance from
// one extreme point, kept when they stand out from the rest of the surface by
// more than 1.5 local radii (persistence of the maximum), plus that extreme
// point itself. Widest first. Radius: of the cross-section two radii inside
// the tip.
std::vector<VesselEnd> FindClosedSurfaceEnds(vtkPolyData* surface, const Progress& progress = {});

// Faces of a model that carries the cell array "ModelFaceID": the caps are
// the faces in capIds (in that order), or, when capIds is empty, the faces
// shaped like flat caps (ClassifyModelFaces: planar disks creased against the
// wall), widest first; every other face is wall. Returns the surface without
// the caps (their rims open, the wall faces merged into one wall) and the caps
// in `caps`. Throws InputError naming what when an id is absent (listing the
// ids present) or fewer than two caps result (describing every face).
vtkSmartPointer<vtkPolyData> RemoveCapFaces(vtkPolyData* surface, const std::vector<int>& capIds,
  std::vector<VesselEnd>& caps, const std::string& what);

// For endpoints given on a face-labelled model: each point within 1.5 cap
// radii of a cap's centre (a face of capIds, or when it is empty a face shaped
// like a cap) opens that cap. Returns the surface without those caps (the
// input itself when no point is near a cap) and them in `caps`, in the order
// of the points. Throws InputError when capIds names an absent face.
vtkSmartPointer<vtkPolyData> RemoveCapFacesNear(vtkPolyData* surface, const std::vector<Eigen::Vector3d>& points,
  const std::vector<int>& capIds, std::vector<VesselEnd>& caps, const std::string& what);

// The distinct ModelFaceID values of surface (empty without the array).
std::vector<int> ModelFaceIds(vtkPolyData* surface);

// Inlet first, then outlets. With an inlet point, the end nearest to it is
// replaced by that point; otherwise ends[0] (the widest, or the first listed
// cap) is the inlet.
std::vector<Eigen::Vector3d> EndpointsFromEnds(const std::vector<VesselEnd>& ends,
  const std::optional<Eigen::Vector3d>& inlet = std::nullopt);

} // namespace fc
