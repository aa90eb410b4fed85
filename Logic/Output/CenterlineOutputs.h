#pragma once
// Every output of a run into one folder:
//   centerline.vtp, paths.vtp, curves/branch-N.mrk.json, endpoints.mrk.json,
//   tree.json, measurements.csv
// Each file is written to a temporary name beside it and renamed into place
// only once complete, so a failed run leaves earlier results intact.
#include "CenterlineMeasurements.h"
#include "CenterlineResult.h"
#include "Progress.h"

#include <string>
#include <vector>

namespace fc {

// Creates the folder when missing. Throws InputError naming the folder or file
// that cannot be created or written. Returns the paths written.
std::vector<std::string> WriteCenterlineOutputs(const CenterlineResult& result,
  const CenterlineMeasurements& measurements, const std::string& folder, const Progress& progress = Progress());

} // namespace fc
