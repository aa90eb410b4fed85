#pragma once
// The per-branch measurements as a table: one row per branch, one column per
// quantity, names carrying the units (length_mm, mean_curvature_per_mm).
// measurements.csv and Slicer's measurement table node are both made from it.
//
// Integer columns (ids) hold -1 where undefined (no parent, no outlet);
// double columns hold NaN where undefined.
#include "CenterlineMeasurements.h"

#include <vtkSmartPointer.h>
#include <vtkTable.h>

namespace fc {

vtkSmartPointer<vtkTable> BuildMeasurementsTable(const CenterlineMeasurements& measurements);

} // namespace fc
