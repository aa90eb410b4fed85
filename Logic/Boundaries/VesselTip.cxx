#include "VesselTip.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <vector>

namespace fc {

namespace {

// Distance along the ray origin + t direction (t > tMin) to the first
// triangle it crosses (Moller-Trumbore); infinity when none.
double RayHit(const TriangleMesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double tMin)
{
  double best = std::numeric_limits<double>::infinity();
  for (const auto& tri : mesh.Triangles)
  {
    const Eigen::Vector3d& a = mesh.Points[tri[0]];
    const Eigen::Vector3d e1 = mesh.Points[tri[1]] - a, e2 = mesh.Points[tri[2]] - a;
    const Eigen::Vector3d p = direction.cross(e2);
    const double det = e1.dot(p);
    if (std::fabs(det) < 1e-14 * e1.squaredNorm() * e2.norm())
    {
      continue;
    }
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1)
    {
      continue;
    }
    const Eigen::Vector3d q = s.cross(e1);
    const double v = direction.dot(q) / det;
    if (v < 0 || u + v > 1)
    {
      continue;
    }
    const double t = e2.dot(q) / det;
    if (t > tMin && t < best)
    {
      best = t;
    }
  }
  return best;
}

} // namespace

std::optional<VesselTip> FindVesselTipNear(const TriangleMesh& mesh, const Eigen::Vector3d& wallPoint,
  const Eigen::Vector3d& normal)
{
  if (!(normal.norm() > 0) || mesh.Points.empty())
  {
    return std::nullopt;
  }
  const Eigen::Vector3d inward = -normal.normalized();
  double scale = 0; // the surface's size, for a tolerance
  for (const Eigen::Vector3d& p : mesh.Points) scale = std::max(scale, (p - wallPoint).norm());
  const double width = RayHit(mesh, wallPoint, inward, 1e-6 * scale);
  if (!std::isfinite(width) || !(width > 0))
  {
    return std::nullopt;
  }
  const double radius = 0.5 * width;
  const Eigen::Vector3d center = wallPoint + radius * inward;

  // The points in use, within three radii of the centre: their principal
  // direction is the vessel's axis there.
  std::vector<char> used(mesh.Points.size(), 0);
  for (const auto& tri : mesh.Triangles)
    for (int v : tri) used[v] = 1;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<int> near;
  for (size_t i = 0; i < mesh.Points.size(); ++i)
  {
    if (used[i] && (mesh.Points[i] - center).norm() <= 3 * radius)
    {
      near.push_back(static_cast<int>(i));
      mean += mesh.Points[i];
    }
  }
  if (near.size() < 10)
  {
    return std::nullopt;
  }
  mean /= static_cast<double>(near.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int i : near) covariance += (mesh.Points[i] - mean) * (mesh.Points[i] - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d axis = solver.eigenvectors().col(2).normalized();

  // Along the axis, within 1.5 radii of it: the surface reaches how far each
  // way? The end is the side where it stops first, within 3.5 radii.
  VesselTip tip;
  double reach[2] = { -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
  int farthest[2] = { -1, -1 };
  for (size_t i = 0; i < mesh.Points.size(); ++i)
  {
    if (!used[i])
    {
      continue;
    }
    const Eigen::Vector3d d = mesh.Points[i] - center;
    const double along = d.dot(axis);
    if ((d - along * axis).norm() > 1.5 * radius || std::fabs(along) > 5 * radius)
    {
      continue;
    }
    for (int side = 0; side < 2; ++side)
    {
      const double out = side == 0 ? along : -along;
      if (out > reach[side])
      {
        reach[side] = out;
        farthest[side] = static_cast<int>(i);
      }
    }
  }
  const int side = reach[0] <= reach[1] ? 0 : 1;
  if (farthest[side] < 0 || !(reach[side] < 3.5 * radius))
  {
    return std::nullopt;
  }
  tip.Point = mesh.Points[farthest[side]];
  tip.Axis = side == 0 ? axis : Eigen::Vector3d(-axis);
  tip.Radius = radius;
  for (int t = 0; t < mesh.NumberOfTriangles() && tip.Triangle < 0; ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      if (v == farthest[side])
      {
        tip.Triangle = t;
      }
    }
  }
  if (tip.Triangle < 0)
  {
    return std::nullopt;
  }
  return tip;
}

} // namespace fc
