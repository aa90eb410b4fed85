#pragma once
// A tube as a decimation leaves a straight vessel: a cylinder of radius 1
// with `rings` rings of `around` points along its length, so that its wall is
// long triangles (needles), and flat caps fanned around their centres,
// BoundaryId-tagged like a capped surface (inlet at z = 0, outlet at z =
// length).
#include "CappedSurface.h"

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace fctest {

using Triangle = std::array<vtkIdType, 3>;

inline vtkSmartPointer<vtkPolyData> MakeTriangleSurface(const std::vector<Eigen::Vector3d>& points, const std::vector<Triangle>& triangles)
{
  vtkNew<vtkPoints> p;
  for (const auto& x : points) p->InsertNextPoint(x.data());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : triangles) polys->InsertNextCell(3, t.data());
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(p);
  surface->SetPolys(polys);
  return surface;
}

inline fc::CappedSurface MakeNeedleTube(int around, double length, int rings)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<Triangle> triangles;
  std::vector<int> ids;
  for (int ring = 0; ring < rings; ++ring)
    for (int i = 0; i < around; ++i)
    {
      const double a = 2 * M_PI * i / around;
      points.emplace_back(std::cos(a), std::sin(a), ring * length / (rings - 1));
    }
  points.emplace_back(0, 0, 0);
  points.emplace_back(0, 0, length);
  const vtkIdType bottom = rings * around, top = rings * around + 1;
  for (int ring = 0; ring + 1 < rings; ++ring)
    for (int i = 0; i < around; ++i)
    {
      const vtkIdType a = ring * around + i, b = ring * around + (i + 1) % around;
      const vtkIdType c = a + around, d = b + around;
      triangles.push_back({ a, b, d }); ids.push_back(fc::WallId);
      triangles.push_back({ a, d, c }); ids.push_back(fc::WallId);
    }
  const vtkIdType last = (rings - 1) * around;
  for (int i = 0; i < around; ++i)
  {
    triangles.push_back({ bottom, (i + 1) % around, i }); ids.push_back(fc::InletId);
    triangles.push_back({ top, last + i, last + (i + 1) % around }); ids.push_back(fc::FirstOutletId);
  }
  fc::CappedSurface capped;
  capped.Surface = MakeTriangleSurface(points, triangles);
  vtkNew<vtkIntArray> tags;
  tags->SetName(fc::BoundaryIdArrayName);
  for (int id : ids) tags->InsertNextValue(id);
  capped.Surface->GetCellData()->AddArray(tags);
  const double capArea = 0.5 * around * std::sin(2 * M_PI / around);
  for (int k = 0; k < 2; ++k)
  {
    fc::Boundary b;
    b.Id = k == 0 ? fc::InletId : fc::FirstOutletId;
    b.Name = k == 0 ? "inlet" : "outlet 1";
    b.Center = Eigen::Vector3d(0, 0, k * length);
    b.Normal = Eigen::Vector3d(0, 0, k == 0 ? -1 : 1);
    b.Area = capArea;
    b.Radius = std::sqrt(capArea / M_PI);
    b.RequestedPoint = b.Center;
    capped.Boundaries.push_back(b);
  }
  return capped;
}

} // namespace fctest
