#include "CenterlineReader.h"
#include "Errors.h"
#include "Json.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>

namespace fc {

namespace {
Eigen::Vector3d ReadVector(const JsonValue* value, const std::string& source, const std::string& what)
{
  if (!value || !value->IsArray() || value->Size() != 3)
  {
    throw InputError(source + ": " + what + " is not an [x, y, z] array");
  }
  return Eigen::Vector3d(value->AsArray()[0].AsNumber(), value->AsArray()[1].AsNumber(), value->AsArray()[2].AsNumber());
}

double ReadNumber(const JsonValue& object, const char* key, double fallback)
{
  const JsonValue* value = object.Find(key);
  return value && value->IsNumber() ? value->AsNumber() : fallback;
}

BoundaryList ReadBoundaries(const std::string& treeJson)
{
  const JsonValue tree = ReadJsonFile(treeJson);
  const JsonValue* boundaries = tree.Find("boundaries");
  if (!boundaries || !boundaries->IsArray() || boundaries->Size() < 2)
  {
    throw InputError(treeJson + ": no \"boundaries\" array with an inlet and an outlet (is this a tree.json of "
                                "flowcenterline extract?)");
  }
  BoundaryList list;
  for (const JsonValue& b : boundaries->AsArray())
  {
    const JsonValue* id = b.Find("id");
    const JsonValue* name = b.Find("name");
    if (!id || !id->IsNumber() || !name || !name->IsString())
    {
      throw InputError(treeJson + ": a boundary lacks its \"id\" or \"name\"");
    }
    Boundary boundary;
    boundary.Id = static_cast<int>(id->AsNumber());
    boundary.Name = name->AsString();
    boundary.Center = ReadVector(b.Find("center"), treeJson, "boundary \"center\"");
    boundary.Normal = ReadVector(b.Find("normal"), treeJson, "boundary \"normal\"");
    boundary.Radius = ReadNumber(b, "radius_mm", 0.0);
    boundary.Area = ReadNumber(b, "area_mm2", M_PI * boundary.Radius * boundary.Radius);
    boundary.RequestedPoint = boundary.Center;
    list.push_back(boundary);
  }
  return list;
}

void ReadPointArray(vtkPolyData* polyData, const char* name, vtkIdList* ids, std::vector<double>& values)
{
  vtkDataArray* array = polyData->GetPointData()->GetArray(name);
  values.clear();
  if (!array)
  {
    return;
  }
  bool any = false;
  for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
  {
    values.push_back(array->GetComponent(ids->GetId(k), 0));
    any = any || std::isfinite(values.back());
  }
  if (!any)
  {
    values.clear(); // the writer fills a branch that lacks the attribute with NaN
  }
}
} // namespace

CenterlineResult ReadCenterlineResult(const std::string& centerlineVtp, const std::string& treeJson)
{
  std::error_code error;
  if (!std::filesystem::exists(std::filesystem::u8path(centerlineVtp), error))
  {
    throw InputError(centerlineVtp + ": no such file (run flowcenterline extract first)");
  }
  CenterlineResult result;
  result.Boundaries = ReadBoundaries(treeJson);

  vtkNew<vtkXMLPolyDataReader> reader;
  // Library code prints nothing: a reader error becomes the InputError below.
  vtkNew<vtkCallbackCommand> silence;
  silence->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  reader->AddObserver(vtkCommand::ErrorEvent, silence);
  reader->AddObserver(vtkCommand::WarningEvent, silence);
  reader->SetFileName(centerlineVtp.c_str());
  reader->Update();
  vtkPolyData* polyData = reader->GetOutput();
  vtkDataArray* branchIds = polyData ? polyData->GetCellData()->GetArray("BranchId") : nullptr;
  vtkDataArray* parentIds = polyData ? polyData->GetCellData()->GetArray("ParentBranchId") : nullptr;
  vtkDataArray* endIds = polyData ? polyData->GetCellData()->GetArray("EndBoundaryId") : nullptr;
  if (!polyData || polyData->GetNumberOfLines() == 0 || !branchIds || !parentIds)
  {
    throw InputError(centerlineVtp + ": not a centerline.vtp of flowcenterline extract (no lines with BranchId and "
                                     "ParentBranchId cell arrays)");
  }
  const vtkIdType numberOfCells = polyData->GetNumberOfCells();
  result.Branches.resize(numberOfCells);
  std::vector<bool> seen(numberOfCells, false);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    const int id = static_cast<int>(branchIds->GetComponent(c, 0));
    if (id < 0 || id >= numberOfCells || seen[id])
    {
      throw InputError(centerlineVtp + ": BranchId " + std::to_string(id) + " of line " + std::to_string(c) +
        " is out of range or repeated");
    }
    seen[id] = true;
    CenterlineBranch& branch = result.Branches[id];
    branch.Id = id;
    branch.ParentId = static_cast<int>(parentIds->GetComponent(c, 0));
    branch.EndBoundaryId = endIds ? static_cast<int>(endIds->GetComponent(c, 0)) : -1;
    polyData->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      polyData->GetPoint(ids->GetId(k), p);
      branch.Points.emplace_back(p[0], p[1], p[2]);
    }
    ReadPointArray(polyData, "Radius", ids, branch.Radius);
    ReadPointArray(polyData, "EquivalentRadius", ids, branch.EquivalentRadius);
    ReadPointArray(polyData, "Pressure", ids, branch.Pressure);
    ReadPointArray(polyData, "Abscissa", ids, branch.Abscissa);
  }
  for (CenterlineBranch& branch : result.Branches)
  {
    if (branch.ParentId >= numberOfCells || branch.ParentId == branch.Id)
    {
      throw InputError(centerlineVtp + ": branch " + std::to_string(branch.Id) + " has an invalid parent " +
        std::to_string(branch.ParentId));
    }
    if (branch.ParentId >= 0)
    {
      result.Branches[branch.ParentId].ChildIds.push_back(branch.Id);
    }
    int steps = 0;
    for (int id = branch.ParentId; id >= 0; id = result.Branches[id].ParentId)
    {
      if (++steps > numberOfCells)
      {
        throw InputError(centerlineVtp + ": the parents of branch " + std::to_string(branch.Id) + " form a loop");
      }
    }
  }
  return result;
}

CenterlineResult ReadCenterlineFolder(const std::string& folder)
{
  const std::string prefix = folder.empty() ? std::string() : folder + "/";
  return ReadCenterlineResult(prefix + "centerline.vtp", prefix + "tree.json");
}

} // namespace fc
