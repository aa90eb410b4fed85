#include "RimTrim.h"

#include "CappedSurface.h"
#include "PlaneCut.h"
#include "RimCleanup.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace fc {

RimPlane FitRimPlane(const std::vector<Eigen::Vector3d>& loop)
{
  RimPlane plane;
  if (loop.empty())
  {
    return plane;
  }
  for (const Eigen::Vector3d& p : loop)
  {
    plane.Center += p;
  }
  plane.Center /= static_cast<double>(loop.size());
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < loop.size(); ++i)
  {
    area += 0.5 * (loop[i] - plane.Center).cross(loop[(i + 1) % loop.size()] - plane.Center);
  }
  plane.Radius = std::sqrt(area.norm() / M_PI);
  if (area.norm() > 0)
  {
    plane.Normal = area.normalized();
  }
  return plane;
}

namespace {

RimPlane FitRimPlane(const TriangleMesh& mesh, const std::vector<int>& rim)
{
  std::vector<Eigen::Vector3d> loop;
  loop.reserve(rim.size());
  for (int id : rim)
  {
    loop.push_back(mesh.Points[id]);
  }
  return fc::FitRimPlane(loop); // the public one, which this overload hides
}

// Does segment pq cross triangle abc (strictly inside both)?
bool SegmentCrossesTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c, Eigen::Vector3d* where)
{
  const Eigen::Vector3d direction = q - p;
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d h = direction.cross(e2);
  const double det = e1.dot(h);
  const double scale = e1.norm() * e2.norm() * direction.norm();
  if (std::fabs(det) <= 1e-12 * scale)
  {
    return false; // parallel or coplanar: not a crossing of the kind a cap makes
  }
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  const Eigen::Vector3d qv = s.cross(e1);
  const double v = direction.dot(qv) / det;
  const double t = e2.dot(qv) / det;
  constexpr double eps = 1e-9;
  if (u > eps && v > eps && u + v < 1 - eps && t > eps && t < 1 - eps)
  {
    *where = p + t * direction;
    return true;
  }
  return false;
}

bool TrianglesCross(const TriangleMesh& mesh, const std::array<int, 3>& x, const std::array<int, 3>& y, Eigen::Vector3d* where)
{
  const auto& P = mesh.Points;
  for (int k = 0; k < 3; ++k)
  {
    if (SegmentCrossesTriangle(P[x[k]], P[x[(k + 1) % 3]], P[y[0]], P[y[1]], P[y[2]], where) ||
      SegmentCrossesTriangle(P[y[k]], P[y[(k + 1) % 3]], P[x[0]], P[x[1]], P[x[2]], where))
    {
      return true;
    }
  }
  return false;
}

} // namespace

double RimWarp(const TriangleMesh& mesh, const std::vector<int>& rim)
{
  if (rim.size() < 3)
  {
    return 0;
  }
  const RimPlane plane = FitRimPlane(mesh, rim);
  double deviation = 0;
  for (int id : rim)
  {
    deviation = std::max(deviation, std::fabs((mesh.Points[id] - plane.Center).dot(plane.Normal)));
  }
  return plane.Radius > 0 ? deviation / plane.Radius : 0;
}

bool CapCrossesWall(const TriangleMesh& mesh, int capLabel, Eigen::Vector3d* where)
{
  // The cap's bounding sphere picks the wall triangles worth testing.
  std::vector<int> cap;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  int count = 0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (mesh.Labels[t] == capLabel)
    {
      cap.push_back(t);
      for (int v : mesh.Triangles[t])
      {
        center += mesh.Points[v];
        ++count;
      }
    }
  }
  if (cap.empty())
  {
    return false;
  }
  center /= count;
  double reach = 0;
  for (int t : cap)
  {
    for (int v : mesh.Triangles[t])
    {
      reach = std::max(reach, (mesh.Points[v] - center).norm());
    }
  }
  std::vector<int> wall;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (mesh.Labels[t] == capLabel)
    {
      continue;
    }
    const auto& tri = mesh.Triangles[t];
    const Eigen::Vector3d a = mesh.Points[tri[0]], b = mesh.Points[tri[1]], c = mesh.Points[tri[2]];
    const double size = std::max({ (b - a).norm(), (c - b).norm(), (a - c).norm() });
    if (((a + b + c) / 3.0 - center).norm() <= reach + size)
    {
      wall.push_back(t);
    }
  }
  auto box = [&](int t) {
    Eigen::AlignedBox3d b;
    for (int v : mesh.Triangles[t]) b.extend(mesh.Points[v]);
    return b;
  };
  std::vector<Eigen::AlignedBox3d> wallBoxes;
  for (int u : wall) wallBoxes.push_back(box(u));
  for (int t : cap)
  {
    const auto& x = mesh.Triangles[t];
    const Eigen::AlignedBox3d capBox = box(t);
    for (size_t i = 0; i < wall.size(); ++i)
    {
      if (!capBox.intersects(wallBoxes[i]))
      {
        continue;
      }
      const int u = wall[i];
      const auto& y = mesh.Triangles[u];
      bool shared = false;
      for (int a : x)
        for (int b : y)
          shared = shared || a == b;
      if (!shared && TrianglesCross(mesh, x, y, where))
      {
        return true;
      }
    }
  }
  return false;
}

