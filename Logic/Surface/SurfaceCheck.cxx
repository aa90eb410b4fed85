#include "SurfaceCheck.h"

#include "Errors.h"

#include <vtkCellArray.h>
#include <vtkCellType.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <unordered_map>

namespace fc {

namespace {

struct DirectedEdge {
  vtkIdType Low, High; // sorted point ids: the undirected key
  vtkIdType From, To;  // as the triangle runs
  vtkIdType Triangle;
};

// Every triangle edge, sorted so that uses of the same edge are adjacent.
std::vector<DirectedEdge> SortedEdges(vtkPolyData* surface, vtkIdType* numberOfTriangles)
{
  std::vector<DirectedEdge> edges;
  vtkCellArray* polys = surface->GetPolys();
  edges.reserve(3 * static_cast<size_t>(polys ? polys->GetNumberOfCells() : 0));
  vtkIdType triangle = 0;
  if (polys)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    polys->InitTraversal();
    while (polys->GetNextCell(npts, pts))
    {
      if (npts != 3)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = pts[k], b = pts[(k + 1) % 3];
        edges.push_back({ std::min(a, b), std::max(a, b), a, b, triangle });
      }
      ++triangle;
    }
  }
  *numberOfTriangles = triangle;
  std::sort(edges.begin(), edges.end(), [](const DirectedEdge& x, const DirectedEdge& y) {
    return x.Low != y.Low ? x.Low < y.Low : (x.High != y.High ? x.High < y.High : x.Triangle < y.Triangle);
  });
  return edges;
}

Eigen::Vector3d Midpoint(vtkPolyData* surface, vtkIdType a, vtkIdType b)
{
  double pa[3], pb[3];
  surface->GetPoint(a, pa);
  surface->GetPoint(b, pb);
  return 0.5 * (Eigen::Vector3d(pa) + Eigen::Vector3d(pb));
}

vtkIdType Find(std::vector<vtkIdType>& parent, vtkIdType i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

std::string Format(const Eigen::Vector3d& p)
{
  return FormatPoint(p.data());
}

} // namespace

std::string FormatCount(long long count)
{
  std::string digits = std::to_string(count < 0 ? -count : count);
  std::string out;
  for (size_t i = 0; i < digits.size(); ++i)
  {
    if (i > 0 && (digits.size() - i) % 3 == 0)
    {
      out += ',';
    }
    out += digits[i];
  }
  return count < 0 ? "-" + out : out;
}

