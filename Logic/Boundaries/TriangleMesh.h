#pragma once
// A plain triangle list with one label per triangle: the working form of the
// surface while its ends are cut and capped. Points are only ever appended,
// so point ids (and the rims found on the input) stay valid across cuts.
#include "ClosestPointOnTriangle.h"

#include <Eigen/Core>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <vector>

namespace fc {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<int> Labels; // BoundaryId of each triangle

  static TriangleMesh FromPolyData(vtkPolyData* surface);
  // Triangles, the "BoundaryId" cell array, and only the points in use.
  vtkSmartPointer<vtkPolyData> ToPolyData() const;

  int NumberOfTriangles() const { return static_cast<int>(this->Triangles.size()); }
  // Triangles around each point.
  std::vector<std::vector<int>> PointTriangles() const;
  double TriangleArea(int t) const;
  Eigen::Vector3d TriangleNormal(int t) const; // unit
  // Signed volume enclosed by the triangles (positive for outward normals on a
  // closed surface).
  double SignedVolume() const;
  void Flip();
};

// The triangle of mesh nearest to p, and the nearest point on it.
struct NearestSurfacePoint {
  int Triangle = -1;
  Eigen::Vector3d Point = Eigen::Vector3d::Zero();
  double Distance = 0;
};
NearestSurfacePoint FindNearestSurfacePoint(const TriangleMesh& mesh, const Eigen::Vector3d& p);

// Smallest interior angle of triangle abc, in degrees.
double MinimumAngleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

} // namespace fc
