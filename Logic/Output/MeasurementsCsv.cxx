#include "MeasurementsCsv.h"
#include "Json.h"
#include "TextFile.h"

#include <cmath>

namespace fc {

namespace {
std::string Number(double value)
{
  return std::isfinite(value) ? FormatJsonNumber(value, true) : std::string();
}

// RFC 4180 quoting when needed.
std::string Text(const std::string& text)
{
  if (text.find_first_of(",\"\r\n") == std::string::npos)
  {
    return text;
  }
  std::string quoted = "\"";
  for (char c : text)
  {
    quoted += c;
    if (c == '"') { quoted += '"'; }
  }
  return quoted + "\"";
}
} // namespace

std::string FormatMeasurementsCsv(const CenterlineMeasurements& measurements)
{
  std::string csv =
    "branch_id,parent_branch_id,end_outlet_id,end_outlet_name,number_of_points,length_mm,chord_mm,tortuosity,"
    "mean_curvature_per_mm,max_curvature_per_mm,mean_torsion_per_mm,"
    "min_radius_mm,mean_radius_mm,max_radius_mm,"
    "min_equivalent_radius_mm,mean_equivalent_radius_mm,max_equivalent_radius_mm,"
    "start_x_mm,start_y_mm,start_z_mm,end_x_mm,end_y_mm,end_z_mm\n";
  for (const BranchMeasurements& m : measurements.Branches)
  {
    const double values[] = { double(m.NumberOfPoints), m.Length, m.ChordLength, m.Tortuosity, m.MeanCurvature,
      m.MaxCurvature, m.MeanTorsion, m.MinRadius, m.MeanRadius, m.MaxRadius, m.MinEquivalentRadius,
      m.MeanEquivalentRadius, m.MaxEquivalentRadius, m.StartPoint.x(), m.StartPoint.y(), m.StartPoint.z(),
      m.EndPoint.x(), m.EndPoint.y(), m.EndPoint.z() };
    csv += std::to_string(m.BranchId) + ",";
    csv += (m.ParentBranchId >= 0 ? std::to_string(m.ParentBranchId) : std::string()) + ",";
    csv += (m.EndBoundaryId >= 0 ? std::to_string(m.EndBoundaryId) : std::string()) + ",";
    csv += Text(m.EndBoundaryName);
    for (double v : values)
    {
      csv += "," + Number(v);
    }
    csv += "\n";
  }
  return csv;
}

void WriteMeasurementsCsv(const CenterlineMeasurements& measurements, const std::string& path)
{
  WriteTextFile(FormatMeasurementsCsv(measurements), path);
}

} // namespace fc
