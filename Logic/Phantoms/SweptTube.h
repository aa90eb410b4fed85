#pragma once
// Builds a tube phantom by sweeping a circle of varying radius along an
// arc-length parametrised curve, with a rotation-minimising frame, and closes
// both ends with flat caps meshed in concentric rings.
#include "Phantom.h"

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include <vtkIdList.h>
#include <vtkPolyData.h>

namespace fc {

struct SweepPath {
  double Length = 0;                                 // arc length of the curve
  std::function<Eigen::Vector3d(double)> Position;   // point at arc length s
  std::function<Eigen::Vector3d(double)> Tangent;    // unit tangent at s
  std::function<double(double)> Radius;              // lumen radius at s
  Eigen::Vector3d InitialNormal = Eigen::Vector3d::UnitX(); // any vector not parallel to Tangent(0)
  double NominalRadius = 1;
};

// resolution: points around the circumference (>= 8).
Phantom SweepTube(const std::string& name, const SweepPath& path, int resolution);

namespace phantom_detail {
// Triangulates the band between two closed rings of point ids whose polar
// angles (about a common axis) increase along each ring. With "outer" the
// first ring, triangles are (a_i, a_i+1, b_j) and (a_i, b_j+1, b_j);
// flip reverses them. A ring of a single point makes a fan.
void ZipRings(const std::vector<vtkIdType>& ringA, const std::vector<double>& anglesA,
  const std::vector<vtkIdType>& ringB, const std::vector<double>& anglesB, bool flip,
  std::vector<std::array<vtkIdType, 3>>& triangles);

// Meshes a flat disc bounded by an existing ring of points (ids and angles
// about center in the (u, v) frame); appends inner ring points to points and
// triangles oriented with normal u x v (or the opposite when flip).
void MeshDiscCap(const Eigen::Vector3d& center, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
  double radius, double edgeLength, const std::vector<vtkIdType>& boundaryRing,
  const std::vector<double>& boundaryAngles, bool flip, std::vector<Eigen::Vector3d>& points,
  std::vector<std::array<vtkIdType, 3>>& triangles);

// Builds the vtkPolyData with the "BoundaryId" cell array.
vtkSmartPointer<vtkPolyData> MakeTaggedSurface(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<vtkIdType, 3>>& triangles, const std::vector<int>& boundaryIds);

// Fills Capped.Boundaries (area-weighted center, area, radius) from the tagged
// surface, with the given outward normals and requested points; also fills
// ClosedSurface and Endpoints.
void FinishPhantom(Phantom& phantom, const std::vector<Eigen::Vector3d>& capNormals,
  const std::vector<Eigen::Vector3d>& capCenters);
} // namespace phantom_detail

} // namespace fc
