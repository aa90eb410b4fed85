// flowcenterline path's export: a two-branch tree written as extract writes it,
// read back from the folder, resampled, and written in the four formats.
// The JSON is validated against Resources/Schema/path-v1.json; the frame is
// orthonormal and rotation-minimising; the vtp has VMTK's array names.
#include "CenterlineMeasurements.h"
#include "CenterlineOutputs.h"
#include "CenterlineReader.h"
#include "Errors.h"
#include "Markups.h"
#include "PathExport.h"
#include "Output/JsonSchemaCheck.h"
#include "Measurements/SyntheticCenterlines.h"
#include "TestingMacros.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>
#include <sstream>

int main()
{
  // Trunk along +z, then a helix-like daughter: a curve with torsion.
  fc::CenterlineResult tree = fctest::YTree(30.0, 2.0, 0.25);
  {
    fc::CenterlineBranch& daughter = tree.Branches[2];
    const Eigen::Vector3d junction = tree.Branches[0].Points.back();
    daughter.Points = fctest::Helix(5.0, 2.0, 1.0, 0.25);
    const Eigen::Vector3d first = daughter.Points.front();
    for (Eigen::Vector3d& p : daughter.Points) { p += junction - first; }
    fctest::FillAttributes(daughter, 1.6, tree.Branches[0].Abscissa.back());
  }
  const std::string folder = fctest::OutputFile("path-export");
  fc::WriteCenterlineOutputs(tree, fc::ComputeCenterlineMeasurements(tree), folder);

  // Round trip through the files extract writes.
  const fc::CenterlineResult read = fc::ReadCenterlineFolder(folder);
  FC_CHECK(read.Branches.size() == tree.Branches.size());
  FC_CHECK(read.Boundaries.size() == tree.Boundaries.size());
  for (size_t b = 0; b < tree.Branches.size(); ++b)
  {
    FC_CHECK(read.Branches[b].ParentId == tree.Branches[b].ParentId);
    FC_CHECK(read.Branches[b].EndBoundaryId == tree.Branches[b].EndBoundaryId);
    FC_CHECK(read.Branches[b].Points.size() == tree.Branches[b].Points.size());
    FC_CHECK((read.Branches[b].Points.back() - tree.Branches[b].Points.back()).norm() < 1e-9);
    FC_CHECK(read.Branches[b].Radius.size() == tree.Branches[b].Radius.size());
  }
  FC_CHECK_THROWS(fc::ReadCenterlineFolder(folder + "/missing"), fc::InputError);

  // Outlet lookup by id and by name.
  const int outlet = fc::FindOutlet(read, "outlet 2");
  FC_CHECK(outlet == fc::FirstOutletId + 1);
  FC_CHECK(fc::FindOutlet(read, std::to_string(fc::FirstOutletId)) == fc::FirstOutletId);
  FC_CHECK_THROWS(fc::FindOutlet(read, "outlet 9"), fc::InputError);
  FC_CHECK_THROWS(fc::ParsePathFormat("xml"), fc::InputError);
  FC_CHECK_THROWS(fc::BuildPlanningPath(read, outlet, 0.0), fc::InputError);

  const double step = 0.5;
  const fc::PlanningPath path = fc::BuildPlanningPath(read, outlet, step);
  const fc::PathProfile profile = fc::BuildPathProfile(read, outlet);
  std::printf("path to %s: %zu samples over %.2f mm (profile %.2f mm)\n", path.OutletName.c_str(), path.Samples.size(),
    path.Samples.back().Abscissa, profile.Length());
  FC_CHECK(path.Samples.size() == static_cast<size_t>(std::ceil(profile.Length() / step - 1e-9)) + 1);
  double worstTwist = 0;
  for (size_t i = 0; i < path.Samples.size(); ++i)
  {
    const fc::PathSample& s = path.Samples[i];
    FC_CHECK_NEAR(s.Tangent.norm(), 1.0, 1e-9);
    FC_CHECK_NEAR(s.Normal.norm(), 1.0, 1e-9);
    FC_CHECK(std::fabs(s.Tangent.dot(s.Normal)) < 1e-9);
    FC_CHECK((s.Binormal - s.Tangent.cross(s.Normal)).norm() < 1e-9);
    FC_CHECK_NEAR(path.FrenetNormal[i].norm(), 1.0, 1e-9);
    FC_CHECK(std::isfinite(s.Radius) && s.Radius > 0);
    if (i > 0)
    {
      FC_CHECK_NEAR(s.Abscissa - path.Samples[i - 1].Abscissa, step, step * 1.0001);
      // Rotation-minimising: the normal turns about the tangent by (almost)
      // nothing between samples (away from the kink at the junction, where
      // the frame's minimal rotation is not about the tangent).
      const fc::PathSample& previous = path.Samples[i - 1];
      if (s.Tangent.dot(previous.Tangent) > std::cos(0.2))
      {
        const Eigen::Vector3d dn = s.Normal - previous.Normal;
        worstTwist = std::max(worstTwist, std::fabs(dn.dot((s.Binormal + previous.Binormal).normalized())));
      }
    }
  }
  // The Frenet normal of the helix turns about the tangent by torsion x step.
  const double frenetTwist = 2.0 / (5.0 * 5.0 + 2.0 * 2.0) * step;
  std::printf("worst twist of the normal about the tangent per step: %.2e (Frenet frame: %.2e)\n", worstTwist, frenetTwist);
  FC_CHECK(worstTwist < 0.2 * frenetTwist);

  // JSON against the schema in the repository.
  const fc::JsonValue schema = fc::ReadJsonFile(FLOWCENTERLINE_SOURCE_DIR "/Resources/Schema/path-v1.json");
  fctest::JsonSchemaCheck check(schema);
  const std::string jsonFile = folder + "/path.json";
  fc::WritePlanningPath(path, fc::PathFormat::Json, jsonFile);
  const fc::JsonValue document = fc::ReadJsonFile(jsonFile);
  for (const std::string& error : check.Validate(document))
  {
    std::fprintf(stderr, "schema: %s\n", error.c_str());
  }
  FC_CHECK(check.Validate(document).empty());
  FC_CHECK(document.Find("points")->Size() == path.Samples.size());
  // The checker does reject what the schema forbids.
  fc::JsonValue broken = document;
  broken.Set("step_mm", -1.0);
  broken.Set("extra", 1);
  FC_CHECK(check.Validate(broken).size() == 2);

  // CSV: a header and one row per sample.
  fc::WritePlanningPath(path, fc::PathFormat::Csv, folder + "/path.csv");
  std::ifstream csv(folder + "/path.csv");
  std::string line;
  size_t rows = 0;
  std::getline(csv, line);
  FC_CHECK(line.rfind("arc_length_mm,x_mm,y_mm,z_mm,tangent_x", 0) == 0);
  while (std::getline(csv, line)) { ++rows; }
  FC_CHECK(rows == path.Samples.size());

  // VTP with VMTK's names.
  fc::WritePlanningPath(path, fc::PathFormat::PolyData, folder + "/path.vtp");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((folder + "/path.vtp").c_str());
  reader->Update();
  FC_CHECK(reader->GetOutput()->GetNumberOfPoints() == static_cast<vtkIdType>(path.Samples.size()));
  FC_CHECK(reader->GetOutput()->GetNumberOfLines() == 1);
  for (const char* name : { "MaximumInscribedSphereRadius", "Abscissas", "ParallelTransportNormals", "FrenetTangent",
         "FrenetNormal", "FrenetBinormal", "Curvature", "Torsion" })
  {
    vtkDataArray* array = reader->GetOutput()->GetPointData()->GetArray(name);
    FC_CHECK(array != nullptr);
    FC_CHECK(array->GetNumberOfTuples() == static_cast<vtkIdType>(path.Samples.size()));
  }
  FC_CHECK(reader->GetOutput()->GetPointData()->GetArray("ParallelTransportNormals")->GetNumberOfComponents() == 3);

  // Slicer curve.
  fc::WritePlanningPath(path, fc::PathFormat::Markups, folder + "/path.mrk.json");
  const fc::JsonValue markups = fc::ReadJsonFile(folder + "/path.mrk.json");
  const fc::JsonValue& curve = markups.Find("markups")->AsArray().at(0);
  FC_CHECK(curve.Find("type")->AsString() == "Curve");
  FC_CHECK(curve.Find("controlPoints")->Size() >= 2);
  return EXIT_SUCCESS;
}
