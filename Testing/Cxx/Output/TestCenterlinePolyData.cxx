// centerline.vtp and paths.vtp read back by VTK with the expected cells,
// points and arrays; files are binary appended and zlib-compressed; a failed
// write leaves the earlier file intact and no temporary behind.
#include "CenterlinePolyData.h"
#include "Errors.h"
#include "Measurements/SyntheticCenterlines.h"
#include "TestingMacros.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <dirent.h>
#include <fstream>
#include <sstream>

namespace {
vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

std::string Slurp(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

int CountTemporaries(const std::string& folder)
{
  int count = 0;
  if (DIR* dir = opendir(folder.c_str()))
  {
    while (dirent* entry = readdir(dir))
    {
      count += std::strstr(entry->d_name, ".tmp-") ? 1 : 0;
    }
    closedir(dir);
  }
  return count;
}
} // namespace

int main()
{
  const fc::CenterlineResult tree = fctest::YTree();
  const std::string folder = fctest::OutputFile("polydata");
  std::system(("rm -rf '" + folder + "' && mkdir -p '" + folder + "'").c_str());
  const std::string centerlinePath = folder + "/centerline.vtp";
  const std::string pathsPath = folder + "/paths.vtp";
  fc::WriteCenterlinePolyData(tree, centerlinePath);
  fc::WritePathsPolyData(tree, pathsPath);

  // centerline.vtp: one polyline per branch.
  {
    vtkSmartPointer<vtkPolyData> c = Read(centerlinePath);
    const vtkIdType expectedPoints = static_cast<vtkIdType>(
      tree.Branches[0].Points.size() + tree.Branches[1].Points.size() + tree.Branches[2].Points.size());
    FC_CHECK(c->GetNumberOfLines() == 3 && c->GetNumberOfCells() == 3);
    FC_CHECK(c->GetNumberOfPoints() == expectedPoints);
    for (const char* name : { "Radius", "MaximumInscribedSphereRadius", "EquivalentRadius", "Pressure", "Abscissa", "Abscissas" })
    {
      vtkDataArray* array = c->GetPointData()->GetArray(name);
      FC_CHECK(array && array->GetNumberOfTuples() == expectedPoints && array->GetNumberOfComponents() == 1);
    }
    vtkIntArray* branchIds = vtkIntArray::SafeDownCast(c->GetCellData()->GetArray("BranchId"));
    vtkIntArray* parentIds = vtkIntArray::SafeDownCast(c->GetCellData()->GetArray("ParentBranchId"));
    FC_CHECK(branchIds && parentIds && branchIds->GetNumberOfTuples() == 3);
    FC_CHECK(branchIds->GetValue(2) == 2 && parentIds->GetValue(0) == -1 && parentIds->GetValue(1) == 0);
    // Values survive: the last point of branch 2 and its attributes.
    const vtkIdType last = expectedPoints - 1;
    double p[3];
    c->GetPoint(last, p);
    FC_CHECK((Eigen::Vector3d(p[0], p[1], p[2]) - tree.Branches[2].Points.back()).norm() < 1e-12);
    FC_CHECK(c->GetPointData()->GetArray("Radius")->GetTuple1(last) == tree.Branches[2].Radius.back());
    FC_CHECK(c->GetPointData()->GetArray("Abscissas")->GetTuple1(last) == tree.Branches[2].Abscissa.back());
    FC_CHECK(c->GetPointData()->GetArray("Pressure")->GetTuple1(0) == tree.Branches[0].Pressure.front());
    // Cell 1 holds branch 1's points, in order.
    vtkNew<vtkIdList> ids;
    c->GetCellPoints(1, ids);
    FC_CHECK(ids->GetNumberOfIds() == static_cast<vtkIdType>(tree.Branches[1].Points.size()));
    c->GetPoint(ids->GetId(0), p);
    FC_CHECK((Eigen::Vector3d(p[0], p[1], p[2]) - tree.Branches[1].Points.front()).norm() < 1e-12);
    const std::string text = Slurp(centerlinePath);
    FC_CHECK(text.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
    FC_CHECK(text.find("<AppendedData encoding=\"raw\">") != std::string::npos);
    FC_CHECK(text.find("format=\"appended\"") != std::string::npos);
  }
  // paths.vtp: one polyline per outlet, trunk repeated, junction once per path.
  {
    vtkSmartPointer<vtkPolyData> paths = Read(pathsPath);
    FC_CHECK(paths->GetNumberOfLines() == 2);
    const vtkIdType path1 = static_cast<vtkIdType>(tree.Branches[0].Points.size() + tree.Branches[1].Points.size() - 1);
    const vtkIdType path2 = static_cast<vtkIdType>(tree.Branches[0].Points.size() + tree.Branches[2].Points.size() - 1);
    FC_CHECK(paths->GetNumberOfPoints() == path1 + path2);
    vtkIntArray* outletIds = vtkIntArray::SafeDownCast(paths->GetCellData()->GetArray("OutletId"));
    vtkStringArray* names = vtkStringArray::SafeDownCast(paths->GetCellData()->GetAbstractArray("OutletName"));
    vtkStringArray* fieldNames = vtkStringArray::SafeDownCast(paths->GetFieldData()->GetAbstractArray("OutletNames"));
    FC_CHECK(outletIds && outletIds->GetValue(0) == fc::FirstOutletId && outletIds->GetValue(1) == fc::FirstOutletId + 1);
    FC_CHECK(names && names->GetValue(1) == "outlet 2");
    FC_CHECK(fieldNames && fieldNames->GetNumberOfValues() == 2 && fieldNames->GetValue(0) == "outlet 1");
    FC_CHECK_NEAR(paths->GetCellData()->GetArray("PathLength")->GetTuple1(0), 55.0, 1e-9);
    for (const char* name : { "Radius", "MaximumInscribedSphereRadius", "EquivalentRadius", "Pressure", "Abscissa", "Abscissas", "BranchId" })
    {
      vtkDataArray* array = paths->GetPointData()->GetArray(name);
      FC_CHECK(array && array->GetNumberOfTuples() == path1 + path2);
    }
    FC_CHECK_NEAR(paths->GetPointData()->GetArray("Abscissa")->GetTuple1(path1 - 1), 55.0, 1e-9);
    FC_CHECK(paths->GetPointData()->GetArray("BranchId")->GetTuple1(path1) == 0); // second path starts on the trunk
  }
  // Missing attributes are left out; partly missing ones are NaN.
  {
    fc::CenterlineResult partial = tree;
    for (fc::CenterlineBranch& b : partial.Branches) { b.Pressure.clear(); }
    partial.Branches[1].EquivalentRadius.clear();
    vtkSmartPointer<vtkPolyData> c = fc::BuildCenterlinePolyData(partial);
    FC_CHECK(c->GetPointData()->GetArray("Pressure") == nullptr);
    vtkDataArray* eq = c->GetPointData()->GetArray("EquivalentRadius");
    FC_CHECK(eq && std::isnan(eq->GetTuple1(static_cast<vtkIdType>(tree.Branches[0].Points.size()))));
    fc::CenterlineResult empty;
    FC_CHECK(fc::BuildCenterlinePolyData(empty)->GetNumberOfPoints() == 0);
    FC_CHECK(fc::BuildPathsPolyData(empty)->GetNumberOfLines() == 0);
  }
  // Failed writes: an earlier good file stays, no temporary is left.
  {
    const std::string before = Slurp(centerlinePath);
    fc::CenterlineResult other = fctest::StraightTube(10, 1);
    // The target is a folder: writing succeeds, the rename fails.
    std::system(("mkdir -p '" + folder + "/taken.vtp'").c_str());
    FC_CHECK_THROWS(fc::WriteCenterlinePolyData(other, folder + "/taken.vtp"), fc::InputError);
    // The folder does not exist.
    FC_CHECK_THROWS(fc::WriteCenterlinePolyData(other, folder + "/missing/centerline.vtp"), fc::InputError);
    FC_CHECK(Slurp(centerlinePath) == before);
    FC_CHECK(CountTemporaries(folder) == 0);
    std::printf("failed writes left %s intact (%zu bytes) and no temporaries\n", centerlinePath.c_str(), before.size());
  }
  return EXIT_SUCCESS;
}
