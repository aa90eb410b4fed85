#pragma once
// The one-line JSON summary printed by `flowcenterline --summary-json`:
// counts, path lengths and the stage timings the caller measured.
#include "CenterlineMeasurements.h"
#include "CenterlineResult.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace fc {

// Stage name -> seconds, in the order given.
using StageTimings = std::vector<std::pair<std::string, double>>;

// {"status":"ok","branches":3,"outlets":2,"bifurcations":1,"total_length_mm":..,
//  "paths":[{"outlet_id":2,"outlet_name":"outlet 1","branch_ids":[0,1],"length_mm":..,
//  "stenosis_percent":..}],"timings_s":{"mesh":1.2,...}} — no newline.
// measurements may be null (then no bifurcation count and no stenosis values).
std::string BuildSummaryJsonLine(const CenterlineResult& result, const CenterlineMeasurements* measurements,
  const StageTimings& timingsSeconds);
std::string BuildSummaryJsonLine(const CenterlineResult& result, const CenterlineMeasurements* measurements,
  const std::map<std::string, double>& timingsSeconds);

} // namespace fc
