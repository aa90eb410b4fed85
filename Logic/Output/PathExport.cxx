#include "PathExport.h"
#include "Csv.h"
#include "CenterlinePolyData.h"
#include "CurveGeometry.h"
#include "Errors.h"
#include "Markups.h"
#include "PathProfile.h"
#include "TextFile.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace fc {

namespace {
JsonValue Vector(const Eigen::Vector3d& v)
{
  return JsonValue::MakeArray({ v.x(), v.y(), v.z() });
}

std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

vtkSmartPointer<vtkDoubleArray> VectorArray(const char* name, const std::vector<Eigen::Vector3d>& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  for (const Eigen::Vector3d& v : values)
  {
    array->InsertNextTuple(v.data());
  }
  return array;
}

vtkSmartPointer<vtkDoubleArray> ScalarArray(const char* name, const std::vector<double>& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  for (double v : values)
  {
    array->InsertNextValue(v);
  }
  return array;
}

std::string Number(double value)
{
  return std::isfinite(value) ? FormatJsonNumber(value) : std::string();
}
} // namespace

PathFormat ParsePathFormat(const std::string& name)
{
  const std::string lower = Lower(name);
  if (lower == "json") return PathFormat::Json;
  if (lower == "csv") return PathFormat::Csv;
  if (lower == "mrk" || lower == "mrk.json") return PathFormat::Markups;
  if (lower == "vtp") return PathFormat::PolyData;
  throw InputError("--format: '" + name + "' is not a path format (json, csv, mrk or vtp)");
}

const char* PathFormatExtension(PathFormat format)
{
  switch (format)
  {
    case PathFormat::Csv: return ".csv";
    case PathFormat::Markups: return ".mrk.json";
    case PathFormat::PolyData: return ".vtp";
    case PathFormat::Json: break;
  }
  return ".json";
}

int FindOutlet(const CenterlineResult& result, const std::string& text)
{
  std::string names;
  for (const Boundary& b : result.Boundaries)
  {
    if (b.Id == InletId)
    {
      continue;
    }
    if (Lower(b.Name) == Lower(text) || std::to_string(b.Id) == text)
    {
      return b.Id;
    }
    names += (names.empty() ? "" : ", ") + std::to_string(b.Id) + " (" + b.Name + ")";
  }
  throw InputError("--to: no outlet '" + text + "'; the outlets are " + (names.empty() ? std::string("none") : names));
}

PlanningPath BuildPlanningPath(const CenterlineResult& result, int outletId, double step)
{
  PlanningPath path;
  const PathProfile profile = BuildPathProfile(result, outletId);
  if (profile.Points.size() < 2)
  {
    throw InputError("path: no centerline reaches outlet " + std::to_string(outletId));
  }
  path.OutletId = outletId;
  path.OutletName = profile.OutletName;
  path.BranchIds = profile.BranchIds;
  path.Step = step;
  const std::vector<double>& radius = !profile.Radius.empty() ? profile.Radius : profile.EquivalentRadius;
  const double start = profile.Abscissa.empty() ? 0.0 : profile.Abscissa.front();
  path.Samples = ResamplePath(profile.Points, radius, step, start);

  // Frenet frame and torsion on the resampled points, with the window
  // ResamplePath used for the tangent (1.5 steps, at least the median radius).
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> radii;
  for (const PathSample& sample : path.Samples)
  {
    positions.push_back(sample.Position);
    if (std::isfinite(sample.Radius) && sample.Radius > 0) { radii.push_back(sample.Radius); }
  }
  double window = 1.5 * step;
  if (!radii.empty())
  {
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    window = std::max(window, radii[radii.size() / 2]);
  }
  const CurveGeometry geometry = ComputeCurveGeometry(positions, window);
  path.Torsion = geometry.Torsion;
  const size_t n = path.Samples.size();
  for (size_t i = 0; i < n; ++i)
  {
    const PathSample& sample = path.Samples[i];
    // The Frenet normal points where the tangent turns; undefined on a
    // straight stretch, where the transported normal stands in for it.
    const size_t a = i > 0 ? i - 1 : i, b = i + 1 < n ? i + 1 : i;
    Eigen::Vector3d turn = path.Samples[b].Tangent - path.Samples[a].Tangent;
    turn -= turn.dot(sample.Tangent) * sample.Tangent;
    const double ds = std::max(1e-12, path.Samples[b].Abscissa - path.Samples[a].Abscissa);
    Eigen::Vector3d normal = (turn.norm() / ds > 1e-6 && sample.Curvature > 1e-6) ? Eigen::Vector3d(turn.normalized())
                                                                                   : sample.Normal;
    path.FrenetNormal.push_back(normal);
    path.FrenetBinormal.push_back(sample.Tangent.cross(normal));
  }
  return path;
}

