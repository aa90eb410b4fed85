#pragma once
// A phantom as marching cubes (or a Slicer segmentation) gives it: the lumen
// of another phantom as an implicit surface, its vessel ends cut flat by
// grid-aligned planes (the image box, a crop box, the scissors), sampled on a
// regular grid and meshed with flying edges. The grid may be turned against
// the vessel, so that an end plane is oblique to the vessel axis; the rim of
// each flat end keeps the chamfer marching cubes leaves there.
#include "Phantom.h"

#include <Eigen/Core>

#include <vector>

namespace fc {

struct MarchingCubesOptions {
  double Spacing = 0.2;                            // grid spacing in mm
  Eigen::Matrix3d Rotation = Eigen::Matrix3d::Identity(); // applied to the vessel before sampling
  double NoiseSigma = 0;                           // wall roughness (mm): random bumps 0.35-0.6 R wide
  unsigned int Seed = 1;
};

struct MarchingCubesPhantom {
  // ClosedSurface: the flying-edges surface (no BoundaryId, Capped left
  // empty). Endpoints: where the (rotated) analytic centerline meets each end
  // plane, inlet first; TrueCenterline and TrueRadius rotated the same way.
  Phantom Vessel;
  // Outward unit normal of each end plane (a grid axis), in Endpoints order;
  // end k's plane passes through Vessel.Endpoints[k].
  std::vector<Eigen::Vector3d> EndNormals;
  // Outward unit tangent of the centerline at each end.
  std::vector<Eigen::Vector3d> EndTangents;
};

// source: any phantom with analytic centerline polylines (tubes, Y,
// trifurcation, stenosis): its TrueCenterline, TrueRadius and Endpoints are
// used, not its surface. Throws InputError for a non-positive spacing.
MarchingCubesPhantom MakeMarchingCubesPhantom(const Phantom& source, const MarchingCubesOptions& options);

// A rotation by `degrees` about the unit axis, for MarchingCubesOptions.
Eigen::Matrix3d RotationDegrees(double degrees, const Eigen::Vector3d& axis);

} // namespace fc
