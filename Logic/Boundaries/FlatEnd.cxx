#include "FlatEnd.h"

#include "CappedSurface.h"
#include "PlaneCut.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>

namespace fc {

namespace {

constexpr double MaxNormalAngleDegrees = 5;
constexpr double PlaneToleranceOfEdge = 0.05;
constexpr double MinRimTurnDegrees = 30;

Eigen::Vector3d Centroid(const TriangleMesh& mesh, int t)
{
  const auto& tri = mesh.Triangles[t];
  return (mesh.Points[tri[0]] + mesh.Points[tri[1]] + mesh.Points[tri[2]]) / 3.0;
}

double DistanceToTriangle(const TriangleMesh& mesh, int t, const Eigen::Vector3d& q)
{
  const auto& tri = mesh.Triangles[t];
  return (ClosestPointOnTriangle(q, mesh.Points[tri[0]], mesh.Points[tri[1]], mesh.Points[tri[2]]) - q).norm();
}

// The triangle across edge (a, b) of triangle t, or -1.
int Across(const TriangleMesh& mesh, const std::vector<std::vector<int>>& pointTriangles, int t, int a, int b)
{
  for (int u : pointTriangles[a])
  {
    if (u == t)
    {
      continue;
    }
    const auto& other = mesh.Triangles[u];
    if (std::find(other.begin(), other.end(), b) != other.end())
    {
      return u;
    }
  }
  return -1;
}

// Wall triangles coplanar with the plane (normal, origin), connected across
// edges to those of seeds that are.
std::vector<int> GrowPlanarRegion(const TriangleMesh& mesh, const std::vector<std::vector<int>>& pointTriangles,
  const std::vector<int>& seeds, const Eigen::Vector3d& normal, const Eigen::Vector3d& origin, double tolerance,
  std::vector<char>& visited)
{
  const double minCosine = std::cos(MaxNormalAngleDegrees * M_PI / 180.0);
  auto fits = [&](int u) {
    if (mesh.Labels[u] != WallId || !(mesh.TriangleArea(u) > 0) || mesh.TriangleNormal(u).dot(normal) < minCosine)
    {
      return false;
    }
    for (int v : mesh.Triangles[u])
    {
      if (std::fabs((mesh.Points[v] - origin).dot(normal)) > tolerance)
      {
        return false;
      }
    }
    return true;
  };
  std::vector<int> region;
  std::deque<int> queue;
  for (int seed : seeds)
  {
    if (!visited[seed] && fits(seed))
    {
      visited[seed] = 1;
      queue.push_back(seed);
    }
  }
  while (!queue.empty())
  {
    const int t = queue.front();
    queue.pop_front();
    region.push_back(t);
    const auto& tri = mesh.Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const int u = Across(mesh, pointTriangles, t, tri[k], tri[(k + 1) % 3]);
      if (u >= 0 && !visited[u] && fits(u))
      {
        visited[u] = 1;
        queue.push_back(u);
      }
    }
  }
  return region;
}

// The boundary of region as one loop in wall direction; empty when it is not
// a single simple loop.
std::vector<int> SingleBoundaryLoop(const TriangleMesh& mesh, const std::vector<std::vector<int>>& pointTriangles,
  const std::vector<int>& region)
{
  std::vector<char> inRegion(mesh.Triangles.size(), 0);
  for (int t : region)
  {
    inRegion[t] = 1;
  }
  std::map<int, int> next;
  for (int t : region)
  {
    const auto& tri = mesh.Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const int a = tri[k], b = tri[(k + 1) % 3];
      const int u = Across(mesh, pointTriangles, t, a, b);
      if (u >= 0 && inRegion[u])
      {
        continue;
      }
      // The wall across runs b -> a.
      if (!next.emplace(b, a).second)
      {
        return {};
      }
    }
  }
  if (next.size() < 3)
  {
    return {};
  }
  std::vector<int> loop;
  const int start = next.begin()->first;
  int current = start;
  do
  {
    loop.push_back(current);
    const auto found = next.find(current);
    if (found == next.end() || loop.size() > next.size())
    {
      return {};
    }
    current = found->second;
  } while (current != start);
  if (loop.size() != next.size())
  {
    return {}; // a hole in the face, or a second piece
  }
  return loop;
}

} // namespace