JsonValue BuildPathJson(const PlanningPath& path)
{
  JsonValue document = JsonValue::MakeObject();
  document.Set("format", "SlicerFlowCenterline path");
  document.Set("version", 1);
  document.Set("coordinates", "file coordinates of the input surface, mm");
  JsonValue outlet = JsonValue::MakeObject();
  outlet.Set("id", path.OutletId);
  outlet.Set("name", path.OutletName);
  document.Set("outlet", std::move(outlet));
  JsonValue branches = JsonValue::MakeArray();
  for (int id : path.BranchIds) { branches.Append(id); }
  document.Set("branch_ids", std::move(branches));
  document.Set("step_mm", path.Step);
  const double length = path.Samples.empty() ? 0.0 : path.Samples.back().Abscissa - path.Samples.front().Abscissa;
  document.Set("length_mm", length);
  document.Set("number_of_points", static_cast<int>(path.Samples.size()));
  JsonValue points = JsonValue::MakeArray();
  for (const PathSample& sample : path.Samples)
  {
    JsonValue point = JsonValue::MakeObject();
    point.Set("position", Vector(sample.Position));
    point.Set("tangent", Vector(sample.Tangent));
    point.Set("normal", Vector(sample.Normal));
    point.Set("binormal", Vector(sample.Binormal));
    point.Set("radius_mm", std::isfinite(sample.Radius) ? JsonValue(sample.Radius) : JsonValue());
    point.Set("arc_length_mm", sample.Abscissa);
    point.Set("curvature_per_mm", sample.Curvature);
    points.Append(std::move(point));
  }
  document.Set("points", std::move(points));
  return document;
}

std::string FormatPathCsv(const PlanningPath& path)
{
  std::string text = "arc_length_mm,x_mm,y_mm,z_mm,tangent_x,tangent_y,tangent_z,normal_x,normal_y,normal_z,"
                     "binormal_x,binormal_y,binormal_z,radius_mm,curvature_per_mm\n";
  for (const PathSample& s : path.Samples)
  {
    const double values[] = { s.Abscissa, s.Position.x(), s.Position.y(), s.Position.z(), s.Tangent.x(), s.Tangent.y(),
      s.Tangent.z(), s.Normal.x(), s.Normal.y(), s.Normal.z(), s.Binormal.x(), s.Binormal.y(), s.Binormal.z(), s.Radius,
      s.Curvature };
    std::vector<std::string> fields;
    for (const double value : values) fields.push_back(Number(value));
    text += CsvRow(fields);
  }
  return text;
}

vtkSmartPointer<vtkPolyData> BuildPathPolyData(const PlanningPath& path)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  std::vector<Eigen::Vector3d> tangents, normals;
  std::vector<double> radius, abscissa, curvature;
  lines->InsertNextCell(static_cast<vtkIdType>(path.Samples.size()));
  for (const PathSample& s : path.Samples)
  {
    lines->InsertCellPoint(points->InsertNextPoint(s.Position.data()));
    tangents.push_back(s.Tangent);
    normals.push_back(s.Normal);
    radius.push_back(s.Radius);
    abscissa.push_back(s.Abscissa);
    curvature.push_back(s.Curvature);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetLines(lines);
  vtkPointData* pd = polyData->GetPointData();
  pd->AddArray(ScalarArray("MaximumInscribedSphereRadius", radius));
  pd->AddArray(ScalarArray("Abscissas", abscissa));
  pd->AddArray(VectorArray("ParallelTransportNormals", normals));
  pd->AddArray(VectorArray("FrenetTangent", tangents));
  pd->AddArray(VectorArray("FrenetNormal", path.FrenetNormal));
  pd->AddArray(VectorArray("FrenetBinormal", path.FrenetBinormal));
  pd->AddArray(ScalarArray("Curvature", curvature));
  pd->AddArray(ScalarArray("Torsion", path.Torsion));
  vtkNew<vtkIntArray> outlet;
  outlet->SetName("OutletId");
  outlet->InsertNextValue(path.OutletId);
  polyData->GetCellData()->AddArray(outlet);
  const double length = path.Samples.empty() ? 0.0 : path.Samples.back().Abscissa - path.Samples.front().Abscissa;
  polyData->GetCellData()->AddArray(ScalarArray("Length", { length }));
  return polyData;
}

JsonValue BuildPathMarkups(const PlanningPath& path)
{
  CenterlineBranch branch;
  for (const PathSample& s : path.Samples)
  {
    branch.Points.push_back(s.Position);
    branch.Radius.push_back(s.Radius);
  }
  if (std::any_of(branch.Radius.begin(), branch.Radius.end(), [](double r) { return !std::isfinite(r); }))
  {
    branch.Radius.clear();
  }
  return BuildBranchCurveMarkups(branch, "path to " + path.OutletName);
}

void WritePlanningPath(const PlanningPath& path, PathFormat format, const std::string& fileName)
{
  switch (format)
  {
    case PathFormat::Json: WriteJsonFile(BuildPathJson(path), fileName); return;
    case PathFormat::Csv: WriteTextFile(FormatPathCsv(path), fileName); return;
    case PathFormat::Markups: WriteJsonFile(BuildPathMarkups(path), fileName); return;
    case PathFormat::PolyData: WritePolyDataFile(BuildPathPolyData(path), fileName); return;
  }
}

} // namespace fc
