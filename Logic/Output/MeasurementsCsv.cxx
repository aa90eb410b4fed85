#include "MeasurementsCsv.h"
#include "Csv.h"
#include "Json.h"
#include "MeasurementsTable.h"
#include "TextFile.h"

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkStringArray.h>

#include <cmath>
#include <string>
#include <vector>

namespace fc {

namespace {
// Undefined values (negative ids, NaN) are empty cells.
std::string Cell(vtkAbstractArray* column, vtkIdType row)
{
  if (auto* ints = vtkIntArray::SafeDownCast(column))
  {
    const int value = ints->GetValue(row);
    return value >= 0 ? std::to_string(value) : std::string();
  }
  if (auto* doubles = vtkDoubleArray::SafeDownCast(column))
  {
    const double value = doubles->GetValue(row);
    return std::isfinite(value) ? FormatJsonNumber(value, true) : std::string();
  }
  return column->GetVariantValue(row).ToString();
}
} // namespace

std::string FormatMeasurementsCsv(const CenterlineMeasurements& measurements)
{
  vtkSmartPointer<vtkTable> table = BuildMeasurementsTable(measurements);
  std::vector<std::string> fields;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    fields.push_back(table->GetColumnName(c));
  }
  std::string csv = CsvRow(fields);
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    fields.clear();
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      fields.push_back(Cell(table->GetColumn(c), r));
    }
    csv += CsvRow(fields);
  }
  return csv;
}

void WriteMeasurementsCsv(const CenterlineMeasurements& measurements, const std::string& path)
{
  WriteTextFile(FormatMeasurementsCsv(measurements), path);
}

} // namespace fc
