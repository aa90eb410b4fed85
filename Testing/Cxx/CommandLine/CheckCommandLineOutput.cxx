// Checks on the files flowcenterline path and report write, for
// CommandLineRuns.sh. Exit 0 when the file passes, 1 with the reason on
// standard error otherwise.
//
//   path-json PATH.json SCHEMA.json STEP TREE.json   valid against the schema, samples STEP apart
//                                                    (within 1 %), the last one at the outlet
//   path-csv PATH.csv PATH.json                      the header, one row per point of PATH.json
//   path-mrk PATH.mrk.json                           a Slicer curve markup in LPS, Markups schema
//   path-vtp PATH.vtp PATH.json                      one line, VMTK's arrays, one tuple a point
//   png FILE WIDTH HEIGHT                            a picture of that size, not blank
#include "Json.h"
#include "Output/JsonSchemaCheck.h"
#include "Output/MarkupsSchemaCheck.h"
#include "PictureCheck.h"
#include "TestingMacros.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/Core>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace {
Eigen::Vector3d Point(const fc::JsonValue* array)
{
  if (!array || !array->IsArray() || array->Size() != 3)
  {
    return Eigen::Vector3d::Constant(std::nan(""));
  }
  const std::vector<fc::JsonValue>& v = array->AsArray();
  return Eigen::Vector3d(v[0].AsNumber(), v[1].AsNumber(), v[2].AsNumber());
}

size_t NumberOfPoints(const std::string& pathJson)
{
  return fc::ReadJsonFile(pathJson).Find("points")->Size();
}

int CheckPathJson(const std::string& file, const std::string& schemaFile, double step, const std::string& treeFile)
{
  const fc::JsonValue schema = fc::ReadJsonFile(schemaFile);
  fctest::JsonSchemaCheck check(schema);
  const fc::JsonValue document = fc::ReadJsonFile(file);
  const std::vector<std::string> errors = check.Validate(document);
  for (const std::string& error : errors)
  {
    std::fprintf(stderr, "%s: schema: %s\n", file.c_str(), error.c_str());
  }
  FC_CHECK(errors.empty());
  FC_CHECK_NEAR(document.Find("step_mm")->AsNumber(), step, 1e-12 * step);

  // Every interval but the last (which ends at the outlet) is one step long
  // along the curve; as a chord too, but for the one or two intervals that
  // straddle the corner the tree has at a junction (chord < arc there).
  const std::vector<fc::JsonValue>& points = document.Find("points")->AsArray();
  FC_CHECK(points.size() >= 3);
  double worstArc = 0, worstChord = 0;
  int chordsOff = 0;
  for (size_t i = 1; i < points.size(); ++i)
  {
    const double arc = points[i].Find("arc_length_mm")->AsNumber() - points[i - 1].Find("arc_length_mm")->AsNumber();
    const double chord = (Point(points[i].Find("position")) - Point(points[i - 1].Find("position"))).norm();
    FC_CHECK(chord <= arc * (1 + 1e-9));
    if (i + 1 < points.size())
    {
      worstArc = std::max(worstArc, std::fabs(arc - step) / step);
      worstChord = std::max(worstChord, std::fabs(chord - step) / step);
      chordsOff += std::fabs(chord - step) > 0.01 * step ? 1 : 0;
    }
    else
    {
      FC_CHECK(arc > 0 && arc <= step * 1.01);
    }
  }
  std::printf("%s: %zu points, worst spacing error %.3f %% along the curve, %.3f %% as chords (%d chords off by more "
              "than 1 %%; step %g mm)\n", file.c_str(), points.size(), 100 * worstArc, 100 * worstChord, chordsOff, step);
  FC_CHECK(worstArc <= 0.01);
  FC_CHECK(worstChord <= 0.05);
  FC_CHECK(chordsOff <= 2);

  // The last point is at the outlet tree.json names (its cap center).
  const fc::JsonValue tree = fc::ReadJsonFile(treeFile);
  const double outletId = document.Find("outlet")->Find("id")->AsNumber();
  const fc::JsonValue* outlet = nullptr;
  for (const fc::JsonValue& boundary : tree.Find("boundaries")->AsArray())
  {
    if (boundary.Find("id")->AsNumber() == outletId) { outlet = &boundary; }
  }
  FC_CHECK(outlet != nullptr);
  const double distance = (Point(points.back().Find("position")) - Point(outlet->Find("center"))).norm();
  const double radius = outlet->Find("radius_mm")->AsNumber();
  std::printf("last point %.3f mm from the center of %s (radius %.3f mm)\n", distance,
    outlet->Find("name")->AsString().c_str(), radius);
  FC_CHECK(distance <= 0.25 * radius);
  return EXIT_SUCCESS;
}

