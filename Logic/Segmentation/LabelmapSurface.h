#pragma once
// The lumen surface of a binary labelmap: the connected piece that matters,
// discrete flying edges, smoothing that keeps every vertex within half a voxel
// of where the labelmap boundary put it, and decimation to a target size.
#include "BinaryLabelmap.h"
#include "Progress.h"

#include <Eigen/Core>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

namespace fc {

struct LabelmapSurfaceParameters {
  int SmoothingIterations = 30;
  double SmoothingPassBand = 0.05;   // windowed sinc pass band (smaller: smoother)
  double MaximumDisplacement = 0.5;  // voxels (index space): largest move from the unsmoothed vertex
  int TargetTriangles = 20000;       // decimate above this size (0: never)
  double DecimationError = 0.25;     // voxels: largest distance decimation may move the surface
};

struct LabelmapSurface {
  vtkSmartPointer<vtkPolyData> Surface; // physical coordinates (the labelmap's, LPS for medical images)
  std::vector<std::string> Notes;       // what was decided on the user's behalf
  size_t KeptVoxels = 0;
};

// keepNear: a point (physical) inside or near the piece to keep, e.g. the
// inlet; without it the largest 6-connected piece is kept (with a note when
// there are several; 6-connected, so that the piece kept is the piece the
// surface extraction closes). Holes enclosed in the piece are filled, and
// blobs hanging on it by a bridge one or two voxels thick dropped, with a
// note. Throws InputError when the mask is empty or keepNear is farther than
// 3 voxels from every lumen voxel.
LabelmapSurface ExtractLabelmapSurface(const BinaryLabelmap& labelmap, const LabelmapSurfaceParameters& parameters,
  const std::optional<Eigen::Vector3d>& keepNear = std::nullopt, const Progress& progress = {});

// The same with every endpoint (inlet first): the piece that most endpoints
// lie in (within 3 voxels) is kept; the inlet must lie in one.
LabelmapSurface ExtractLabelmapSurface(const BinaryLabelmap& labelmap, const LabelmapSurfaceParameters& parameters,
  const std::vector<Eigen::Vector3d>& keepNear, const Progress& progress = {});

// 6-connected pieces of the mask: piece index per voxel (-1 outside) and the
// voxel count of each piece.
std::vector<int> LabelConnectedPieces(const BinaryLabelmap& labelmap, std::vector<size_t>& pieceSizes);

} // namespace fc
