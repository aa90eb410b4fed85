#pragma once
// A vessel-like tube whose centerline and radius are known exactly: the
// ground truth of tests, benchmarks and the README sample.
#include "CappedSurface.h"

#include <Eigen/Core>
#include <string>
#include <vector>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace fc {

struct Phantom {
  std::string Name;
  // Closed surface with flat end caps tagged in "BoundaryId" (inlet InletId,
  // outlets FirstOutletId + k, wall WallId); Boundaries describe the caps.
  CappedSurface Capped;
  // The same surface without the BoundaryId array: what a boundary cutter gets.
  vtkSmartPointer<vtkPolyData> ClosedSurface;
  // One point on each end cap (its center), inlet first.
  std::vector<Eigen::Vector3d> Endpoints;
  // Dense analytic polylines (spacing <= 0.01 R), one per branch segment,
  // running inlet -> outlets.
  std::vector<std::vector<Eigen::Vector3d>> TrueCenterline;
  // Analytic lumen radius at each TrueCenterline point.
  std::vector<std::vector<double>> TrueRadius;
  double NominalRadius = 0;

  // Nearest distance from p to the analytic centerline curves.
  double DistanceToTrueCenterline(const Eigen::Vector3d& p) const;
  // Analytic lumen radius at the centerline point nearest to p.
  double TrueRadiusAt(const Eigen::Vector3d& p) const;
  // Sum of the lengths of all branch segments.
  double TrueCenterlineLength() const;
};

// Default number of points around the circumference of swept tubes.
constexpr int DefaultPhantomResolution = 48;

} // namespace fc
