#include "MeasurementsTable.h"

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include <functional>
#include <vector>

namespace fc {

namespace {
struct DoubleColumn {
  const char* Name;
  std::function<double(const BranchMeasurements&)> Value;
};

const std::vector<DoubleColumn>& DoubleColumns()
{
  static const std::vector<DoubleColumn> columns = {
    { "number_of_points", [](const BranchMeasurements& m) { return double(m.NumberOfPoints); } },
    { "length_mm", [](const BranchMeasurements& m) { return m.Length; } },
    { "chord_mm", [](const BranchMeasurements& m) { return m.ChordLength; } },
    { "tortuosity", [](const BranchMeasurements& m) { return m.Tortuosity; } },
    { "mean_curvature_per_mm", [](const BranchMeasurements& m) { return m.MeanCurvature; } },
    { "max_curvature_per_mm", [](const BranchMeasurements& m) { return m.MaxCurvature; } },
    { "mean_torsion_per_mm", [](const BranchMeasurements& m) { return m.MeanTorsion; } },
    { "min_radius_mm", [](const BranchMeasurements& m) { return m.MinRadius; } },
    { "mean_radius_mm", [](const BranchMeasurements& m) { return m.MeanRadius; } },
    { "max_radius_mm", [](const BranchMeasurements& m) { return m.MaxRadius; } },
    { "min_equivalent_radius_mm", [](const BranchMeasurements& m) { return m.MinEquivalentRadius; } },
    { "mean_equivalent_radius_mm", [](const BranchMeasurements& m) { return m.MeanEquivalentRadius; } },
    { "max_equivalent_radius_mm", [](const BranchMeasurements& m) { return m.MaxEquivalentRadius; } },
    { "start_x_mm", [](const BranchMeasurements& m) { return m.StartPoint.x(); } },
    { "start_y_mm", [](const BranchMeasurements& m) { return m.StartPoint.y(); } },
    { "start_z_mm", [](const BranchMeasurements& m) { return m.StartPoint.z(); } },
    { "end_x_mm", [](const BranchMeasurements& m) { return m.EndPoint.x(); } },
    { "end_y_mm", [](const BranchMeasurements& m) { return m.EndPoint.y(); } },
    { "end_z_mm", [](const BranchMeasurements& m) { return m.EndPoint.z(); } },
  };
  return columns;
}

vtkSmartPointer<vtkIntArray> IntColumn(const char* name, size_t rows)
{
  auto column = vtkSmartPointer<vtkIntArray>::New();
  column->SetName(name);
  column->SetNumberOfValues(static_cast<vtkIdType>(rows));
  return column;
}
} // namespace

vtkSmartPointer<vtkTable> BuildMeasurementsTable(const CenterlineMeasurements& measurements)
{
  const size_t rows = measurements.Branches.size();
  auto branchId = IntColumn("branch_id", rows);
  auto parentId = IntColumn("parent_branch_id", rows);
  auto outletId = IntColumn("end_outlet_id", rows);
  vtkNew<vtkStringArray> outletName;
  outletName->SetName("end_outlet_name");
  outletName->SetNumberOfValues(static_cast<vtkIdType>(rows));
  std::vector<vtkSmartPointer<vtkDoubleArray>> doubles;
  for (const DoubleColumn& column : DoubleColumns())
  {
    doubles.push_back(vtkSmartPointer<vtkDoubleArray>::New());
    doubles.back()->SetName(column.Name);
    doubles.back()->SetNumberOfValues(static_cast<vtkIdType>(rows));
  }
  for (size_t r = 0; r < rows; ++r)
  {
    const BranchMeasurements& m = measurements.Branches[r];
    const vtkIdType row = static_cast<vtkIdType>(r);
    branchId->SetValue(row, m.BranchId);
    parentId->SetValue(row, m.ParentBranchId >= 0 ? m.ParentBranchId : -1);
    outletId->SetValue(row, m.EndBoundaryId >= 0 ? m.EndBoundaryId : -1);
    outletName->SetValue(row, m.EndBoundaryName);
    for (size_t c = 0; c < doubles.size(); ++c)
    {
      doubles[c]->SetValue(row, DoubleColumns()[c].Value(m));
    }
  }
  auto table = vtkSmartPointer<vtkTable>::New();
  table->AddColumn(branchId);
  table->AddColumn(parentId);
  table->AddColumn(outletId);
  table->AddColumn(outletName);
  for (const auto& column : doubles)
  {
    table->AddColumn(column);
  }
  return table;
}

} // namespace fc
