#pragma once
// Percent diameter reduction along an inlet-to-outlet path, NASCET-like:
// 100 * (1 - r_min / r_ref) with r_ref the mean of the radius proximal and
// distal to the narrowest point, measured a few radii beyond the narrowing.
#include "BranchMeasurements.h"
#include "PathProfile.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace fc {

struct StenosisMeasurement {
  int OutletId = -1;
  std::string OutletName;
  bool Valid = false;               // false when the path is too short to have references
  std::string RadiusArrayName;      // "EquivalentRadius" (preferred) or "Radius"
  double PercentDiameterReduction = 0;
  double MinimumRadius = 0;         // mm, at the narrowest point
  double ReferenceRadius = 0;       // mm
  double ProximalReferenceRadius = 0; // mm, NaN when that side lies outside the path
  double DistalReferenceRadius = 0;   // mm, NaN when that side lies outside the path
  Eigen::Vector3d Point = Eigen::Vector3d::Zero(); // narrowest point
  double Abscissa = 0;              // mm, from the inlet (the path's Abscissa when present)
  int BranchId = -1;                // branch holding the narrowest point
  int PointIndex = -1;              // its index within that branch
};

// Radius profile version, for any sampled profile: s = arc length (increasing),
// r = radius at each s. Fills the fields other than OutletId, OutletName,
// RadiusArrayName, Point, BranchId, PointIndex; Abscissa is s at the narrowest
// point. Returns the index of the narrowest point in PointIndex.
StenosisMeasurement MeasureStenosisOnProfile(const std::vector<double>& s, const std::vector<double>& r,
  const MeasurementOptions& options = MeasurementOptions());

// Uses EquivalentRadius when the whole path has it, else Radius; Valid is false
// when neither is available.
StenosisMeasurement MeasureStenosis(const PathProfile& path, const MeasurementOptions& options = MeasurementOptions());

} // namespace fc
