#include "TriangleMesh.h"

#include "CappedSurface.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fc {

TriangleMesh TriangleMesh::FromPolyData(vtkPolyData* surface)
{
  TriangleMesh mesh;
  mesh.Points.resize(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    mesh.Points[i] = Eigen::Vector3d(p);
  }
  vtkCellArray* polys = surface->GetPolys();
  if (polys)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    polys->InitTraversal();
    while (polys->GetNextCell(npts, pts))
    {
      // Fans, in case the caller did not triangulate.
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        mesh.Triangles.push_back({ static_cast<int>(pts[0]), static_cast<int>(pts[k]), static_cast<int>(pts[k + 1]) });
        mesh.Labels.push_back(WallId);
      }
    }
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> TriangleMesh::ToPolyData() const
{
  std::vector<vtkIdType> newId(this->Points.size(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> labels;
  labels->SetName(BoundaryIdArrayName);
  labels->SetNumberOfComponents(1);
  for (size_t t = 0; t < this->Triangles.size(); ++t)
  {
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k)
    {
      vtkIdType& id = newId[this->Triangles[t][k]];
      if (id < 0)
      {
        const Eigen::Vector3d& p = this->Points[this->Triangles[t][k]];
        id = points->InsertNextPoint(p.x(), p.y(), p.z());
      }
      ids[k] = id;
    }
    cells->InsertNextCell(3, ids);
    labels->InsertNextValue(this->Labels[t]);
  }
  vtkSmartPointer<vtkPolyData> output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetPolys(cells);
  output->GetCellData()->AddArray(labels);
  return output;
}

std::vector<std::vector<int>> TriangleMesh::PointTriangles() const
{
  std::vector<std::vector<int>> incident(this->Points.size());
  for (size_t t = 0; t < this->Triangles.size(); ++t)
  {
    for (int v : this->Triangles[t])
    {
      incident[v].push_back(static_cast<int>(t));
    }
  }
  return incident;
}

double TriangleMesh::TriangleArea(int t) const
{
  const auto& tri = this->Triangles[t];
  return 0.5 * (this->Points[tri[1]] - this->Points[tri[0]]).cross(this->Points[tri[2]] - this->Points[tri[0]]).norm();
}

Eigen::Vector3d TriangleMesh::TriangleNormal(int t) const
{
  const auto& tri = this->Triangles[t];
  const Eigen::Vector3d n = (this->Points[tri[1]] - this->Points[tri[0]]).cross(this->Points[tri[2]] - this->Points[tri[0]]);
  const double length = n.norm();
  return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

double TriangleMesh::SignedVolume() const
{
  if (this->Triangles.empty())
  {
    return 0;
  }
  // Measured from a point of the surface to keep the sum well conditioned.
  const Eigen::Vector3d origin = this->Points[this->Triangles[0][0]];
  double volume = 0;
  for (const auto& tri : this->Triangles)
  {
    volume += (this->Points[tri[0]] - origin).dot((this->Points[tri[1]] - origin).cross(this->Points[tri[2]] - origin));
  }
  return volume / 6.0;
}

void TriangleMesh::Flip()
{
  for (auto& tri : this->Triangles)
  {
    std::swap(tri[1], tri[2]);
  }
}

NearestSurfacePoint FindNearestSurfacePoint(const TriangleMesh& mesh, const Eigen::Vector3d& p)
{
  NearestSurfacePoint nearest;
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto& tri = mesh.Triangles[t];
    const Eigen::Vector3d& a = mesh.Points[tri[0]];
    // Cheap rejection: the triangle's nearest point is no closer than the
    // distance to a vertex minus the triangle's extent.
    const double extent = std::max((mesh.Points[tri[1]] - a).norm(), (mesh.Points[tri[2]] - a).norm());
    const double lower = (p - a).norm() - extent;
    if (lower > 0 && lower * lower > best)
    {
      continue;
    }
    const Eigen::Vector3d q = ClosestPointOnTriangle(p, a, mesh.Points[tri[1]], mesh.Points[tri[2]]);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best)
    {
      best = d2;
      nearest.Triangle = t;
      nearest.Point = q;
    }
  }
  nearest.Distance = std::sqrt(best);
  return nearest;
}

double MinimumAngleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  auto angle = [](const Eigen::Vector3d& apex, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    const Eigen::Vector3d u = p - apex, v = q - apex;
    return std::atan2(u.cross(v).norm(), u.dot(v));
  };
  const double minimum = std::min({ angle(a, b, c), angle(b, c, a), angle(c, a, b) });
  return minimum * 180.0 / M_PI;
}

} // namespace fc
