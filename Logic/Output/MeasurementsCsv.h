#pragma once
// measurements.csv: one row per branch, a header row whose names carry the
// units (length_mm, mean_curvature_per_mm). Undefined values are empty cells.
#include "CenterlineMeasurements.h"

#include <string>

namespace fc {

std::string FormatMeasurementsCsv(const CenterlineMeasurements& measurements);
void WriteMeasurementsCsv(const CenterlineMeasurements& measurements, const std::string& path);

} // namespace fc
