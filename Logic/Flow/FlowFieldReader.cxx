#include "FlowFieldReader.h"
#include "Errors.h"

#include <Eigen/Geometry>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <map>

namespace fc {

namespace {
constexpr const char* BoundaryIdArray = "BoundaryId";

vtkSmartPointer<vtkDoubleArray> DoubleArray(const char* name, int components, size_t tuples)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
  return array;
}

// The field array `name` with `components` components and `count` tuples, or null.
vtkDataArray* FieldArray(vtkFieldData* fieldData, const char* name, int components, vtkIdType count)
{
  vtkDataArray* array = fieldData ? vtkDataArray::SafeDownCast(fieldData->GetAbstractArray(name)) : nullptr;
  return array && array->GetNumberOfComponents() == components && array->GetNumberOfTuples() == count ? array : nullptr;
}

Eigen::Vector3d Tuple3(vtkDataArray* array, vtkIdType i)
{
  double v[3];
  array->GetTuple(i, v);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

bool BoundariesFromFieldData(vtkFieldData* fieldData, BoundaryList& boundaries)
{
  vtkDataArray* ids = fieldData ? vtkDataArray::SafeDownCast(fieldData->GetAbstractArray("BoundaryIds")) : nullptr;
  if (!ids || ids->GetNumberOfComponents() != 1)
  {
    return false;
  }
  const vtkIdType n = ids->GetNumberOfTuples();
  vtkDataArray* centers = FieldArray(fieldData, "BoundaryCenters", 3, n);
  vtkDataArray* normals = FieldArray(fieldData, "BoundaryNormals", 3, n);
  vtkDataArray* requested = FieldArray(fieldData, "BoundaryRequestedPoints", 3, n);
  vtkDataArray* areas = FieldArray(fieldData, "BoundaryAreas", 1, n);
  vtkDataArray* radii = FieldArray(fieldData, "BoundaryRadii", 1, n);
  auto* names = vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("BoundaryNames"));
  if (!centers || !normals || !requested || !areas || !radii)
  {
    return false;
  }
  boundaries.clear();
  for (vtkIdType i = 0; i < n; ++i)
  {
    Boundary b;
    b.Id = static_cast<int>(ids->GetComponent(i, 0));
    b.Name = names && i < names->GetNumberOfValues() ? names->GetValue(i)
                                                      : (i == 0 ? std::string("inlet") : "outlet " + std::to_string(i));
    b.Center = Tuple3(centers, i);
    b.Normal = Tuple3(normals, i);
    b.RequestedPoint = Tuple3(requested, i);
    b.Area = areas->GetComponent(i, 0);
    b.Radius = radii->GetComponent(i, 0);
    boundaries.push_back(b);
  }
  return true;
}

// Boundaries measured from the cap faces, for grids without the field data.
BoundaryList BoundariesFromCaps(const TetMesh& mesh)
{
  struct Sums {
    Eigen::Vector3d WeightedCenter = Eigen::Vector3d::Zero();
    Eigen::Vector3d AreaVector = Eigen::Vector3d::Zero();
    double Area = 0;
  };
  std::map<int, Sums> caps;
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    const int id = mesh.FaceBoundaryIds[f];
    if (id < InletId)
    {
      continue;
    }
    const Eigen::Vector3d& a = mesh.Points[mesh.Faces[f][0]];
    const Eigen::Vector3d& b = mesh.Points[mesh.Faces[f][1]];
    const Eigen::Vector3d& c = mesh.Points[mesh.Faces[f][2]];
    const Eigen::Vector3d areaVector = 0.5 * (b - a).cross(c - a);
    Sums& sums = caps[id];
    sums.Area += areaVector.norm();
    sums.AreaVector += areaVector;
    sums.WeightedCenter += areaVector.norm() * (a + b + c) / 3.0;
  }
  BoundaryList boundaries;
  for (const auto& [id, sums] : caps)
  {
    Boundary b;
    b.Id = id;
    b.Name = id == InletId ? std::string("inlet") : "outlet " + std::to_string(id - InletId);
    b.Area = sums.Area;
    b.Radius = std::sqrt(sums.Area / M_PI);
    b.Center = sums.Area > 0 ? Eigen::Vector3d(sums.WeightedCenter / sums.Area) : Eigen::Vector3d::Zero();
    b.Normal = sums.AreaVector.norm() > 0 ? Eigen::Vector3d(sums.AreaVector.normalized()) : Eigen::Vector3d::UnitZ();
    b.RequestedPoint = b.Center;
    boundaries.push_back(b);
  }
  return boundaries;
}
} // namespace

