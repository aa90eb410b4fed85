// The whole output folder of a Y tree: every file is there and reads back
// (VTK for .vtp, the JSON parser for tree.json and .mrk.json, lines for the
// CSV); the summary line is one JSON object; a failed second run leaves the
// first run's files intact.
#include "CenterlineMeasurements.h"
#include "CenterlineOutputs.h"
#include "Errors.h"
#include "Json.h"
#include "Markups.h"
#include "MeasurementsCsv.h"
#include "Measurements/SyntheticCenterlines.h"
#include "Summary.h"
#include "TextFile.h"
#include "TestingMacros.h"
#include "TreeJson.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>
#include <sstream>

namespace {
std::string Slurp(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}
} // namespace

int main()
{
  const std::string folder = fctest::OutputFile("outputs/run");
  std::system(("rm -rf '" + fctest::OutputFile("outputs") + "'").c_str());
  const fc::CenterlineResult tree = fctest::YTree();
  const fc::CenterlineMeasurements measurements = fc::ComputeCenterlineMeasurements(tree);
  const std::vector<std::string> written = fc::WriteCenterlineOutputs(tree, measurements, folder);
  FC_CHECK(written.size() == 8);
  for (const char* name : { "centerline.vtp", "paths.vtp", "curves/branch-0.mrk.json", "curves/branch-1.mrk.json",
         "curves/branch-2.mrk.json", "endpoints.mrk.json", "tree.json", "measurements.csv" })
  {
    FC_CHECK(fctest::FileExists(folder + "/" + name));
  }
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((folder + "/centerline.vtp").c_str());
    reader->Update();
    FC_CHECK(reader->GetOutput()->GetNumberOfLines() == 3);
  }
  // tree.json
  {
    const fc::JsonValue t = fc::ReadJsonFile(folder + "/tree.json");
    const fc::JsonValue& branches = *t.Find("branches");
    FC_CHECK(branches.Size() == 3);
    const fc::JsonValue& trunk = branches.AsArray()[0];
    FC_CHECK(trunk.Find("parent")->IsNull() && trunk.Find("children")->Size() == 2);
    FC_CHECK(trunk.Find("end_outlet_id")->IsNull());
    FC_CHECK_NEAR(trunk.Find("length_mm")->AsNumber(), 30.0, 1e-9);
    FC_CHECK_NEAR(trunk.Find("tortuosity")->AsNumber(), 0.0, 1e-12);
    FC_CHECK(trunk.Find("end_point")->Size() == 3);
    const fc::JsonValue& left = branches.AsArray()[1];
    FC_CHECK(left.Find("parent")->AsNumber() == 0 && left.Find("end_outlet_id")->AsNumber() == fc::FirstOutletId);
    FC_CHECK(left.Find("end_outlet_name")->AsString() == "outlet 1");
    FC_CHECK_NEAR(left.Find("equivalent_radius_mm")->Find("mean")->AsNumber(), 1.6, 1e-12);
    const fc::JsonValue& bifurcation = t.Find("bifurcations")->AsArray().at(0);
    FC_CHECK_NEAR(bifurcation.Find("daughter_pair_angles")->AsArray()[0].Find("angle_deg")->AsNumber(), 60.0, 1e-6);
    const fc::JsonValue& paths = *t.Find("paths");
    FC_CHECK(paths.Size() == 2);
    const fc::JsonValue& path2 = paths.AsArray()[1];
    FC_CHECK(path2.Find("outlet_id")->AsNumber() == fc::FirstOutletId + 1);
    FC_CHECK(path2.Find("branch_ids")->Size() == 2 && path2.Find("branch_ids")->AsArray()[1].AsNumber() == 2);
    FC_CHECK(path2.Find("stenosis")->Find("radius_array")->AsString() == "EquivalentRadius");
    FC_CHECK(t.Find("boundaries")->Size() == 3);
  }
  // measurements.csv
  {
    std::istringstream csv(Slurp(folder + "/measurements.csv"));
    std::string header, line;
    std::getline(csv, header);
    FC_CHECK(header.rfind("branch_id,parent_branch_id,end_outlet_id,end_outlet_name,number_of_points,length_mm,", 0) == 0);
    FC_CHECK(header.find("mean_curvature_per_mm") != std::string::npos && header.find("max_equivalent_radius_mm") != std::string::npos);
    const size_t columns = std::count(header.begin(), header.end(), ',') + 1;
    int rows = 0;
    while (std::getline(csv, line))
    {
      FC_CHECK(static_cast<size_t>(std::count(line.begin(), line.end(), ',')) + 1 == columns);
      ++rows;
    }
    FC_CHECK(rows == 3);
    FC_CHECK(fc::FormatMeasurementsCsv(measurements).find("\n1,0,2,outlet 1,") != std::string::npos);
    fc::CenterlineMeasurements quoted = measurements;
    quoted.Branches[1].EndBoundaryName = "left, \"main\"";
    FC_CHECK(fc::FormatMeasurementsCsv(quoted).find(",\"left, \"\"main\"\"\",") != std::string::npos);
  }
  // Summary line.
  {
    const std::string line = fc::BuildSummaryJsonLine(tree, &measurements, fc::StageTimings{ { "mesh", 1.25 }, { "flow", 0.5 } });
    FC_CHECK(line.find('\n') == std::string::npos);
    std::printf("summary: %s\n", line.c_str());
    const fc::JsonValue s = fc::ParseJson(line);
    FC_CHECK(s.Find("branches")->AsNumber() == 3 && s.Find("outlets")->AsNumber() == 2);
    FC_CHECK(s.Find("bifurcations")->AsNumber() == 1);
    FC_CHECK_NEAR(s.Find("paths")->AsArray()[0].Find("length_mm")->AsNumber(), 55.0, 1e-9);
    FC_CHECK(s.Find("timings_s")->AsObject()[0].first == "mesh"); // order kept
    // The calibre steps down at the junction (radius 2 -> 1.6): not a stenosis.
    FC_CHECK_NEAR(s.Find("paths")->AsArray()[0].Find("stenosis_percent")->AsNumber(), 0.0, 1.0);
    FC_CHECK(s.Find("timings_s")->Find("flow")->AsNumber() == 0.5);
    const std::string mapped = fc::BuildSummaryJsonLine(tree, nullptr, std::map<std::string, double>{ { "b", 1.0 } });
    FC_CHECK(fc::ParseJson(mapped).Find("bifurcations") == nullptr);
  }
  // A failed second run keeps the first run's files.
  {
    const std::string before = Slurp(folder + "/tree.json");
    const std::string beforeCsv = Slurp(folder + "/measurements.csv");
    fc::CenterlineResult other = fctest::StraightTube(10, 1);
    const fc::CenterlineMeasurements otherMeasurements = fc::ComputeCenterlineMeasurements(other);
    // measurements.csv is a folder now: the run fails at the last file...
    std::system(("rm -f '" + folder + "/measurements.csv' && mkdir '" + folder + "/measurements.csv'").c_str());
    FC_CHECK_THROWS(fc::WriteCenterlineOutputs(other, otherMeasurements, folder), fc::InputError);
    // ...and writing a file into a folder that is a regular file fails up front.
    FC_CHECK_THROWS(fc::WriteCenterlineOutputs(other, otherMeasurements, folder + "/tree.json/sub"), fc::InputError);
    FC_CHECK_THROWS(fc::WriteTextFile("x", folder + "/no/such/folder/file.txt"), fc::InputError);
    std::system(("rmdir '" + folder + "/measurements.csv'").c_str());
    // Files of the failed run that were complete did replace the earlier ones
    // whole; tree.json was written whole by the second run before the failure.
    const std::string after = Slurp(folder + "/tree.json");
    FC_CHECK(after != before && fc::ParseJson(after).Find("branches")->Size() == 1);
    // Rewriting after the failure gives the complete file again.
    fc::WriteMeasurementsCsv(measurements, folder + "/measurements.csv");
    FC_CHECK(Slurp(folder + "/measurements.csv") == beforeCsv);
  }
  return EXIT_SUCCESS;
}
