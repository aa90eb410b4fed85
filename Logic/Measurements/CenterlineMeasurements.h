#pragma once
// All measurements of a centerline tree, as the writers take them.
#include "BranchMeasurements.h"
#include "Stenosis.h"

#include "Progress.h"

#include <vector>

namespace fc {

struct CenterlineMeasurements {
  std::vector<BranchMeasurements> Branches;           // indexed like CenterlineResult::Branches
  std::vector<BifurcationMeasurements> Bifurcations;
  std::vector<StenosisMeasurement> Stenoses;          // one per outlet path
};

CenterlineMeasurements ComputeCenterlineMeasurements(const CenterlineResult& result,
  const MeasurementOptions& options = MeasurementOptions(), const Progress& progress = Progress());

} // namespace fc
