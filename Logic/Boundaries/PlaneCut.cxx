#include "PlaneCut.h"

#include "CappedSurface.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace fc {

namespace {

using NodeKey = std::pair<int, int>; // (v, v) for a point on the plane, sorted (a, b) for an edge crossing

struct KeptPolygon {
  std::vector<NodeKey> Nodes;  // the part of the triangle on the kept side, in triangle order
  int CutEdgeStart = -1;       // index k: Nodes[k] -> Nodes[k+1] lies on the plane
};

// The part of triangle tri on the kept side of the plane.
KeptPolygon ClipTriangle(const std::array<int, 3>& tri, const std::vector<signed char>& side)
{
  KeptPolygon polygon;
  std::vector<bool> onPlane;
  for (int k = 0; k < 3; ++k)
  {
    const int a = tri[k], b = tri[(k + 1) % 3];
    if (side[a] <= 0)
    {
      polygon.Nodes.push_back({ a, a });
      onPlane.push_back(side[a] == 0);
    }
    if (side[a] * side[b] < 0)
    {
      polygon.Nodes.push_back({ std::min(a, b), std::max(a, b) });
      onPlane.push_back(true);
    }
  }
  const int n = static_cast<int>(polygon.Nodes.size());
  if (n >= 3)
  {
    for (int k = 0; k < n; ++k)
    {
      if (onPlane[k] && onPlane[(k + 1) % n])
      {
        polygon.CutEdgeStart = k;
        break;
      }
    }
  }
  return polygon;
}

Eigen::Vector3d NodePosition(const TriangleMesh& mesh, const PlaneCutTrial& trial, const NodeKey& key)
{
  const Eigen::Vector3d& n = trial.Plane.Normal;
  if (key.first == key.second)
  {
    return mesh.Points[key.first] - trial.Distance[key.first] * n;
  }
  const double da = trial.Distance[key.first], db = trial.Distance[key.second];
  const double t = da / (da - db);
  Eigen::Vector3d p = mesh.Points[key.first] + t * (mesh.Points[key.second] - mesh.Points[key.first]);
  return p - n * (p - trial.Plane.Origin).dot(n); // exactly on the plane
}

bool SegmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d)
{
  auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

bool SharesEdge(const std::array<int, 3>& x, const std::array<int, 3>& y)
{
  int common = 0;
  for (int a : x)
    for (int b : y)
      common += (a == b);
  return common >= 2;
}

} // namespace