SurfaceDefects AnalyseSurface(vtkPolyData* surface)
{
  SurfaceDefects defects;
  if (!surface)
  {
    return defects;
  }
  const std::vector<DirectedEdge> edges = SortedEdges(surface, &defects.NumberOfTriangles);
  std::vector<vtkIdType> parent(defects.NumberOfTriangles);
  std::iota(parent.begin(), parent.end(), 0);

  for (size_t begin = 0; begin < edges.size();)
  {
    size_t end = begin + 1;
    while (end < edges.size() && edges[end].Low == edges[begin].Low && edges[end].High == edges[begin].High)
    {
      ++end;
    }
    const size_t uses = end - begin;
    const DirectedEdge& edge = edges[begin];
    if (uses == 1)
    {
      if (defects.NumberOfBoundaryEdges++ == 0)
      {
        defects.BoundaryEdgeSample = Midpoint(surface, edge.Low, edge.High);
      }
    }
    else if (uses > 2)
    {
      if (defects.NumberOfNonManifoldEdges++ == 0)
      {
        defects.NonManifoldEdgeSample = Midpoint(surface, edge.Low, edge.High);
      }
    }
    else if (edges[begin].From == edges[begin + 1].From)
    {
      if (defects.NumberOfInconsistentEdges++ == 0)
      {
        defects.InconsistentEdgeSample = Midpoint(surface, edge.Low, edge.High);
      }
    }
    for (size_t k = begin + 1; k < end; ++k)
    {
      const vtkIdType a = Find(parent, edges[begin].Triangle), b = Find(parent, edges[k].Triangle);
      if (a != b)
      {
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
    begin = end;
  }

  std::unordered_map<vtkIdType, vtkIdType> componentSize;
  for (vtkIdType t = 0; t < defects.NumberOfTriangles; ++t)
  {
    ++componentSize[Find(parent, t)];
  }
  defects.NumberOfComponents = static_cast<int>(componentSize.size());
  vtkIdType largestRoot = -1;
  for (const auto& entry : componentSize)
  {
    if (entry.second > defects.LargestComponentTriangles)
    {
      defects.LargestComponentTriangles = entry.second;
      largestRoot = entry.first;
    }
  }
  if (defects.NumberOfComponents > 1)
  {
    // The first triangle of another component, by its first edge's midpoint.
    for (const DirectedEdge& edge : edges)
    {
      if (Find(parent, edge.Triangle) != largestRoot)
      {
        defects.OtherComponentSample = Midpoint(surface, edge.From, edge.To);
        break;
      }
    }
  }
  return defects;
}

namespace {

void RequireSurface(vtkPolyData* surface, const std::string& what, bool closed)
{
  const SurfaceDefects defects = AnalyseSurface(surface);
  if (defects.NumberOfTriangles == 0)
  {
    throw InputError(what + ": the surface has no triangles");
  }
  if (defects.NumberOfNonManifoldEdges > 0)
  {
    throw InputError(what + ": the surface is not manifold: " + FormatCount(defects.NumberOfNonManifoldEdges) +
      (defects.NumberOfNonManifoldEdges == 1 ? " edge is" : " edges are") +
      " shared by more than two triangles, one near " + Format(defects.NonManifoldEdgeSample));
  }
  if (closed && defects.NumberOfBoundaryEdges > 0)
  {
    throw InputError(what + ": the surface is not closed: " + FormatCount(defects.NumberOfBoundaryEdges) +
      (defects.NumberOfBoundaryEdges == 1 ? " boundary edge" : " boundary edges") + ", one near " +
      Format(defects.BoundaryEdgeSample));
  }
  if (defects.NumberOfComponents > 1)
  {
    throw InputError(what + ": the surface has " + std::to_string(defects.NumberOfComponents) +
      " separate components (largest " + FormatCount(defects.LargestComponentTriangles) +
      " triangles; another near " + Format(defects.OtherComponentSample) + ")");
  }
  if (defects.NumberOfInconsistentEdges > 0)
  {
    throw InputError(what + ": the surface is not consistently oriented: " +
      FormatCount(defects.NumberOfInconsistentEdges) + " edges are used twice in the same direction, one near " +
      Format(defects.InconsistentEdgeSample));
  }
}

} // namespace

void RequireClosedManifoldSingleComponent(vtkPolyData* surface, const std::string& what)
{
  RequireSurface(surface, what, true);
}

void RequireManifoldSingleComponent(vtkPolyData* surface, const std::string& what)
{
  RequireSurface(surface, what, false);
}

std::vector<std::vector<vtkIdType>> FindOpenRims(vtkPolyData* surface)
{
  std::vector<std::vector<vtkIdType>> rims;
  if (!surface)
  {
    return rims;
  }
  vtkIdType numberOfTriangles = 0;
  const std::vector<DirectedEdge> edges = SortedEdges(surface, &numberOfTriangles);

  // Boundary edges leaving each point, in triangle direction.
  std::unordered_map<vtkIdType, std::vector<vtkIdType>> outgoing;
  std::vector<std::array<vtkIdType, 2>> boundary;
  for (size_t begin = 0; begin < edges.size();)
  {
    size_t end = begin + 1;
    while (end < edges.size() && edges[end].Low == edges[begin].Low && edges[end].High == edges[begin].High)
    {
      ++end;
    }
    if (end - begin == 1)
    {
      outgoing[edges[begin].From].push_back(static_cast<vtkIdType>(boundary.size()));
      boundary.push_back({ edges[begin].From, edges[begin].To });
    }
    begin = end;
  }

  std::vector<bool> used(boundary.size(), false);
  auto nextUnused = [&](vtkIdType point) -> vtkIdType {
    auto found = outgoing.find(point);
    if (found == outgoing.end())
    {
      return -1;
    }
    for (vtkIdType e : found->second)
    {
      if (!used[e])
      {
        return e;
      }
    }
    return -1;
  };

  for (size_t start = 0; start < boundary.size(); ++start)
  {
    if (used[start])
    {
      continue;
    }
    std::vector<vtkIdType> path{ boundary[start][0] };
    std::unordered_map<vtkIdType, size_t> position{ { boundary[start][0], 0 } };
    vtkIdType edge = static_cast<vtkIdType>(start);
    while (edge >= 0)
    {
      used[edge] = true;
      const vtkIdType to = boundary[edge][1];
      auto seen = position.find(to);
      if (seen != position.end())
      {
        // Closed a loop: emit it and keep walking from its first point.
        rims.emplace_back(path.begin() + seen->second, path.end());
        for (size_t k = seen->second + 1; k < path.size(); ++k)
        {
          position.erase(path[k]);
        }
        path.resize(seen->second + 1);
      }
      else
      {
        position[to] = path.size();
        path.push_back(to);
      }
      edge = nextUnused(path.back());
    }
  }
  return rims;
}

} // namespace fc
