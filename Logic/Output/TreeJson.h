#pragma once
// tree.json: the centerline tree for scripts and reports. Boundaries, branches
// (id, parent, children, end points, outlet reached, measurements),
// bifurcations with their angles, and for each outlet the branch-id path from
// the inlet with its stenosis measurement. Keys carry their units (length_mm);
// coordinates are the file coordinates of the input surface, mm; values that
// are undefined are null.
#include "CenterlineMeasurements.h"
#include "CenterlineResult.h"
#include "Json.h"

#include <string>

namespace fc {

JsonValue BuildTreeJson(const CenterlineResult& result, const CenterlineMeasurements& measurements);
void WriteTreeJson(const CenterlineResult& result, const CenterlineMeasurements& measurements, const std::string& path);

} // namespace fc
