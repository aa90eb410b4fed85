// Slicer Markups files: branch curves and the endpoint point list pass the
// markups-schema-v1.0.3 checks and carry what Slicer reads; endpoints round
// trip through the reader; the reader honours RAS/LPS, units and selection,
// and rejects what is not a point list.
#include "Errors.h"
#include "Markups.h"
#include "Measurements/SyntheticCenterlines.h"
#include "Output/MarkupsSchemaCheck.h"
#include "TestingMacros.h"

#include <fstream>

namespace {
void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

std::string PointList(const std::string& markupFields, const std::string& points)
{
  return "{\"@schema\": \"https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/"
         "Schema/markups-schema-v1.0.3.json#\", \"markups\": [{\"type\": \"Fiducial\"" +
    markupFields + ", \"controlPoints\": [" + points + "]}]}";
}
} // namespace

int main()
{
  const std::string folder = fctest::OutputFile("markups");
  std::system(("rm -rf '" + folder + "'").c_str());
  const fc::CenterlineResult tree = fctest::YTree();

  // Branch curves.
  const std::vector<std::string> curves = fc::WriteBranchCurveMarkups(tree, folder + "/curves");
  FC_CHECK(curves.size() == 3 && curves[1] == folder + "/curves/branch-1.mrk.json");
  for (size_t id = 0; id < curves.size(); ++id)
  {
    const fc::JsonValue doc = fc::ReadJsonFile(curves[id]);
    const std::string problem = fctest::CheckMarkupsSchema(doc);
    if (!problem.empty()) { std::fprintf(stderr, "%s: %s\n", curves[id].c_str(), problem.c_str()); }
    FC_CHECK(problem.empty());
    FC_CHECK(doc.Find("@schema")->AsString() == fc::MarkupsSchemaUrl);
    FC_CHECK(std::string(fc::MarkupsSchemaUrl).back() == '#');
    const fc::JsonValue& m = doc.Find("markups")->AsArray()[0];
    FC_CHECK(m.Find("type")->AsString() == "Curve");
    FC_CHECK(m.Find("coordinateSystem")->AsString() == "LPS" && m.Find("coordinateUnits")->AsString() == "mm");
    FC_CHECK(m.Find("display") && m.Find("display")->IsObject());
    const fc::CenterlineBranch& branch = tree.Branches[id];
    const std::vector<size_t> indices = fc::CurveControlPointIndices(branch);
    const fc::JsonValue& points = *m.Find("controlPoints");
    FC_CHECK(points.Size() == indices.size() && points.Size() >= 2);
    FC_CHECK(indices.front() == 0 && indices.back() == branch.Points.size() - 1);
    FC_CHECK(m.Find("lastUsedControlPointNumber")->IsInteger() && m.Find("lastUsedControlPointNumber")->AsNumber() == points.Size());
    // About one control point per radius along the branch.
    const double radius = branch.Radius.front();
    const double perRadius = branch.Length() / radius; // samples are 0.25 mm apart, so spacing rounds up
    FC_CHECK(double(points.Size() - 1) >= 0.75 * perRadius && double(points.Size() - 1) <= perRadius + 1);
    for (size_t k = 0; k < points.Size(); ++k)
    {
      const fc::JsonValue& p = points.AsArray()[k];
      FC_CHECK(p.Find("id")->AsString() == std::to_string(k + 1));
      FC_CHECK(p.Find("label")->IsString() && p.Find("positionStatus")->AsString() == "defined");
      for (const char* key : { "selected", "locked", "visibility" }) { FC_CHECK(p.Find(key) && p.Find(key)->IsBool()); }
      FC_CHECK(p.Find("orientation")->Size() == 9);
      const fc::JsonValue& x = *p.Find("position");
      const Eigen::Vector3d position(x.AsArray()[0].AsNumber(), x.AsArray()[1].AsNumber(), x.AsArray()[2].AsNumber());
      FC_CHECK((position - branch.Points[indices[k]]).norm() == 0.0); // written in file (LPS) coordinates, exactly
    }
    const fc::JsonValue& measurements = *m.Find("measurements");
    FC_CHECK(measurements.Size() == 2);
    const fc::JsonValue& length = measurements.AsArray()[0];
    FC_CHECK(length.Find("name")->AsString() == "length" && length.Find("enabled")->AsBool());
    FC_CHECK(length.Find("units")->AsString() == "mm");
    FC_CHECK_NEAR(length.Find("value")->AsNumber(), branch.Length(), 1e-12);
    const fc::JsonValue& radii = measurements.AsArray()[1];
    FC_CHECK(radii.Find("name")->AsString() == "Radius" && radii.Find("units")->AsString() == "mm");
    FC_CHECK(radii.Find("controlPointValues")->Size() == points.Size());
    FC_CHECK(radii.Find("controlPointValues")->AsArray()[0].AsNumber() == branch.Radius[0]);
  }
  // A one-point branch gives one control point; a branch without radius no Radius measurement.
  {
    fc::CenterlineBranch branch = tree.Branches[0];
    branch.Radius.clear();
    branch.EquivalentRadius.clear();
    const fc::JsonValue doc = fc::BuildBranchCurveMarkups(branch, "bare");
    FC_CHECK(fctest::CheckMarkupsSchema(doc).empty());
    FC_CHECK(doc.Find("markups")->AsArray()[0].Find("measurements")->Size() == 1);
    branch.Points.resize(1);
    FC_CHECK(fc::CurveControlPointIndices(branch).size() == 1);
  }

  // Endpoints: inlet unselected, outlets selected; reads back exactly.
  const std::string endpoints = folder + "/endpoints.mrk.json";
  fc::WriteEndpointMarkups(tree, endpoints);
  {
    const fc::JsonValue doc = fc::ReadJsonFile(endpoints);
    FC_CHECK(fctest::CheckMarkupsSchema(doc).empty());
    FC_CHECK(doc.Find("markups")->AsArray()[0].Find("type")->AsString() == "Fiducial");
    const std::vector<fc::MarkupsControlPoint> back = fc::ReadPointListMarkups(endpoints);
    FC_CHECK(back.size() == 3);
    for (size_t k = 0; k < back.size(); ++k)
    {
      FC_CHECK(back[k].Position == tree.Boundaries[k].Center); // exact: shortest round-trip numbers
      FC_CHECK(back[k].Label == tree.Boundaries[k].Name);
      FC_CHECK(back[k].Selected == (k != 0));
    }
  }
  // Reader: RAS negates x and y, um scales, undefined points are skipped,
  // selected defaults to true.
  {
    const std::string ras = folder + "/ras.mrk.json";
    WriteText(ras, PointList(", \"coordinateSystem\": \"RAS\", \"coordinateUnits\": \"mm\"",
      "{\"label\": \"a\", \"position\": [1.5, -2.0, 3.0], \"selected\": false},"
      "{\"label\": \"b\", \"position\": [4, 5, 6]},"
      "{\"label\": \"c\", \"position\": \"\", \"positionStatus\": \"undefined\"},"
      "{\"label\": \"d\", \"position\": [7, 8, 9], \"positionStatus\": \"preview\"}"));
    const std::vector<fc::MarkupsControlPoint> p = fc::ReadPointListMarkups(ras);
    FC_CHECK(p.size() == 2);
    FC_CHECK(p[0].Position == Eigen::Vector3d(-1.5, 2.0, 3.0) && !p[0].Selected && p[0].Label == "a");
    FC_CHECK(p[1].Position == Eigen::Vector3d(-4, -5, 6) && p[1].Selected);
    const std::string lps = folder + "/lps-um.mrk.json";
    WriteText(lps, PointList(", \"coordinateUnits\": [\"um\", \"UCUM\", \"micrometer\"]", "{\"position\": [1000, -2000, 500]}"));
    const std::vector<fc::MarkupsControlPoint> q = fc::ReadPointListMarkups(lps);
    FC_CHECK(q.size() == 1 && (q[0].Position - Eigen::Vector3d(1, -2, 0.5)).norm() < 1e-12);
    // Slicer writes NaN and Infinity where a value is undefined (a measurement
    // without a value, an unplaced point): such a file loads, and its points
    // are the defined ones.
    const std::string slicer = folder + "/slicer-nan.mrk.json";
    WriteText(slicer, "{\"markups\": [{\"type\": \"Fiducial\", \"coordinateSystem\": \"LPS\", \"controlPoints\": ["
      "{\"position\": [1, 2, 3], \"orientation\": [NaN, 0, 0, 0, 1, 0, 0, 0, 1]},"
      "{\"position\": [NaN, NaN, NaN], \"positionStatus\": \"undefined\"}],"
      "\"measurements\": [{\"name\": \"length\", \"value\": NaN}, {\"name\": \"x\", \"value\": -Infinity},"
      "{\"name\": \"y\", \"value\": Infinity}]}]}");
    const std::vector<fc::MarkupsControlPoint> n = fc::ReadPointListMarkups(slicer);
    FC_CHECK(n.size() == 1 && n[0].Position == Eigen::Vector3d(1, 2, 3));
  }
  // Reader errors name the file and the member.
  {
    const char* bad[][2] = {
      { "{\"markups\": 3}", "markups" },
      { "[1, 2]", "not a JSON object" },
      { "{\"markups\": [{\"type\": \"Curve\", \"controlPoints\": []}]}", "Curve" },
      { "{\"markups\": [{\"controlPoints\": []}]}", "type" },
      { "{\"markups\": [{\"type\": \"Fiducial\", \"coordinateSystem\": \"XYZ\"}]}", "coordinateSystem" },
      { "{\"markups\": [{\"type\": \"Fiducial\", \"coordinateUnits\": \"cm\"}]}", "coordinateUnits" },
      { "{\"markups\": [{\"type\": \"Fiducial\", \"controlPoints\": [{\"position\": [1, 2]}]}]}", "position" },
      { "{\"markups\": [{\"type\": \"Fiducial\", \"controlPoints\": [{\"position\": [1, 2, \"3\"]}]}]}", "position" },
      { "{\"markups\": [{\"type\": \"Fiducial\", \"controlPoints\": [{\"position\": [1, NaN, 3]}]}]}", "finite" },
      { "{\"markups\": [{\"type\": \"Fiducial\", \"controlPoints\": [{\"position\": [1, -Infinity, 3]}]}]}", "finite" },
      { "{\"markups\": [{\"type\": \"Fiducial\", \"controlPoints\": [{\"position\": [1, Nan, 3]}]}]}", "NaN" },
      { "{\"markups\": [{\"type\": \"Fiducial\", \"controlPoints\": [{\"position\": [1, 2, 3], \"selected\": 1}]}]}", "selected" },
      { "{\"markups\": [{\"type\": \"Fiducial\", \"controlPoints\": {}}]}", "controlPoints" },
      { "{\"markups\": [{\"type\": \"Fiducial\", \"controlPoints\": [{\"position\": [1, 2, 3], \"positionStatus\": \"maybe\"}]}]}", "positionStatus" },
      { "{\"markups\": [{\"type\": \"Fiducial\"}], \"markups\": []}", "duplicate" },
      { "{\"markups\": [{\"type\": \"Fiducial\",}]}", "test" },
    };
    const std::string path = folder + "/bad.mrk.json";
    for (const auto& item : bad)
    {
      WriteText(path, item[0]);
      bool thrown = false;
      try
      {
        fc::ReadPointListMarkups(path);
      }
      catch (const fc::InputError& error)
      {
        thrown = true;
        const std::string message = error.what();
        if (message.find(path) == std::string::npos || (std::string(item[1]) != "test" && message.find(item[1]) == std::string::npos))
        {
          std::fprintf(stderr, "unexpected message for %s: %s\n", item[0], message.c_str());
          return EXIT_FAILURE;
        }
      }
      if (!thrown)
      {
        std::fprintf(stderr, "accepted: %s\n", item[0]);
        return EXIT_FAILURE;
      }
    }
    FC_CHECK_THROWS(fc::ReadPointListMarkups(folder + "/absent.mrk.json"), fc::InputError);
  }
  std::printf("curves and endpoints in %s pass the schema checks\n", folder.c_str());
  // .fcsv, as Slicer writes a CLI module's point list: LPS as written, RAS
  // negated to LPS, the sel column read, a malformed row named by its line.
  {
    const std::string lps = fctest::OutputFile("points-lps.fcsv");
    std::ofstream(lps) << "# Markups fiducial file version = 5.2\n# CoordinateSystem = LPS\n"
                          "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\n"
                          "vtkMRMLMarkupsFiducialNode_0,1.5,-2,3,0,0,0,1,1,0,0,inlet,,\n"
                          "vtkMRMLMarkupsFiducialNode_1,4,5,6,0,0,0,1,1,1,0,\"out, 1\",,\n";
    const std::vector<fc::MarkupsControlPoint> points = fc::ReadPointListMarkups(lps);
    FC_CHECK(points.size() == 2);
    FC_CHECK(points[0].Position.isApprox(Eigen::Vector3d(1.5, -2, 3)));
    FC_CHECK(!points[0].Selected && points[1].Selected);
    FC_CHECK(points[1].Label == "out, 1");
    const std::string ras = fctest::OutputFile("points-ras.fcsv");
    std::ofstream(ras) << "# Markups fiducial file version = 4.11\n# CoordinateSystem = 0\n"
                          "vtkMRMLMarkupsFiducialNode_0,1.5,-2,3,0,0,0,1,1,1,0,F-1,,\n";
    FC_CHECK(fc::ReadPointListMarkups(ras).front().Position.isApprox(Eigen::Vector3d(-1.5, 2, 3)));
    const std::string bad = fctest::OutputFile("points-bad.fcsv");
    std::ofstream(bad) << "# CoordinateSystem = LPS\nvtkMRMLMarkupsFiducialNode_0,1.5,oops,3\n";
    FC_CHECK(fctest::Contains(fctest::ErrorMessage<fc::InputError>([&] { fc::ReadPointListMarkups(bad); }), "line 2"));
  }
  return EXIT_SUCCESS;
}
