#pragma once
// Percent diameter reduction along an inlet-to-outlet path, NASCET-like:
// 100 * (1 - r_min / r_ref) with r_ref the healthy radius at the narrowest
// point, interpolated along the path between the references taken proximally
// and distally a few radii beyond the narrowing (so a tapering vessel is
// graded against its own local calibre). A point is a narrowing only when it
// is narrower than both references: a step down in calibre reads 0 %.
// Junctions and path ends are not searched (see MeasurementOptions).
#include "BranchMeasurements.h"
#include "PathProfile.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace fc {

// How PercentDiameterReduction is defined, for the files that report it.
extern const char* const StenosisDefinition;

struct StenosisMeasurement {
  int OutletId = -1;
  std::string OutletName;
  bool Valid = false;               // false when no point has references on both sides
  std::string RadiusArrayName;      // "EquivalentRadius" (preferred) or "Radius"
  double PercentDiameterReduction = 0;
  double MinimumRadius = 0;         // mm, at the narrowest point
  double ReferenceRadius = 0;       // mm
  // mm; where the reference window does not fit on the path (close to a
  // junction or an end), the median of what is there on that side.
  double ProximalReferenceRadius = 0;
  double DistalReferenceRadius = 0;
  Eigen::Vector3d Point = Eigen::Vector3d::Zero(); // narrowest point
  double Abscissa = 0;              // mm, from the inlet (the path's Abscissa when present)
  int BranchId = -1;                // branch holding the narrowest point
  int PointIndex = -1;              // its index within that branch
};

// Radius profile version, for any sampled profile: s = arc length (increasing),
// r = radius at each s. Fills the fields other than OutletId, OutletName,
// RadiusArrayName, Point, BranchId, PointIndex; Abscissa is s at the narrowest
// point. Returns the index of the narrowest point in PointIndex. Non-finite or
// non-positive radii are skipped (the path version marks junctions that way);
// points within StenosisEndExclusionRadii of either end are not candidates.
StenosisMeasurement MeasureStenosisOnProfile(const std::vector<double>& s, const std::vector<double>& r,
  const MeasurementOptions& options = MeasurementOptions());

// Uses EquivalentRadius when the whole path has it, else Radius; Valid is false
// when neither is available. Points within StenosisJunctionExclusionRadii
// (radii of the branch on that side) of a junction are neither candidates nor references.
StenosisMeasurement MeasureStenosis(const PathProfile& path, const MeasurementOptions& options = MeasurementOptions());

} // namespace fc
