#include "CenterlinePolyData.h"
#include "Errors.h"
#include "PathProfile.h"
#include "VtkXmlFile.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <limits>

namespace fc {

namespace {
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

// One named point attribute, filled polyline by polyline.
struct PointAttribute {
  const char* Name;
  const char* Alias; // VMTK's name for the same values, or nullptr
  bool Present = false;
  vtkSmartPointer<vtkDoubleArray> Values = vtkSmartPointer<vtkDoubleArray>::New();

  void Append(const std::vector<double>& values, size_t first, size_t count)
  {
    const bool available = count > 0 && values.size() == first + count;
    this->Present = this->Present || available;
    for (size_t i = first; i < first + count; ++i)
    {
      this->Values->InsertNextValue(available ? values[i] : NaN);
    }
  }

  void AddTo(vtkPointData* pointData)
  {
    if (!this->Present)
    {
      return;
    }
    this->Values->SetName(this->Name);
    pointData->AddArray(this->Values);
    if (this->Alias)
    {
      vtkNew<vtkDoubleArray> alias;
      alias->DeepCopy(this->Values);
      alias->SetName(this->Alias);
      pointData->AddArray(alias);
    }
  }
};

// The point arrays both centerline.vtp and paths.vtp carry, filled from
// anything with Radius, EquivalentRadius, Pressure and Abscissa vectors
// (a CenterlineBranch or a PathProfile).
struct CenterlinePointAttributes {
  PointAttribute Radius{ "Radius", "MaximumInscribedSphereRadius" };
  PointAttribute EquivalentRadius{ "EquivalentRadius", nullptr };
  PointAttribute Pressure{ "Pressure", nullptr };
  PointAttribute Abscissa{ "Abscissa", "Abscissas" };

  template <class Source>
  void Append(const Source& source, size_t count)
  {
    this->Radius.Append(source.Radius, 0, count);
    this->EquivalentRadius.Append(source.EquivalentRadius, 0, count);
    this->Pressure.Append(source.Pressure, 0, count);
    this->Abscissa.Append(source.Abscissa, 0, count);
  }

  void AddTo(vtkPointData* pointData)
  {
    for (PointAttribute* attribute : { &this->Radius, &this->EquivalentRadius, &this->Pressure, &this->Abscissa })
    {
      attribute->AddTo(pointData);
    }
    if (this->Radius.Present)
    {
      pointData->SetActiveScalars("Radius");
    }
  }
};

vtkIdType AppendPolyline(vtkPoints* points, vtkCellArray* lines, const std::vector<Eigen::Vector3d>& polyline)
{
  const vtkIdType first = points->GetNumberOfPoints();
  lines->InsertNextCell(static_cast<vtkIdType>(polyline.size()));
  for (size_t i = 0; i < polyline.size(); ++i)
  {
    points->InsertNextPoint(polyline[i].data());
    lines->InsertCellPoint(first + static_cast<vtkIdType>(i));
  }
  return first;
}

vtkSmartPointer<vtkIntArray> IntArray(const char* name)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  return array;
}

} // namespace

vtkSmartPointer<vtkPolyData> BuildCenterlinePolyData(const CenterlineResult& result)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  CenterlinePointAttributes attributes;
  vtkSmartPointer<vtkIntArray> branchIds = IntArray("BranchId");
  vtkSmartPointer<vtkIntArray> parentIds = IntArray("ParentBranchId");
  vtkSmartPointer<vtkIntArray> endIds = IntArray("EndBoundaryId");
  for (size_t id = 0; id < result.Branches.size(); ++id)
  {
    const CenterlineBranch& branch = result.Branches[id];
    const size_t n = branch.Points.size();
    if (n == 0)
    {
      continue;
    }
    AppendPolyline(points, lines, branch.Points);
    attributes.Append(branch, n);
    branchIds->InsertNextValue(static_cast<int>(id));
    parentIds->InsertNextValue(branch.ParentId);
    endIds->InsertNextValue(branch.EndBoundaryId);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetLines(lines);
  attributes.AddTo(polyData->GetPointData());
  polyData->GetCellData()->AddArray(branchIds);
  polyData->GetCellData()->AddArray(parentIds);
  polyData->GetCellData()->AddArray(endIds);
  return polyData;
}

vtkSmartPointer<vtkPolyData> BuildPathsPolyData(const CenterlineResult& result)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  CenterlinePointAttributes attributes;
  vtkSmartPointer<vtkIntArray> pointBranchIds = IntArray("BranchId");
  vtkSmartPointer<vtkIntArray> outletIds = IntArray("OutletId");
  vtkNew<vtkStringArray> outletNames;
  outletNames->SetName("OutletName");
  vtkNew<vtkDoubleArray> pathLengths;
  pathLengths->SetName("PathLength");
  for (const PathProfile& path : BuildPathProfiles(result))
  {
    const size_t n = path.Points.size();
    if (n == 0)
    {
      continue;
    }
    AppendPolyline(points, lines, path.Points);
    attributes.Append(path, n);
    for (int id : path.PointBranchIds)
    {
      pointBranchIds->InsertNextValue(id);
    }
    outletIds->InsertNextValue(path.OutletId);
    outletNames->InsertNextValue(path.OutletName);
    pathLengths->InsertNextValue(path.Length());
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetLines(lines);
  attributes.AddTo(polyData->GetPointData());
  polyData->GetPointData()->AddArray(pointBranchIds);
  polyData->GetCellData()->AddArray(outletIds);
  polyData->GetCellData()->AddArray(outletNames);
  polyData->GetCellData()->AddArray(pathLengths);
  vtkNew<vtkStringArray> fieldNames;
  fieldNames->DeepCopy(outletNames);
  fieldNames->SetName("OutletNames");
  polyData->GetFieldData()->AddArray(fieldNames);
  return polyData;
}

void WritePolyDataFile(vtkPolyData* polyData, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff(); // raw binary, not base64
  writer->SetCompressorTypeToZLib();
  // zlib's fastest level: the aorta's `extract` writes in 0.11-0.17 s instead
  // of 0.16-0.18 s at VTK's default level, files 2-7 % larger (measured).
  writer->SetCompressionLevel(1);
  writer->SetHeaderTypeToUInt64();
  WriteVtkXmlFile(writer, polyData, path);
}

void WriteCenterlinePolyData(const CenterlineResult& result, const std::string& path)
{
  WritePolyDataFile(BuildCenterlinePolyData(result), path);
}

void WritePathsPolyData(const CenterlineResult& result, const std::string& path)
{
  WritePolyDataFile(BuildPathsPolyData(result), path);
}

} // namespace fc
