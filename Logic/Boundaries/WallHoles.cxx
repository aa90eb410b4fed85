#include "WallHoles.h"

#include "CapTriangulator.h"
#include "RimTrim.h"
#include "Errors.h"
#include "SurfaceCheck.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <vector>

namespace fc {

namespace {

Eigen::Vector3d Point(vtkPolyData* surface, vtkIdType id)
{
  Eigen::Vector3d p;
  surface->GetPoint(id, p.data());
  return p;
}

} // namespace

WallHoleFilling FillWallHoles(vtkPolyData* surface, const std::vector<Eigen::Vector3d>& endpoints)
{
  WallHoleFilling result;
  result.Surface = surface;
  if (!surface || surface->GetNumberOfPolys() == 0 || surface->GetNumberOfCells() != surface->GetNumberOfPolys())
  {
    return result;
  }
  const std::vector<std::vector<vtkIdType>> rims = FindOpenRims(surface);
  if (rims.empty())
  {
    return result;
  }
  // The triangle along each rim edge, by its directed edge.
  auto key = [](vtkIdType a, vtkIdType b) { return (static_cast<unsigned long long>(a) << 32) ^ static_cast<unsigned long long>(b); };
  std::unordered_map<unsigned long long, vtkIdType> rimEdgeTriangle;
  for (const auto& rim : rims)
  {
    for (size_t i = 0; i < rim.size(); ++i) rimEdgeTriangle[key(rim[i], rim[(i + 1) % rim.size()])] = -1;
  }
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      auto found = rimEdgeTriangle.find(key(pts[i], pts[(i + 1) % npts]));
      if (found != rimEdgeTriangle.end()) found->second = c;
    }
  }

  struct Patch {
    std::vector<vtkIdType> Rim;
    std::vector<Eigen::Vector3d> Loop; // the rim's points
    CapTriangulation Cap;
    vtkIdType Beside = -1;
  };
  std::vector<Patch> patches;
  for (const auto& rim : rims)
  {
    if (rim.size() < 3)
    {
      continue;
    }
    std::vector<Eigen::Vector3d> loop;
    for (vtkIdType id : rim) loop.push_back(Point(surface, id));
    const RimPlane shape = FitRimPlane(loop);
    if (!(shape.Radius > 0))
    {
      continue;
    }
    bool claimed = false;
    for (const Eigen::Vector3d& point : endpoints)
    {
      claimed = claimed || (point - shape.Center).norm() <= 1.5 * shape.Radius;
    }
    if (claimed)
    {
      continue;
    }
    double alignment = 0, length = 0;
    vtkIdType beside = -1;
    for (size_t i = 0; i < rim.size(); ++i)
    {
      const vtkIdType t = rimEdgeTriangle[key(rim[i], rim[(i + 1) % rim.size()])];
      if (t < 0) continue;
      surface->GetCellPoints(t, npts, pts);
      if (npts != 3) continue;
      const Eigen::Vector3d a = Point(surface, pts[0]), b = Point(surface, pts[1]), c = Point(surface, pts[2]);
      const Eigen::Vector3d n = (b - a).cross(c - a);
      if (!(n.norm() > 0)) continue;
      const double edge = (loop[(i + 1) % loop.size()] - loop[i]).norm();
      alignment += edge * std::fabs(n.normalized().dot(shape.Normal));
      length += edge;
      beside = t;
    }
    if (!(length > 0) || alignment / length <= HoleAlignment)
    {
      continue;
    }
    Patch patch;
    patch.Rim = rim;
    patch.Cap = TriangulateCap(loop);
    patch.Loop = std::move(loop);
    patch.Beside = beside;
    if (!patch.Cap.Valid)
    {
      continue; // left open: the run then names the rim
    }
    if (shape.Radius > result.LargestRadius)
    {
      result.LargestRadius = shape.Radius;
      result.LargestCenter = shape.Center;
    }
    patches.push_back(std::move(patch));
  }
  if (patches.empty())
  {
    return result;
  }

  auto filled = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(surface->GetPoints()->GetDataType());
  points->DeepCopy(surface->GetPoints());
  vtkPointData* pointData = filled->GetPointData();
  pointData->CopyAllocate(surface->GetPointData(), surface->GetNumberOfPoints());
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p) pointData->CopyData(surface->GetPointData(), p, p);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  vtkCellData* cellData = filled->GetCellData();
  cellData->CopyAllocate(surface->GetCellData(), surface->GetNumberOfCells());
  vtkIdType cellId = 0;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    polys->InsertNextCell(npts, pts);
    cellData->CopyData(surface->GetCellData(), c, cellId++);
  }
  for (const Patch& patch : patches)
  {
    const size_t n = patch.Rim.size();
    std::vector<vtkIdType> ids(patch.Rim.begin(), patch.Rim.end());
    for (const Eigen::Vector3d& p : patch.Cap.InteriorPoints)
    {
      // Point data from the nearest rim point.
      size_t nearest = 0;
      for (size_t i = 1; i < n; ++i)
      {
        if ((patch.Loop[i] - p).squaredNorm() < (patch.Loop[nearest] - p).squaredNorm()) nearest = i;
      }
      const vtkIdType id = points->InsertNextPoint(p.data());
      pointData->CopyData(surface->GetPointData(), patch.Rim[nearest], id);
      ids.push_back(id);
    }
    for (const auto& triangle : patch.Cap.Triangles)
    {
      const vtkIdType cell[3] = { ids[triangle[0]], ids[triangle[1]], ids[triangle[2]] };
      polys->InsertNextCell(3, cell);
      cellData->CopyData(surface->GetCellData(), patch.Beside, cellId++);
    }
    ++result.Holes;
  }
  filled->SetPoints(points);
  filled->SetPolys(polys);
  result.Surface = filled;
  return result;
}

std::string DescribeFilledWallHoles(const WallHoleFilling& filling)
{
  char radius[64];
  std::snprintf(radius, sizeof(radius), "%.2f mm", filling.LargestRadius);
  return "closed " + std::to_string(filling.Holes) + " small hole" + (filling.Holes == 1 ? "" : "s") +
    " in the vessel wall (" + (filling.Holes == 1 ? "radius " : "the largest of radius ") + radius + ", around " +
    FormatPoint(filling.LargestCenter.data()) + "): open rims that lie across the wall, not across the vessel, are not vessel ends";
}

} // namespace fc