PlaneCutTrial TryPlaneCut(const TriangleMesh& mesh, const std::vector<std::vector<int>>& pointTriangles,
  const CutPlane& plane, int seedTriangle, double snapTolerance, int maxRegionTriangles)
{
  PlaneCutTrial trial;
  trial.Plane = plane;
  const size_t numberOfPoints = mesh.Points.size();
  trial.Distance.resize(numberOfPoints);
  trial.Side.resize(numberOfPoints);
  for (size_t i = 0; i < numberOfPoints; ++i)
  {
    const double s = (mesh.Points[i] - plane.Origin).dot(plane.Normal);
    trial.Distance[i] = s;
    trial.Side[i] = s > snapTolerance ? 1 : (s < -snapTolerance ? -1 : 0);
  }
  auto hasTipPoint = [&](int t) {
    const auto& tri = mesh.Triangles[t];
    return trial.Side[tri[0]] > 0 || trial.Side[tri[1]] > 0 || trial.Side[tri[2]] > 0;
  };
  if (seedTriangle < 0 || !hasTipPoint(seedTriangle))
  {
    trial.Problem = "the endpoint is not beyond the cutting plane";
    return trial;
  }

  // Grow the tip from the seed: through points beyond the plane, and through
  // edges lying on the plane between two triangles that both reach beyond it.
  std::vector<char> inRegion(mesh.Triangles.size(), 0);
  std::deque<int> queue{ seedTriangle };
  inRegion[seedTriangle] = 1;
  while (!queue.empty())
  {
    const int t = queue.front();
    queue.pop_front();
    trial.Region.push_back(t);
    if (static_cast<int>(trial.Region.size()) > maxRegionTriangles)
    {
      trial.Problem = "the part beyond the plane is not a vessel tip (it reaches too far)";
      return trial;
    }
    for (int v : mesh.Triangles[t])
    {
      if (trial.Side[v] < 0)
      {
        continue;
      }
      for (int u : pointTriangles[v])
      {
        if (inRegion[u])
        {
          continue;
        }
        const auto& other = mesh.Triangles[u];
        if (trial.Side[other[0]] == 0 && trial.Side[other[1]] == 0 && trial.Side[other[2]] == 0)
        {
          trial.Problem = "a triangle lies in the cutting plane";
          return trial;
        }
        if (trial.Side[v] == 0 && !(hasTipPoint(u) && SharesEdge(mesh.Triangles[t], other)))
        {
          continue;
        }
        if (mesh.Labels[u] != WallId)
        {
          trial.Problem = "the part beyond the plane reaches the cap of another boundary";
          trial.ReachedLabel = mesh.Labels[u];
          return trial;
        }
        inRegion[u] = 1;
        queue.push_back(u);
      }
    }
  }

  // Section edges in the direction the kept wall runs.
  std::map<NodeKey, NodeKey> next;
  auto addCutEdge = [&](const NodeKey& from, const NodeKey& to) {
    if (!next.emplace(from, to).second)
    {
      trial.Problem = "the section touches itself";
      return false;
    }
    return true;
  };
  for (int t : trial.Region)
  {
    const auto& tri = mesh.Triangles[t];
    trial.RegionArea += mesh.TriangleArea(t);
    for (int v : tri)
    {
      trial.TipHeight = std::max(trial.TipHeight, trial.Distance[v]);
    }
    const bool hasKeptPoint = trial.Side[tri[0]] < 0 || trial.Side[tri[1]] < 0 || trial.Side[tri[2]] < 0;
    if (!hasKeptPoint)
    {
      // Removed whole; an edge of it on the plane opens the neighbour across.
      for (int k = 0; k < 3; ++k)
      {
        const int a = tri[k], b = tri[(k + 1) % 3];
        if (trial.Side[a] != 0 || trial.Side[b] != 0)
        {
          continue;
        }
        int neighbour = -1;
        for (int u : pointTriangles[a])
        {
          if (u != t && SharesEdge(tri, mesh.Triangles[u]) &&
            std::find(mesh.Triangles[u].begin(), mesh.Triangles[u].end(), b) != mesh.Triangles[u].end())
          {
            neighbour = u;
          }
        }
        if (neighbour >= 0 && !inRegion[neighbour] && !addCutEdge({ b, b }, { a, a }))
        {
          return trial;
        }
      }
      continue;
    }
    const KeptPolygon polygon = ClipTriangle(tri, trial.Side);
    if (polygon.CutEdgeStart < 0)
    {
      continue; // touches the plane at a point only
    }
    const int n = static_cast<int>(polygon.Nodes.size());
    if (!addCutEdge(polygon.Nodes[polygon.CutEdgeStart], polygon.Nodes[(polygon.CutEdgeStart + 1) % n]))
    {
      return trial;
    }
  }
  if (next.size() < 3)
  {
    trial.Problem = "the plane does not cross the vessel";
    return trial;
  }

  // One closed loop through every section edge.
  const NodeKey start = next.begin()->first;
  NodeKey current = start;
  std::vector<NodeKey> loop;
  do
  {
    loop.push_back(current);
    auto found = next.find(current);
    if (found == next.end() || loop.size() > next.size())
    {
      trial.Problem = "the section is not a closed loop";
      return trial;
    }
    current = found->second;
  } while (current != start);
  if (loop.size() != next.size())
  {
    trial.Problem = "the plane crosses this part of the surface in more than one loop";
    return trial;
  }

  // Geometry of the section, in plane coordinates.
  const Eigen::Vector3d& normal = plane.Normal;
  const Eigen::Vector3d u = normal.unitOrthogonal(), w = normal.cross(u);
  std::vector<Eigen::Vector2d> flat;
  for (const NodeKey& key : loop)
  {
    PlaneCutTrial::Node node;
    if (key.first == key.second)
    {
      node.Vertex = key.first;
    }
    else
    {
      node.A = key.first;
      node.B = key.second;
    }
    node.Position = NodePosition(mesh, trial, key);
    trial.Loop.push_back(node);
    const Eigen::Vector3d d = node.Position - plane.Origin;
    flat.emplace_back(d.dot(u), d.dot(w));
  }
  const size_t n = flat.size();
  double twiceArea = 0;
  Eigen::Vector2d centroid(0, 0);
  for (size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d& a = flat[i];
    const Eigen::Vector2d& b = flat[(i + 1) % n];
    const double cross = a.x() * b.y() - b.x() * a.y();
    twiceArea += cross;
    centroid += (a + b) * cross;
  }
  // The wall runs clockwise seen from the tip: negative area about the normal.
  if (!(twiceArea < 0))
  {
    trial.Problem = "the section is oriented the wrong way (the surface may be inside out)";
    return trial;
  }
  centroid /= 3.0 * twiceArea;
  trial.LoopArea = -0.5 * twiceArea;
  trial.LoopRadius = std::sqrt(trial.LoopArea / M_PI);
  trial.LoopCentroid = plane.Origin + centroid.x() * u + centroid.y() * w;
  for (const Eigen::Vector2d& p : flat)
  {
    trial.LoopMaxRadius = std::max(trial.LoopMaxRadius, (p - centroid).norm());
  }
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = i + 2; j < n; ++j)
    {
      if (i == 0 && j == n - 1)
      {
        continue;
      }
      if (SegmentsCross(flat[i], flat[i + 1], flat[j], flat[(j + 1) % n]))
      {
        trial.Problem = "the section crosses itself";
        return trial;
      }
    }
  }
  trial.Valid = true;
  return trial;
}