std::vector<int> TrimOpenEnd(TriangleMesh& mesh, const std::vector<int>& rim, const Progress& progress)
{
  if (rim.size() < 3)
  {
    return {};
  }
  const RimPlane fit = FitRimPlane(mesh, rim);
  const double radius = fit.Radius;
  const double edge = MeanEdgeLengthAroundRim(mesh, rim);
  const double snap = 0.2 * edge;
  const std::vector<std::vector<int>> pointTriangles = mesh.PointTriangles();
  const int seed = pointTriangles[rim.front()].empty() ? -1 : pointTriangles[rim.front()].front();
  if (seed < 0 || !(radius > 0))
  {
    return {};
  }
  // Outward: away from the wall next to the rim.
  const std::set<int> onRim(rim.begin(), rim.end());
  Eigen::Vector3d wallMean = Eigen::Vector3d::Zero();
  int wallCount = 0;
  for (int id : rim)
  {
    for (int t : pointTriangles[id])
    {
      for (int v : mesh.Triangles[t])
      {
        if (!onRim.count(v))
        {
          wallMean += mesh.Points[v];
          ++wallCount;
        }
      }
    }
  }
  Eigen::Vector3d outward = fit.Normal;
  if (wallCount > 0 && (fit.Center - wallMean / wallCount).dot(outward) < 0)
  {
    outward = -outward;
  }
  const int maxRegion = std::max(10, mesh.NumberOfTriangles() / 2);
  auto deepest = [&](const Eigen::Vector3d& n) {
    double level = std::numeric_limits<double>::infinity();
    for (int id : rim)
    {
      level = std::min(level, mesh.Points[id].dot(n));
    }
    return level;
  };
  auto cut = [&](const Eigen::Vector3d& n, double level) {
    progress.Check();
    CutPlane plane;
    plane.Normal = n;
    plane.Origin = level * n;
    PlaneCutTrial trial = TryPlaneCut(mesh, pointTriangles, plane, seed, snap, maxRegion);
    // Off a row of points that lies in the plane.
    for (double shift : { -3.0, 3.0, -6.0 })
    {
      if (trial.Valid || trial.Problem.find("lies in the cutting plane") == std::string::npos)
      {
        break;
      }
      plane.Origin = (level + shift * snap) * n;
      trial = TryPlaneCut(mesh, pointTriangles, plane, seed, snap, maxRegion);
    }
    return trial;
  };
  // The axis from the centroids of two sections just inside the rim: one
  // round only, close to the rim, so that on a bend the estimate stays the
  // tangent there instead of walking along the bend.
  {
    const double top = deepest(outward);
    const PlaneCutTrial s1 = cut(outward, top - std::max(0.25 * radius, 2 * edge));
    const PlaneCutTrial s2 = cut(outward, top - std::max(0.75 * radius, 4 * edge));
    const Eigen::Vector3d axis = s1.LoopCentroid - s2.LoopCentroid;
    if (s1.Valid && s2.Valid && axis.norm() > 1e-9 * radius && axis.normalized().dot(outward) > std::cos(M_PI / 6))
    {
      outward = axis.normalized();
    }
  }
  const double top = deepest(outward);
  for (double depth : { 0.08, 0.15, 0.25, 0.35, 0.5, 0.75, 1.0 })
  {
    const PlaneCutTrial trial = cut(outward, top - std::max(depth * radius, 2 * snap));
    if (trial.Valid && trial.LoopMaxRadius <= 2.0 * trial.LoopRadius)
    {
      return ApplyPlaneCut(mesh, trial);
    }
  }
  return {};
}

} // namespace fc
