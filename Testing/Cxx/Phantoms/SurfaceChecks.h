#pragma once
// Topology and geometry checks of closed triangle surfaces, shared by the
// phantom and mesh tests.
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>

namespace fctest {

struct SurfaceReport {
  bool Closed = true;      // every edge used by exactly two triangles
  bool Consistent = true;  // ... in opposite directions
  bool VertexManifold = true; // the triangles around each vertex form one fan
  int Components = 0;
  double SignedVolume = 0; // > 0 when the normals point outward
  double MinAngleDegrees = 180;
};

inline SurfaceReport CheckSurface(vtkPolyData* surface)
{
  SurfaceReport report;
  const vtkIdType nc = surface->GetNumberOfCells();
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  std::vector<std::vector<vtkIdType>> cellsOfPoint(surface->GetNumberOfPoints());
  std::vector<std::array<vtkIdType, 3>> tris(nc);
  for (vtkIdType c = 0; c < nc; ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    surface->GetCellPoints(c, npts, pts);
    Eigen::Vector3d p[3];
    for (int i = 0; i < 3; ++i)
    {
      tris[c][i] = pts[i];
      surface->GetPoint(pts[i], p[i].data());
      directed[{pts[i], pts[(i + 1) % 3]}]++;
      cellsOfPoint[pts[i]].push_back(c);
    }
    report.SignedVolume += p[0].dot(p[1].cross(p[2])) / 6.0;
    for (int i = 0; i < 3; ++i)
    {
      const Eigen::Vector3d a = p[(i + 1) % 3] - p[i], b = p[(i + 2) % 3] - p[i];
      const double angle = std::acos(std::max(-1.0, std::min(1.0, a.normalized().dot(b.normalized())))) * 180 / M_PI;
      report.MinAngleDegrees = std::min(report.MinAngleDegrees, angle);
    }
  }
  for (const auto& e : directed)
  {
    auto reverse = directed.find({e.first.second, e.first.first});
    if (e.second != 1)
    {
      report.Consistent = false;
    }
    if (reverse == directed.end())
    {
      report.Closed = false;
    }
    else if (reverse->second != 1)
    {
      report.Consistent = false;
    }
  }
  // Vertex manifoldness: walking around the vertex through shared edges
  // visits all its triangles.
  for (size_t v = 0; v < cellsOfPoint.size(); ++v)
  {
    const auto& cells = cellsOfPoint[v];
    if (cells.empty())
    {
      continue;
    }
    std::vector<char> seen(cells.size(), 0);
    std::vector<size_t> stack = {0};
    seen[0] = 1;
    size_t count = 1;
    while (!stack.empty())
    {
      const size_t i = stack.back();
      stack.pop_back();
      for (size_t j = 0; j < cells.size(); ++j)
      {
        if (seen[j])
        {
          continue;
        }
        int shared = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            shared += tris[cells[i]][a] == tris[cells[j]][b];
        if (shared >= 2)
        {
          seen[j] = 1;
          ++count;
          stack.push_back(j);
        }
      }
    }
    if (count != cells.size())
    {
      report.VertexManifold = false;
    }
  }
  // Components by union-find over shared vertices.
  std::vector<vtkIdType> parent(nc);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](vtkIdType x) {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]];
    }
    return x;
  };
  for (const auto& cells : cellsOfPoint)
  {
    for (size_t i = 1; i < cells.size(); ++i)
    {
      parent[find(cells[i])] = find(cells[0]);
    }
  }
  for (vtkIdType c = 0; c < nc; ++c)
  {
    report.Components += find(c) == c;
  }
  return report;
}

// Area of the triangles tagged id in the "BoundaryId" cell array.
inline double TaggedArea(vtkPolyData* surface, int id)
{
  vtkDataArray* tags = surface->GetCellData()->GetArray("BoundaryId");
  double area = 0;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    if (static_cast<int>(tags->GetTuple1(c)) != id)
    {
      continue;
    }
    vtkIdType npts;
    const vtkIdType* pts;
    surface->GetCellPoints(c, npts, pts);
    Eigen::Vector3d p[3];
    for (int i = 0; i < 3; ++i)
    {
      surface->GetPoint(pts[i], p[i].data());
    }
    area += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
  }
  return area;
}

} // namespace fctest