std::vector<int> ApplyPlaneCut(TriangleMesh& mesh, const PlaneCutTrial& trial)
{
  std::vector<char> inRegion(mesh.Triangles.size(), 0);
  for (int t : trial.Region)
  {
    inRegion[t] = 1;
  }
  // Points of the tip's triangles that lie on the plane move onto it exactly.
  for (int t : trial.Region)
  {
    for (int v : mesh.Triangles[t])
    {
      if (trial.Side[v] == 0)
      {
        // A projection, so that points shared by several triangles move once.
        Eigen::Vector3d& p = mesh.Points[v];
        p -= (p - trial.Plane.Origin).dot(trial.Plane.Normal) * trial.Plane.Normal;
      }
    }
  }
  std::map<NodeKey, int> pointOfNode;
  auto pointId = [&](const NodeKey& key) {
    if (key.first == key.second)
    {
      return key.first;
    }
    auto found = pointOfNode.find(key);
    if (found != pointOfNode.end())
    {
      return found->second;
    }
    const int id = static_cast<int>(mesh.Points.size());
    mesh.Points.push_back(NodePosition(mesh, trial, key));
    pointOfNode[key] = id;
    return id;
  };

  std::vector<std::array<int, 3>> triangles;
  std::vector<int> labels;
  triangles.reserve(mesh.Triangles.size());
  labels.reserve(mesh.Triangles.size());
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (!inRegion[t])
    {
      triangles.push_back(mesh.Triangles[t]);
      labels.push_back(mesh.Labels[t]);
      continue;
    }
    const KeptPolygon polygon = ClipTriangle(mesh.Triangles[t], trial.Side);
    std::vector<int> ids;
    for (const NodeKey& key : polygon.Nodes)
    {
      ids.push_back(pointId(key));
    }
    if (ids.size() == 3)
    {
      triangles.push_back({ ids[0], ids[1], ids[2] });
      labels.push_back(mesh.Labels[t]);
    }
    else if (ids.size() == 4)
    {
      // The diagonal that gives the larger smallest angle.
      const auto& P = mesh.Points;
      const double first = std::min(MinimumAngleDegrees(P[ids[0]], P[ids[1]], P[ids[2]]), MinimumAngleDegrees(P[ids[0]], P[ids[2]], P[ids[3]]));
      const double second = std::min(MinimumAngleDegrees(P[ids[0]], P[ids[1]], P[ids[3]]), MinimumAngleDegrees(P[ids[1]], P[ids[2]], P[ids[3]]));
      if (first >= second)
      {
        triangles.push_back({ ids[0], ids[1], ids[2] });
        triangles.push_back({ ids[0], ids[2], ids[3] });
      }
      else
      {
        triangles.push_back({ ids[0], ids[1], ids[3] });
        triangles.push_back({ ids[1], ids[2], ids[3] });
      }
      labels.push_back(mesh.Labels[t]);
      labels.push_back(mesh.Labels[t]);
    }
  }
  mesh.Triangles.swap(triangles);
  mesh.Labels.swap(labels);

  std::vector<int> rim;
  for (const PlaneCutTrial::Node& node : trial.Loop)
  {
    rim.push_back(node.Vertex >= 0 ? node.Vertex : pointId({ node.A, node.B }));
  }
  return rim;
}

} // namespace fc