int CheckPathCsv(const std::string& file, const std::string& pathJson)
{
  std::ifstream csv(file);
  FC_CHECK(csv.good());
  std::string line;
  std::getline(csv, line);
  FC_CHECK(line.rfind("arc_length_mm,x_mm,y_mm,z_mm,tangent_x,tangent_y,tangent_z,normal_x", 0) == 0);
  FC_CHECK(line.find("radius_mm") != std::string::npos && line.find("curvature_per_mm") != std::string::npos);
  size_t rows = 0;
  while (std::getline(csv, line))
  {
    rows += line.empty() ? 0 : 1;
  }
  std::printf("%s: %zu rows (%zu points in the JSON)\n", file.c_str(), rows, NumberOfPoints(pathJson));
  FC_CHECK(rows == NumberOfPoints(pathJson));
  return EXIT_SUCCESS;
}

int CheckPathMarkups(const std::string& file)
{
  const fc::JsonValue markups = fc::ReadJsonFile(file);
  const std::string violation = fctest::CheckMarkupsSchema(markups);
  if (!violation.empty())
  {
    std::fprintf(stderr, "%s: %s\n", file.c_str(), violation.c_str());
  }
  FC_CHECK(violation.empty());
  FC_CHECK(markups.Find("markups")->Size() == 1);
  const fc::JsonValue& curve = markups.Find("markups")->AsArray().at(0);
  FC_CHECK(curve.Find("type")->AsString() == "Curve");
  FC_CHECK(curve.Find("coordinateSystem")->AsString() == "LPS");
  FC_CHECK(curve.Find("controlPoints")->Size() >= 2);
  std::printf("%s: a Curve in LPS with %zu control points\n", file.c_str(), curve.Find("controlPoints")->Size());
  return EXIT_SUCCESS;
}

int CheckPathPolyData(const std::string& file, const std::string& pathJson)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  FC_CHECK(reader->CanReadFile(file.c_str()));
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* path = reader->GetOutput();
  const vtkIdType n = static_cast<vtkIdType>(NumberOfPoints(pathJson));
  std::printf("%s: %lld points, %lld lines\n", file.c_str(), static_cast<long long>(path->GetNumberOfPoints()),
    static_cast<long long>(path->GetNumberOfLines()));
  FC_CHECK(path->GetNumberOfPoints() == n);
  FC_CHECK(path->GetNumberOfLines() == 1);
  for (const char* name : { "MaximumInscribedSphereRadius", "Abscissas", "ParallelTransportNormals", "FrenetTangent" })
  {
    vtkDataArray* array = path->GetPointData()->GetArray(name);
    if (!array || array->GetNumberOfTuples() != n)
    {
      std::fprintf(stderr, "%s: no point array %s with one tuple a point\n", file.c_str(), name);
      return EXIT_FAILURE;
    }
  }
  FC_CHECK(path->GetPointData()->GetArray("ParallelTransportNormals")->GetNumberOfComponents() == 3);
  FC_CHECK(path->GetPointData()->GetArray("FrenetTangent")->GetNumberOfComponents() == 3);
  return EXIT_SUCCESS;
}

int Usage()
{
  std::fprintf(stderr, "usage: CheckCommandLineOutput path-json|path-csv|path-mrk|path-vtp|png FILE ...\n");
  return EXIT_FAILURE;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 3)
  {
    return Usage();
  }
  const std::string what = argv[1], file = argv[2];
  if (!fctest::FileExists(file))
  {
    std::fprintf(stderr, "%s does not exist\n", file.c_str());
    return EXIT_FAILURE;
  }
  try
  {
    if (what == "path-json" && argc == 6) return CheckPathJson(file, argv[3], std::atof(argv[4]), argv[5]);
    if (what == "path-csv" && argc == 4) return CheckPathCsv(file, argv[3]);
    if (what == "path-mrk" && argc == 3) return CheckPathMarkups(file);
    if (what == "path-vtp" && argc == 4) return CheckPathPolyData(file, argv[3]);
    if (what == "png" && argc == 5) return fctest::CheckPicture(file, std::atoi(argv[3]), std::atoi(argv[4])) ? 0 : 1;
  }
  catch (const std::exception& e)
  {
    // A member missing from a file reads as a null pointer or a type error.
    std::fprintf(stderr, "%s: %s\n", file.c_str(), e.what());
    return EXIT_FAILURE;
  }
  return Usage();
}
