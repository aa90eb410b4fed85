#pragma once
// Centerlines with known geometry, for the Measurements and Output tests.
#include "CenterlineResult.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace fctest {

constexpr double Pi = 3.14159265358979323846;

// r(t) = (a cos t, a sin t, b t), sampled every `spacing` mm of arc length.
// Curvature a / (a^2 + b^2), torsion b / (a^2 + b^2).
inline std::vector<Eigen::Vector3d> Helix(double a, double b, double turns, double spacing)
{
  const double speed = std::sqrt(a * a + b * b);
  const double length = 2 * Pi * turns * speed;
  const int n = static_cast<int>(std::round(length / spacing));
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= n; ++i)
  {
    const double t = (length * i / n) / speed;
    points.emplace_back(a * std::cos(t), a * std::sin(t), b * t);
  }
  return points;
}

inline std::vector<Eigen::Vector3d> CircleArc(double radius, double angle, double spacing)
{
  return Helix(radius, 0.0, angle / (2 * Pi), spacing);
}

inline std::vector<Eigen::Vector3d> Segment(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double spacing)
{
  const int n = std::max(1, static_cast<int>(std::round((to - from).norm() / spacing)));
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= n; ++i)
  {
    points.push_back(from + (to - from) * (double(i) / n));
  }
  return points;
}

// Fills Radius, EquivalentRadius (constant), Pressure (falling) and Abscissa
// (continuing from startAbscissa).
inline void FillAttributes(fc::CenterlineBranch& branch, double radius, double startAbscissa)
{
  branch.Radius.clear();
  branch.EquivalentRadius.clear();
  branch.Pressure.clear();
  branch.Abscissa.clear();
  double s = startAbscissa;
  for (size_t i = 0; i < branch.Points.size(); ++i)
  {
    if (i > 0) { s += (branch.Points[i] - branch.Points[i - 1]).norm(); }
    branch.Radius.push_back(radius * 0.95);
    branch.EquivalentRadius.push_back(radius);
    branch.Pressure.push_back(100.0 - 0.1 * s);
    branch.Abscissa.push_back(s);
  }
}

inline fc::Boundary MakeBoundary(int id, const char* name, const Eigen::Vector3d& center, double radius)
{
  fc::Boundary boundary;
  boundary.Id = id;
  boundary.Name = name;
  boundary.Center = center;
  boundary.Normal = Eigen::Vector3d::UnitZ();
  boundary.Radius = radius;
  boundary.Area = Pi * radius * radius;
  boundary.RequestedPoint = center;
  return boundary;
}

// One straight branch from the inlet to outlet 2.
inline fc::CenterlineResult StraightTube(double length, double radius, double spacing = 0.25)
{
  fc::CenterlineResult result;
  fc::CenterlineBranch branch;
  branch.Points = Segment(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, length), spacing);
  branch.EndBoundaryId = fc::FirstOutletId;
  FillAttributes(branch, radius, 0.0);
  result.Branches.push_back(branch);
  result.Boundaries.push_back(MakeBoundary(fc::InletId, "inlet", Eigen::Vector3d(0, 0, 0), radius));
  result.Boundaries.push_back(MakeBoundary(fc::FirstOutletId, "outlet 1", Eigen::Vector3d(0, 0, length), radius));
  return result;
}

// Y tree: trunk along +z from the origin to (0, 0, 30), then two daughters of
// length 25 leaving at +/- halfAngle from +z in the x-z plane.
inline fc::CenterlineResult YTree(double halfAngleDegrees = 30.0, double radius = 2.0, double spacing = 0.25)
{
  const double h = halfAngleDegrees * Pi / 180.0;
  const Eigen::Vector3d junction(0, 0, 30);
  fc::CenterlineResult result;
  fc::CenterlineBranch trunk, left, right;
  trunk.Id = 0;
  trunk.Points = Segment(Eigen::Vector3d(0, 0, 0), junction, spacing);
  trunk.ChildIds = { 1, 2 };
  FillAttributes(trunk, radius, 0.0);
  left.Id = 1;
  left.ParentId = 0;
  left.EndBoundaryId = fc::FirstOutletId;
  left.Points = Segment(junction, junction + 25.0 * Eigen::Vector3d(-std::sin(h), 0, std::cos(h)), spacing);
  FillAttributes(left, 0.8 * radius, trunk.Abscissa.back());
  right.Id = 2;
  right.ParentId = 0;
  right.EndBoundaryId = fc::FirstOutletId + 1;
  right.Points = Segment(junction, junction + 25.0 * Eigen::Vector3d(std::sin(h), 0, std::cos(h)), spacing);
  FillAttributes(right, 0.7 * radius, trunk.Abscissa.back());
  result.Branches = { trunk, left, right };
  result.Boundaries.push_back(MakeBoundary(fc::InletId, "inlet", trunk.Points.front(), radius));
  result.Boundaries.push_back(MakeBoundary(fc::FirstOutletId, "outlet 1", left.Points.back(), 0.8 * radius));
  result.Boundaries.push_back(MakeBoundary(fc::FirstOutletId + 1, "outlet 2", right.Points.back(), 0.7 * radius));
  return result;
}

} // namespace fctest
