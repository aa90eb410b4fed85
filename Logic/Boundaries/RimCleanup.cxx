#include "RimCleanup.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <set>

namespace fc {

namespace {

Eigen::Vector3d Normal(const TriangleMesh& mesh, const std::array<int, 3>& tri)
{
  return (mesh.Points[tri[1]] - mesh.Points[tri[0]]).cross(mesh.Points[tri[2]] - mesh.Points[tri[0]]);
}

bool Contains(const std::array<int, 3>& tri, int v)
{
  return tri[0] == v || tri[1] == v || tri[2] == v;
}

} // namespace

double MeanRimEdgeLength(const TriangleMesh& mesh, const std::vector<int>& rim)
{
  double sum = 0;
  for (size_t i = 0; i < rim.size(); ++i)
  {
    sum += (mesh.Points[rim[i]] - mesh.Points[rim[(i + 1) % rim.size()]]).norm();
  }
  return rim.empty() ? 0 : sum / rim.size();
}

double MeanEdgeLengthAroundRim(const TriangleMesh& mesh, const std::vector<int>& rim)
{
  const std::set<int> onRim(rim.begin(), rim.end());
  double sum = 0;
  int count = 0;
  for (const auto& tri : mesh.Triangles)
  {
    if (!onRim.count(tri[0]) && !onRim.count(tri[1]) && !onRim.count(tri[2]))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (onRim.count(a) && onRim.count(b))
      {
        continue;
      }
      sum += (mesh.Points[a] - mesh.Points[b]).norm();
      ++count;
    }
  }
  return count == 0 ? MeanRimEdgeLength(mesh, rim) : sum / count;
}

std::vector<int> CollapseShortRimEdges(TriangleMesh& mesh, std::vector<int> rim, double minimumLength)
{
  std::vector<std::vector<int>> incident = mesh.PointTriangles();
  std::vector<char> removed(mesh.Triangles.size(), 0);
  std::set<std::pair<int, int>> refused;
  bool changed = true;
  while (changed && rim.size() > 6)
  {
    changed = false;
    // The shortest edge first.
    const size_t n = rim.size();
    size_t shortest = n;
    double shortestLength = minimumLength;
    for (size_t i = 0; i < n; ++i)
    {
      const int a = rim[i], b = rim[(i + 1) % n];
      const double length = (mesh.Points[a] - mesh.Points[b]).norm();
      if (length < shortestLength && !refused.count({ a, b }))
      {
        shortest = i;
        shortestLength = length;
      }
    }
    if (shortest == n)
    {
      break;
    }
    const int a = rim[shortest], b = rim[(shortest + 1) % n];
    const std::set<int> onRim(rim.begin(), rim.end());

    // The one wall triangle on edge ab, and the link condition: a and b
    // share no neighbour but its third point.
    int edgeTriangle = -1, apex = -1, sharing = 0;
    std::set<int> neighboursA, neighboursB;
    for (int t : incident[a])
    {
      if (removed[t])
        continue;
      for (int v : mesh.Triangles[t])
        neighboursA.insert(v);
      if (Contains(mesh.Triangles[t], b))
      {
        ++sharing;
        edgeTriangle = t;
        for (int v : mesh.Triangles[t])
          if (v != a && v != b)
            apex = v;
      }
    }
    for (int t : incident[b])
    {
      if (removed[t])
        continue;
      for (int v : mesh.Triangles[t])
        neighboursB.insert(v);
    }
    std::vector<int> common;
    for (int v : neighboursA)
    {
      if (v != a && v != b && neighboursB.count(v))
        common.push_back(v);
    }
    // The apex may lie on the rim too, unless the triangle is a lone ear.
    const size_t i = shortest;
    const bool lonelyEar = onRim.count(apex) && (rim[(i + 2) % n] == apex && rim[(i + n - 1) % n] == apex);
    bool allowed = sharing == 1 && common.size() == 1 && common[0] == apex && !lonelyEar;

    // Where the merged point goes: the midpoint or either end, whichever
    // keeps the wall triangles around it best. None may fold over; they may
    // get thinner only when the edge is so short that a cap on it would
    // hold a sliver anyway.
    Eigen::Vector3d merged = 0.5 * (mesh.Points[a] + mesh.Points[b]);
    if (allowed)
    {
      std::vector<int> affected;
      for (int v : { a, b })
      {
        for (int t : incident[v])
        {
          if (!removed[t] && t != edgeTriangle)
            affected.push_back(t);
        }
      }
      const Eigen::Vector3d savedA = mesh.Points[a];
      double bestScore = -1;
      for (const Eigen::Vector3d& candidate : { merged, mesh.Points[a], mesh.Points[b] })
      {
        bool folds = false;
        double worstRatio = std::numeric_limits<double>::infinity();
        double worstAngle = 180;
        for (int t : affected)
        {
          const std::array<int, 3> original = mesh.Triangles[t];
          const Eigen::Vector3d before = Normal(mesh, original);
          const double angleBefore = MinimumAngleDegrees(mesh.Points[original[0]], mesh.Points[original[1]], mesh.Points[original[2]]);
          std::array<int, 3> tri = original;
          for (int& v : tri)
            if (v == b)
              v = a;
          mesh.Points[a] = candidate;
          const Eigen::Vector3d after = Normal(mesh, tri);
          const double angleAfter = MinimumAngleDegrees(mesh.Points[tri[0]], mesh.Points[tri[1]], mesh.Points[tri[2]]);
          mesh.Points[a] = savedA;
          if (!(after.dot(before) > 0.5 * before.norm() * after.norm()))
          {
            folds = true;
            break;
          }
          worstAngle = std::min(worstAngle, angleAfter);
          worstRatio = std::min(worstRatio, angleAfter < 5.0 ? angleAfter / std::max(angleBefore, 1e-9) : 1.0);
        }
        if (folds)
          continue;
        const bool acceptable = worstRatio >= 0.5 || shortestLength < 0.25 * minimumLength;
        if (acceptable && worstAngle > bestScore)
        {
          bestScore = worstAngle;
          merged = candidate;
        }
      }
      allowed = bestScore >= 0;
    }
    if (!allowed)
    {
      refused.insert({ a, b });
      changed = true;
      continue;
    }
    mesh.Points[a] = merged;
    removed[edgeTriangle] = 1;
    for (int t : incident[b])
    {
      if (removed[t])
        continue;
      for (int& v : mesh.Triangles[t])
        if (v == b)
          v = a;
      incident[a].push_back(t);
    }
    incident[b].clear();
    rim.erase(rim.begin() + static_cast<long>((shortest + 1) % n));
    changed = true;
  }

  std::vector<std::array<int, 3>> triangles;
  std::vector<int> labels;
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (!removed[t])
    {
      triangles.push_back(mesh.Triangles[t]);
      labels.push_back(mesh.Labels[t]);
    }
  }
  mesh.Triangles.swap(triangles);
  mesh.Labels.swap(labels);
  return rim;
}

} // namespace fc
