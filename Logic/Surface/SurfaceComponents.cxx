#include "SurfaceComponents.h"

#include "Errors.h"
#include "SurfaceCheck.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>

namespace fc {

namespace {

// A piece this much smaller than the kept one (by area) is a speck to drop;
// a larger one may be the vessel itself.
constexpr double ComparableAreaRatio = 0.25;

int Root(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

Eigen::Vector3d PointOf(vtkPolyData* surface, vtkIdType id)
{
  Eigen::Vector3d p;
  surface->GetPoint(id, p.data());
  return p;
}

// Distance from p to the triangle abc.
double DistanceToTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  // Ericson's closest point on a triangle.
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denominator = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denominator) + ac * (vc * denominator))).norm();
}

std::string Size(const SurfaceComponent& component)
{
  char text[120];
  std::snprintf(text, sizeof text, "%s triangles, %.3g mm^2", FormatCount(component.Triangles).c_str(), component.Area);
  return text;
}

} // namespace

std::vector<int> LabelSurfaceComponents(vtkPolyData* surface, std::vector<SurfaceComponent>& components)
{
  components.clear();
  const vtkIdType cells = surface ? surface->GetNumberOfCells() : 0;
  std::vector<int> label(static_cast<size_t>(cells), -1);
  std::vector<int> parent(static_cast<size_t>(cells));
  std::iota(parent.begin(), parent.end(), 0);
  std::map<std::pair<vtkIdType, vtkIdType>, int> firstUse;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    surface->GetCellPoints(c, ids);
    if (surface->GetCellType(c) != VTK_TRIANGLE || ids->GetNumberOfIds() != 3)
    {
      continue;
    }
    label[c] = 0;
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 3);
      const auto inserted = firstUse.emplace(std::make_pair(std::min(a, b), std::max(a, b)), static_cast<int>(c));
      if (!inserted.second)
      {
        const int x = Root(parent, inserted.first->second), y = Root(parent, static_cast<int>(c));
        if (x != y)
        {
          parent[std::max(x, y)] = std::min(x, y);
        }
      }
    }
  }
  std::map<int, int> index;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    if (label[c] < 0)
    {
      continue;
    }
    const int root = Root(parent, static_cast<int>(c));
    auto found = index.find(root);
    if (found == index.end())
    {
      found = index.emplace(root, static_cast<int>(components.size())).first;
      components.emplace_back();
      surface->GetCellPoints(c, ids);
      components.back().Sample = PointOf(surface, ids->GetId(0));
    }
    label[c] = found->second;
    SurfaceComponent& component = components[found->second];
    surface->GetCellPoints(c, ids);
    const Eigen::Vector3d a = PointOf(surface, ids->GetId(0)), b = PointOf(surface, ids->GetId(1)), d = PointOf(surface, ids->GetId(2));
    component.Area += 0.5 * (b - a).cross(d - a).norm();
    ++component.Triangles;
  }
  return label;
}

KeptComponent KeepVesselComponent(vtkPolyData* surface, const std::vector<Eigen::Vector3d>& points, const std::string& what)
{
  KeptComponent result;
  result.Surface = surface;
  std::vector<SurfaceComponent> components;
  const std::vector<int> label = LabelSurfaceComponents(surface, components);
  if (components.size() < 2)
  {
    return result;
  }
  const int count = static_cast<int>(components.size());
  int largest = 0;
  for (int k = 1; k < count; ++k)
  {
    largest = components[k].Area > components[largest].Area ? k : largest;
  }

  int keep = largest;
  std::string why = "the largest";
  std::vector<int> pieceOfPoint;
  if (!points.empty())
  {
    // The piece each point is nearest to.
    std::vector<double> nearest(points.size(), std::numeric_limits<double>::infinity());
    pieceOfPoint.assign(points.size(), largest);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
    {
      if (label[c] < 0)
      {
        continue;
      }
      surface->GetCellPoints(c, ids);
      const Eigen::Vector3d a = PointOf(surface, ids->GetId(0)), b = PointOf(surface, ids->GetId(1)), d = PointOf(surface, ids->GetId(2));
      for (size_t k = 0; k < points.size(); ++k)
      {
        const double distance = DistanceToTriangle(points[k], a, b, d);
        if (distance < nearest[k])
        {
          nearest[k] = distance;
          pieceOfPoint[k] = label[c];
        }
      }
    }
    std::vector<int> votes(count, 0);
    for (int piece : pieceOfPoint)
    {
      ++votes[piece];
    }
    keep = pieceOfPoint.front();
    for (int k = 0; k < count; ++k)
    {
      keep = votes[k] > votes[keep] ? k : keep;
    }
    why = "the one the endpoints are on";
  }
  // A second piece of comparable size is another vessel, or the vessel broken
  // in two: not for us to drop.
  for (int k = 0; k < count; ++k)
  {
    if (k != keep && components[k].Area >= ComparableAreaRatio * components[keep].Area)
    {
      throw InputError(what + ": the surface has " + std::to_string(count) + " separate components, two of them large: " +
        Size(components[keep]) + " near " + FormatPoint(components[keep].Sample.data()) + ", and " + Size(components[k]) +
        " near " + FormatPoint(components[k].Sample.data()) + "; remove the one that is not the vessel");
    }
  }

  vtkNew<vtkCellArray> kept;
  vtkNew<vtkIdList> ids;
  std::vector<vtkIdType> keptCells;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    if (label[c] == keep)
    {
      surface->GetCellPoints(c, ids);
      kept->InsertNextCell(ids);
      keptCells.push_back(c);
    }
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(surface->GetPoints());
  output->SetPolys(kept);
  // Cell arrays (ModelFaceID) follow the kept cells; point arrays stay valid.
  vtkCellData* inCells = surface->GetCellData();
  output->GetCellData()->CopyAllocate(inCells, static_cast<vtkIdType>(keptCells.size()));
  for (size_t k = 0; k < keptCells.size(); ++k)
  {
    output->GetCellData()->CopyData(inCells, keptCells[k], static_cast<vtkIdType>(k));
  }
  output->GetPointData()->PassData(surface->GetPointData());
  result.Surface = output;

  vtkIdType droppedTriangles = 0, largestDropped = 0;
  double droppedArea = 0;
  for (int k = 0; k < count; ++k)
  {
    if (k != keep)
    {
      droppedTriangles += components[k].Triangles;
      droppedArea += components[k].Area;
      largestDropped = std::max(largestDropped, components[k].Triangles);
    }
  }
  char text[400];
  std::snprintf(text, sizeof text,
    "the surface has %d separate components; kept %s (%s), dropped %d other piece(s) of %s triangles and %.3g mm^2 in all (the largest %s triangles)",
    count, why.c_str(), Size(components[keep]).c_str(), count - 1, FormatCount(droppedTriangles).c_str(), droppedArea,
    FormatCount(largestDropped).c_str());
  result.Notes.push_back(text);
  return result;
}

} // namespace fc