FlatEnd FindFlatEnd(const TriangleMesh& mesh, const std::vector<std::vector<int>>& pointTriangles,
  const Eigen::Vector3d& p, double searchRadius)
{
  FlatEnd best;
  // Wall triangles near p, nearest first, and the local edge length.
  std::vector<std::pair<double, int>> candidates;
  double edgeSum = 0;
  int edgeCount = 0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto& tri = mesh.Triangles[t];
    // Distance to the triangle, not its corners: a decimated face is a few
    // large triangles.
    const double d = DistanceToTriangle(mesh, t, p);
    if (d > searchRadius || mesh.Labels[t] != WallId)
    {
      continue;
    }
    candidates.push_back({ (Centroid(mesh, t) - p).norm(), t });
    for (int k = 0; k < 3; ++k)
    {
      edgeSum += (mesh.Points[tri[(k + 1) % 3]] - mesh.Points[tri[k]]).norm();
      ++edgeCount;
    }
  }
  if (candidates.empty())
  {
    return best;
  }
  // Largest first: their normals are the most reliable seeds.
  std::sort(candidates.begin(), candidates.end(),
    [&](const auto& a, const auto& b) { return mesh.TriangleArea(a.second) > mesh.TriangleArea(b.second); });
  const double edgeLength = edgeSum / edgeCount;
  const double tolerance = PlaneToleranceOfEdge * edgeLength;

  // Of the planar faces near p, the largest that could be a cross-section:
  // bounded by one loop and round enough, oblique or not (a marching-cubes
  // tube along a grid axis has long coplanar strips of wall).
  std::vector<char> visited(mesh.Triangles.size(), 0);
  FlatEnd end;
  for (size_t c = 0; c < candidates.size(); ++c)
  {
    const int seed = candidates[c].second;
    if (visited[seed])
    {
      continue;
    }
    FlatEnd face;
    face.Triangles = GrowPlanarRegion(mesh, pointTriangles, { seed }, mesh.TriangleNormal(seed), Centroid(mesh, seed),
      tolerance, visited);
    // Grown again about the region's own plane, twice: a seed's normal is
    // only as good as its shape (a chamfer triangle at a marching-cubes rim).
    for (int round = 0; round < 2 && face.Triangles.size() > 1; ++round)
    {
      Eigen::Vector3d normal = Eigen::Vector3d::Zero(), origin = Eigen::Vector3d::Zero();
      double area = 0;
      for (int t : face.Triangles)
      {
        normal += mesh.TriangleArea(t) * mesh.TriangleNormal(t);
        origin += mesh.TriangleArea(t) * Centroid(mesh, t);
        area += mesh.TriangleArea(t);
        visited[t] = 0;
      }
      std::vector<int> regrown =
        GrowPlanarRegion(mesh, pointTriangles, face.Triangles, normal.normalized(), origin / area, tolerance, visited);
      for (int t : face.Triangles)
      {
        visited[t] = 1;
      }
      if (regrown.empty())
      {
        break;
      }
      face.Triangles = regrown;
    }
    Eigen::Vector3d areaVector = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    for (int t : face.Triangles)
    {
      const double area = mesh.TriangleArea(t);
      face.Area += area;
      areaVector += area * mesh.TriangleNormal(t);
      moment += area * Centroid(mesh, t);
    }
    if (face.Triangles.empty() || face.Area <= end.Area)
    {
      continue;
    }
    face.Rim = SingleBoundaryLoop(mesh, pointTriangles, face.Triangles);
    if (face.Rim.size() < 6)
    {
      continue;
    }
    face.Center = moment / face.Area;
    face.Normal = areaVector.normalized();
    face.Radius = std::sqrt(face.Area / M_PI);
    double reach = 0;
    for (int v : face.Rim)
    {
      reach = std::max(reach, (mesh.Points[v] - face.Center).norm());
    }
    // The face at p, not another end within the search radius (the far end
    // of a short decimated vessel whose triangles all reach p).
    double distance = std::numeric_limits<double>::infinity();
    for (int t : face.Triangles)
    {
      distance = std::min(distance, DistanceToTriangle(mesh, t, p));
    }
    if (reach <= 2.0 * face.Radius && distance <= face.Radius)
    {
      end = face;
    }
  }
  if (end.Triangles.empty())
  {
    return best;
  }
  const std::vector<int>& face = end.Triangles;

  // An end meets the wall at an edge: the surface within a quarter of the
  // face's radius outside its rim turns away from it (a marching-cubes
  // chamfer and then the wall, 45 to 90 degrees), while a flat patch on a
  // smooth wall (a decimated model) blends into it (10 degrees or so).
  {
    std::vector<char> inFace(mesh.Triangles.size(), 0);
    for (int t : face)
    {
      inFace[t] = 1;
    }
    const double ring = std::max(0.25 * end.Radius, 1.5 * edgeLength);
    double reach = 0;
    for (int v : end.Rim)
    {
      reach = std::max(reach, (mesh.Points[v] - end.Center).norm());
    }
    // Distances to the triangle, not its centroid: the wall of a decimated
    // vessel is long slivers running from the rim far along the vessel.
    double turn = 0, area = 0;
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      if (inFace[t] || DistanceToTriangle(mesh, t, end.Center) > reach + ring)
      {
        continue;
      }
      double nearest = std::numeric_limits<double>::infinity();
      for (int v : end.Rim)
      {
        nearest = std::min(nearest, DistanceToTriangle(mesh, t, mesh.Points[v]));
      }
      if (nearest > ring)
      {
        continue;
      }
      const double a = mesh.TriangleArea(t);
      turn += a * std::acos(std::clamp(mesh.TriangleNormal(t).dot(end.Normal), -1.0, 1.0));
      area += a;
    }
    if (!(area > 0) || turn / area < MinRimTurnDegrees * M_PI / 180.0)
    {
      return best;
    }
  }

  // A vessel end spans the vessel: the section parallel to the face a little
  // further in is about as wide as the face (a patch on the side of a vessel
  // gives a long section, a flat spot on a rounded tip a much wider one).
  // A section that cannot be made (a branch right behind the face, long
  // decimated triangles lying in every plane tried) does not count against
  // it: the face is planar, round and bounded by one loop.
  // The deeper section decides; the marching-cubes chamfer shrinks a face by
  // up to a third of the radius on a coarse grid.
  bool sectionSeen = false, spans = false;
  // A plane parallel to a grid-aligned face can meet rows of marching-cubes
  // points on a grid plane: it is moved by fractions of an edge.
  for (double depth : { 1.0, 0.5 })
  {
    for (double shift : { 0.0, 0.37, -0.29, 0.71 })
    {
      CutPlane plane;
      plane.Normal = end.Normal;
      plane.Origin = end.Center - (depth * end.Radius + shift * edgeLength) * end.Normal;
      const PlaneCutTrial trial = TryPlaneCut(mesh, pointTriangles, plane, face.front(), 0.2 * edgeLength,
        std::max(10, mesh.NumberOfTriangles() / 2));
      if (trial.Valid)
      {
        sectionSeen = true;
        spans = end.Radius >= 0.45 * trial.LoopRadius && trial.LoopMaxRadius <= 2.5 * trial.LoopRadius;
        break;
      }
    }
    if (sectionSeen)
    {
      break;
    }
  }
  if (sectionSeen && !spans)
  {
    return best;
  }
  end.Found = true;
  return end;
}

} // namespace fc
