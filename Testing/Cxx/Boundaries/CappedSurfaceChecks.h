#pragma once
// What every capped surface must satisfy, checked the same way in each test.
#include "CappedSurface.h"
#include "SurfaceCheck.h"
#include "TestingMacros.h"
#include "TriangleMesh.h"

#include <vtkCellData.h>
#include <vtkIntArray.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <map>

namespace fctest {

struct CapStatistics {
  std::map<int, int> TrianglesPerId;
  std::map<int, double> MinimumAnglePerId;
};

// Closed, manifold, one piece, consistently and outwardly oriented, with a
// BoundaryId for every triangle, each boundary present, and its figures
// (area, radius, normal) consistent with its triangles. Prints the figures.
inline int CheckCappedSurface(const fc::CappedSurface& capped, size_t expectedBoundaries, CapStatistics* statistics)
{
  FC_CHECK(capped.Surface != nullptr);
  const fc::SurfaceDefects defects = fc::AnalyseSurface(capped.Surface);
  FC_CHECK(defects.IsClosedManifoldSingleComponent());
  FC_CHECK(defects.NumberOfInconsistentEdges == 0);
  FC_CHECK(capped.Boundaries.size() == expectedBoundaries);
  vtkIntArray* ids = vtkIntArray::SafeDownCast(capped.Surface->GetCellData()->GetArray(fc::BoundaryIdArrayName));
  FC_CHECK(ids != nullptr);
  FC_CHECK(ids->GetNumberOfTuples() == capped.Surface->GetNumberOfCells());

  fc::TriangleMesh mesh = fc::TriangleMesh::FromPolyData(capped.Surface);
  FC_CHECK(mesh.SignedVolume() > 0);
  CapStatistics local;
  CapStatistics& stats = statistics ? *statistics : local;
  std::map<int, double> area;
  std::map<int, Eigen::Vector3d> areaVector;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const int id = ids->GetValue(t);
    const auto& tri = mesh.Triangles[t];
    const double angle = fc::MinimumAngleDegrees(mesh.Points[tri[0]], mesh.Points[tri[1]], mesh.Points[tri[2]]);
    ++stats.TrianglesPerId[id];
    if (!stats.MinimumAnglePerId.count(id) || angle < stats.MinimumAnglePerId[id])
    {
      stats.MinimumAnglePerId[id] = angle;
    }
    area[id] += mesh.TriangleArea(t);
    if (!areaVector.count(id))
    {
      areaVector[id] = Eigen::Vector3d::Zero();
    }
    areaVector[id] += mesh.TriangleArea(t) * mesh.TriangleNormal(t);
  }
  FC_CHECK(stats.TrianglesPerId[fc::WallId] > 0);
  std::printf("wall: %d triangles\n", stats.TrianglesPerId[fc::WallId]);
  for (size_t k = 0; k < capped.Boundaries.size(); ++k)
  {
    const fc::Boundary& b = capped.Boundaries[k];
    std::printf("%s (id %d): center (%.2f, %.2f, %.2f), normal (%.3f, %.3f, %.3f), area %.2f, radius %.2f, "
                "%d triangles, min angle %.1f deg, %.2f mm from the requested point\n",
      b.Name.c_str(), b.Id, b.Center.x(), b.Center.y(), b.Center.z(), b.Normal.x(), b.Normal.y(), b.Normal.z(), b.Area,
      b.Radius, stats.TrianglesPerId[b.Id], stats.MinimumAnglePerId[b.Id], (b.Center - b.RequestedPoint).norm());
    FC_CHECK(b.Id == (k == 0 ? fc::InletId : fc::FirstOutletId + static_cast<int>(k) - 1));
    FC_CHECK(b.Name == (k == 0 ? std::string("inlet") : "outlet " + std::to_string(k)));
    FC_CHECK(stats.TrianglesPerId[b.Id] > 0);
    FC_CHECK_NEAR(b.Area, area[b.Id], 1e-9 * b.Area);
    FC_CHECK_NEAR(b.Radius, std::sqrt(b.Area / M_PI), 1e-9);
    FC_CHECK_NEAR(b.Normal.norm(), 1.0, 1e-9);
    // Flat: the triangles' area vectors add up to nearly the area.
    std::printf("  flatness %.6f\n", areaVector[b.Id].norm() / area[b.Id]);
    FC_CHECK(areaVector[b.Id].norm() > 0.99 * area[b.Id]);
    FC_CHECK(areaVector[b.Id].normalized().dot(b.Normal) > 0.9999);
    // Outward: the requested point lies on the removed side of the cap.
    FC_CHECK((b.RequestedPoint - b.Center).dot(b.Normal) > -0.1 * b.Radius);
    // No slivers.
    FC_CHECK(stats.MinimumAnglePerId[b.Id] > 10.0);
  }
  return EXIT_SUCCESS;
}

} // namespace fctest
