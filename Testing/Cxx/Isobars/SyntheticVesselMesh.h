#pragma once
// Structured tetrahedral meshes of simple vessels with a known axis and a
// synthetic pressure field, for the isobar, tree and spline tests:
// - SweptTube: a disk cross-section (square grid mapped onto the disk)
//   swept along an axis curve, each hexahedron split into 6 tetrahedra
//   (Freudenthal, conforming); p = -s (arc length), exact for Stokes flow in
//   a straight tube or a torus (isobars are the planar cross-sections).
// - VoxelY: the cubes whose center is inside a Y (trunk + 2 branches), each
//   split into 6 tetrahedra; p = -(arc length from the inlet along the
//   nearest axis segment).
#include "TetMesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <vector>

namespace fctest {

struct SyntheticVessel {
  fc::TetMesh Mesh;
  std::vector<double> Pressure;
  // Distance from a point to the true axis.
  std::function<double(const Eigen::Vector3d&)> AxisDistance;
  double Radius = 1;
  Eigen::Vector3d Junction = Eigen::Vector3d::Zero(); // Y only
};

// The 6 Freudenthal tetrahedra of the unit cube, corners as bit masks (x=1, y=2, z=4).
inline const std::array<std::array<int, 4>, 6>& CubeTetrahedra()
{
  static const std::array<std::array<int, 4>, 6> tets = { {
    { 0, 1, 3, 7 }, { 0, 1, 5, 7 }, { 0, 2, 3, 7 }, { 0, 2, 6, 7 }, { 0, 4, 5, 7 }, { 0, 4, 6, 7 } } };
  return tets;
}

inline void AddTetrahedron(fc::TetMesh& mesh, std::array<int, 4> tet)
{
  const Eigen::Vector3d& a = mesh.Points[tet[0]];
  const double v = (mesh.Points[tet[1]] - a).dot((mesh.Points[tet[2]] - a).cross(mesh.Points[tet[3]] - a));
  if (v < 0) std::swap(tet[2], tet[3]);
  mesh.Tetrahedra.push_back(tet);
}

// Boundary faces (used by one tetrahedron), oriented outward, tagged by classify(face centroid).
inline void AddBoundaryFaces(fc::TetMesh& mesh, const std::function<int(const Eigen::Vector3d&)>& classify)
{
  std::map<std::array<int, 3>, std::pair<int, int>> faces; // sorted face -> (count, opposite vertex | tet)
  static const int corner[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
  std::map<std::array<int, 3>, std::pair<std::array<int, 3>, int>> owner;
  for (const auto& tet : mesh.Tetrahedra)
  {
    for (int f = 0; f < 4; ++f)
    {
      std::array<int, 3> face = { tet[corner[f][0]], tet[corner[f][1]], tet[corner[f][2]] };
      std::array<int, 3> key = face;
      std::sort(key.begin(), key.end());
      auto& entry = faces[key];
      ++entry.first;
      owner[key] = { face, tet[f] };
    }
  }
  for (const auto& [key, entry] : faces)
  {
    if (entry.first != 1) continue;
    auto [face, opposite] = owner[key];
    const Eigen::Vector3d& a = mesh.Points[face[0]];
    const Eigen::Vector3d n = (mesh.Points[face[1]] - a).cross(mesh.Points[face[2]] - a);
    if (n.dot(mesh.Points[opposite] - a) > 0) std::swap(face[1], face[2]);
    mesh.Faces.push_back(face);
    const Eigen::Vector3d c = (mesh.Points[face[0]] + mesh.Points[face[1]] + mesh.Points[face[2]]) / 3.0;
    mesh.FaceBoundaryIds.push_back(classify(c));
  }
}

inline fc::Boundary MakeBoundary(int id, const Eigen::Vector3d& center, const Eigen::Vector3d& outward, double radius)
{
  fc::Boundary b;
  b.Id = id;
  b.Name = id == fc::InletId ? "inlet" : "outlet " + std::to_string(id - fc::FirstOutletId + 1);
  b.Center = center;
  b.RequestedPoint = center;
  b.Normal = outward.normalized();
  b.Radius = radius;
  b.Area = M_PI * radius * radius;
  return b;
}

// Axis: s in [0, length] -> (point, unit u, unit v) spanning the cross-section.
using AxisFrame = std::function<void(double s, Eigen::Vector3d& point, Eigen::Vector3d& u, Eigen::Vector3d& v)>;

inline SyntheticVessel SweptTube(const AxisFrame& axis, double length, double radius, int crossCells, int slices)
{
  SyntheticVessel vessel;
  vessel.Radius = radius;
  fc::TetMesh& mesh = vessel.Mesh;
  const int n = crossCells;
  auto id = [&](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= slices; ++k)
  {
    const double s = length * k / slices;
    Eigen::Vector3d c, u, v;
    axis(s, c, u, v);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
      {
        const double a = -1 + 2.0 * i / n, b = -1 + 2.0 * j / n;
        const double x = a * std::sqrt(1 - b * b / 2), y = b * std::sqrt(1 - a * a / 2);
        mesh.Points.push_back(c + radius * (x * u + y * v));
        vessel.Pressure.push_back(-s);
      }
  }
  for (int k = 0; k < slices; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& tet : CubeTetrahedra())
        {
          std::array<int, 4> t;
          for (int c = 0; c < 4; ++c)
            t[c] = id(i + (tet[c] & 1), j + ((tet[c] >> 1) & 1), k + ((tet[c] >> 2) & 1));
          AddTetrahedron(mesh, t);
        }
  Eigen::Vector3d c0, u0, v0, c1, u1, v1;
  axis(0, c0, u0, v0);
  axis(length, c1, u1, v1);
  const Eigen::Vector3d inward = u0.cross(v0), outward = u1.cross(v1);
  mesh.Boundaries.push_back(MakeBoundary(fc::InletId, c0, -inward, radius));
  mesh.Boundaries.push_back(MakeBoundary(fc::FirstOutletId, c1, outward, radius));
  const double tolerance = 1e-9 * (1 + length);
  AddBoundaryFaces(mesh, [&](const Eigen::Vector3d& p) {
    if (std::fabs((p - c0).dot(inward)) < tolerance && (p - c0).norm() < radius) return int(fc::InletId);
    if (std::fabs((p - c1).dot(outward)) < tolerance && (p - c1).norm() < radius) return int(fc::FirstOutletId);
    return int(fc::WallId);
  });
  return vessel;
}

inline SyntheticVessel StraightTube(double radius, double length, int crossCells, int slices)
{
  SyntheticVessel vessel = SweptTube(
    [](double s, Eigen::Vector3d& p, Eigen::Vector3d& u, Eigen::Vector3d& v) {
      p = Eigen::Vector3d(0, 0, s);
      u = Eigen::Vector3d::UnitX();
      v = Eigen::Vector3d::UnitY();
    },
    length, radius, crossCells, slices);
  vessel.AxisDistance = [length](const Eigen::Vector3d& p) {
    const double z = std::clamp(p.z(), 0.0, length);
    return (p - Eigen::Vector3d(0, 0, z)).norm();
  };
  return vessel;
}

// Half torus of major radius torusRadius around the z axis, from angle 0 to pi.
inline SyntheticVessel HalfTorus(double radius, double torusRadius, int crossCells, int slices)
{
  SyntheticVessel vessel = SweptTube(
    [torusRadius](double s, Eigen::Vector3d& p, Eigen::Vector3d& u, Eigen::Vector3d& v) {
      const double phi = s / torusRadius;
      u = Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
      v = Eigen::Vector3d(0, 0, 1);
      p = torusRadius * u;
      // u x v must be the downstream tangent
      u = -u;
      v = Eigen::Vector3d(0, 0, 1);
    },
    M_PI * torusRadius, radius, crossCells, slices);
  vessel.AxisDistance = [torusRadius](const Eigen::Vector3d& p) {
    double phi = std::atan2(p.y(), p.x());
    if (phi < 0) phi = p.x() > 0 ? 0 : M_PI;
    const Eigen::Vector3d axisPoint = torusRadius * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
    return (p - axisPoint).norm();
  };
  return vessel;
}

// Y: trunk from the inlet (0,0,0) up z to J = (0,0,trunk), then two branches
// of the given length at +-angle from z in the xz plane. Voxels of size h.
inline SyntheticVessel VoxelY(double radius, double trunk, double branch, double angleDegrees, double h)
{
  SyntheticVessel vessel;
  vessel.Radius = radius;
  vessel.Junction = Eigen::Vector3d(0, 0, trunk);
  const double angle = angleDegrees * M_PI / 180;
  const Eigen::Vector3d inlet(0, 0, 0), junction(0, 0, trunk);
  const Eigen::Vector3d d1(std::sin(angle), 0, std::cos(angle)), d2(-std::sin(angle), 0, std::cos(angle));
  const Eigen::Vector3d o1 = junction + branch * d1, o2 = junction + branch * d2;
  struct Segment { Eigen::Vector3d A, B; double S0; };
  const std::vector<Segment> segments = { { inlet, junction, 0 }, { junction, o1, trunk }, { junction, o2, trunk } };
  auto nearest = [segments](const Eigen::Vector3d& p, double& s, double& distance) {
    distance = 1e300;
    for (const Segment& seg : segments)
    {
      const Eigen::Vector3d d = seg.B - seg.A;
      const double t = std::clamp((p - seg.A).dot(d) / d.squaredNorm(), 0.0, 1.0);
      const double e = (p - seg.A - t * d).norm();
      if (e < distance) { distance = e; s = seg.S0 + t * d.norm(); }
    }
  };
  auto inside = [&](const Eigen::Vector3d& p) {
    if (p.z() < 0) return false;
    for (const Segment& seg : segments)
    {
      const Eigen::Vector3d d = seg.B - seg.A;
      const double t = (p - seg.A).dot(d) / d.squaredNorm();
      if (t >= 0 && t <= 1 && (p - seg.A - t * d).norm() < radius) return true;
    }
    return (p - junction).norm() < radius;
  };
  const double xmax = std::max(std::fabs(o1.x()), 0.0) + radius + h;
  const double zmax = std::max(o1.z(), trunk) + radius + h;
  const int nx = static_cast<int>(std::ceil(2 * xmax / h)), ny = static_cast<int>(std::ceil(2 * (radius + h) / h)),
            nz = static_cast<int>(std::ceil(zmax / h));
  const Eigen::Vector3d origin(-nx * h / 2, -ny * h / 2, 0);
  std::map<long long, int> pointId;
  fc::TetMesh& mesh = vessel.Mesh;
  auto point = [&](int i, int j, int k) {
    const long long key = (static_cast<long long>(k) * (ny + 1) + j) * (nx + 1) + i;
    auto found = pointId.find(key);
    if (found != pointId.end()) return found->second;
    const int idx = static_cast<int>(mesh.Points.size());
    mesh.Points.push_back(origin + h * Eigen::Vector3d(i, j, k));
    pointId[key] = idx;
    return idx;
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        if (!inside(origin + h * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5))) continue;
        for (const auto& tet : CubeTetrahedra())
        {
          std::array<int, 4> t;
          for (int c = 0; c < 4; ++c)
            t[c] = point(i + (tet[c] & 1), j + ((tet[c] >> 1) & 1), k + ((tet[c] >> 2) & 1));
          AddTetrahedron(mesh, t);
        }
      }
  for (const Eigen::Vector3d& p : mesh.Points)
  {
    double s, distance;
    nearest(p, s, distance);
    vessel.Pressure.push_back(-s);
  }
  mesh.Boundaries.push_back(MakeBoundary(fc::InletId, inlet, -Eigen::Vector3d::UnitZ(), radius));
  mesh.Boundaries.push_back(MakeBoundary(fc::FirstOutletId, o1, d1, radius));
  mesh.Boundaries.push_back(MakeBoundary(fc::FirstOutletId + 1, o2, d2, radius));
  AddBoundaryFaces(mesh, [&](const Eigen::Vector3d& c) {
    if (c.z() < 1e-9) return int(fc::InletId);
    const Eigen::Vector3d ends[2] = { o1, o2 }, dirs[2] = { d1, d2 };
    for (int k = 0; k < 2; ++k)
    {
      const Eigen::Vector3d r = c - ends[k];
      if (r.dot(dirs[k]) > -h && (r - r.dot(dirs[k]) * dirs[k]).norm() < radius + h) return int(fc::FirstOutletId + k);
    }
    return int(fc::WallId);
  });
  vessel.AxisDistance = [nearest](const Eigen::Vector3d& p) {
    double s, distance;
    nearest(p, s, distance);
    return distance;
  };
  return vessel;
}

// Adds uniform noise in [-amplitude, amplitude] to every pressure value.
inline void AddPressureNoise(SyntheticVessel& vessel, double amplitude, unsigned seed = 7)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-amplitude, amplitude);
  for (double& p : vessel.Pressure) p += uniform(random);
}

} // namespace fctest