void AddBoundaryFieldData(vtkFieldData* fieldData, const BoundaryList& boundaries)
{
  vtkNew<vtkIntArray> ids;
  ids->SetName("BoundaryIds");
  vtkNew<vtkStringArray> names;
  names->SetName("BoundaryNames");
  auto centers = DoubleArray("BoundaryCenters", 3, boundaries.size());
  auto normals = DoubleArray("BoundaryNormals", 3, boundaries.size());
  auto requested = DoubleArray("BoundaryRequestedPoints", 3, boundaries.size());
  auto areas = DoubleArray("BoundaryAreas", 1, boundaries.size());
  auto radii = DoubleArray("BoundaryRadii", 1, boundaries.size());
  for (size_t i = 0; i < boundaries.size(); ++i)
  {
    const Boundary& b = boundaries[i];
    const vtkIdType t = static_cast<vtkIdType>(i);
    ids->InsertNextValue(b.Id);
    names->InsertNextValue(b.Name);
    centers->SetTuple(t, b.Center.data());
    normals->SetTuple(t, b.Normal.data());
    requested->SetTuple(t, b.RequestedPoint.data());
    areas->SetValue(t, b.Area);
    radii->SetValue(t, b.Radius);
  }
  for (vtkAbstractArray* array : std::initializer_list<vtkAbstractArray*>{ ids, names, centers, normals, requested, areas, radii })
  {
    fieldData->AddArray(array);
  }
}

TetMesh TetMeshFromFlowFieldGrid(vtkUnstructuredGrid* grid, const std::string& what)
{
  if (!grid || !grid->GetPoints() || grid->GetNumberOfPoints() == 0)
  {
    throw InputError(what + ": the grid has no points");
  }
  vtkDataArray* boundaryIds = grid->GetCellData()->GetArray(BoundaryIdArray);
  if (!boundaryIds || boundaryIds->GetNumberOfComponents() != 1)
  {
    throw InputError(what + ": the grid has no cell array " + std::string(BoundaryIdArray) +
      " (0 wall, 1 inlet, 2.. outlets on its boundary triangles), as the lumen mesher writes");
  }
  TetMesh mesh;
  mesh.Points.resize(static_cast<size_t>(grid->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    grid->GetPoint(i, mesh.Points[static_cast<size_t>(i)].data());
  }
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const int type = grid->GetCellType(c);
    if (type == VTK_TETRA)
    {
      grid->GetCellPoints(c, cellPoints);
      mesh.Tetrahedra.push_back({ static_cast<int>(cellPoints->GetId(0)), static_cast<int>(cellPoints->GetId(1)),
        static_cast<int>(cellPoints->GetId(2)), static_cast<int>(cellPoints->GetId(3)) });
    }
    else if (type == VTK_TRIANGLE)
    {
      const int id = static_cast<int>(boundaryIds->GetComponent(c, 0));
      if (id < WallId)
      {
        continue;
      }
      grid->GetCellPoints(c, cellPoints);
      mesh.Faces.push_back({ static_cast<int>(cellPoints->GetId(0)), static_cast<int>(cellPoints->GetId(1)),
        static_cast<int>(cellPoints->GetId(2)) });
      mesh.FaceBoundaryIds.push_back(id);
    }
  }
  if (mesh.Tetrahedra.empty())
  {
    throw InputError(what + ": the grid has no tetrahedra");
  }
  if (!BoundariesFromFieldData(grid->GetFieldData(), mesh.Boundaries))
  {
    mesh.Boundaries = BoundariesFromCaps(mesh);
  }
  const bool hasInlet = !mesh.Boundaries.empty() && mesh.Boundaries.front().Id == InletId;
  if (!hasInlet || mesh.Boundaries.size() < 2)
  {
    throw InputError(what + ": the grid has no inlet (BoundaryId 1) or no outlet (BoundaryId 2..) triangles");
  }
  return mesh;
}

std::vector<double> PressureFromFlowFieldGrid(vtkUnstructuredGrid* grid, const std::string& what)
{
  vtkDataArray* pressure = grid ? grid->GetPointData()->GetArray("pressure") : nullptr;
  if (!pressure || pressure->GetNumberOfComponents() != 1 || pressure->GetNumberOfTuples() != grid->GetNumberOfPoints())
  {
    throw InputError(what + ": the grid has no point array \"pressure\" with one value per point (solve the flow first)");
  }
  std::vector<double> values(static_cast<size_t>(pressure->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < pressure->GetNumberOfTuples(); ++i)
  {
    values[static_cast<size_t>(i)] = pressure->GetComponent(i, 0);
  }
  return values;
}

} // namespace fc
