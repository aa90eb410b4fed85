#pragma once
// Small vessel-like surfaces built in code, so that the cutting tests need no
// files: straight tubes with open, flat or round ends, and a U-shaped tube.
#include "SurfaceReader.h"

#include <Eigen/Geometry>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyLine.h>
#include <vtkTubeFilter.h>

#include <cmath>
#include <vector>

namespace fctest {

enum class TubeEnd { Open, Flat, Round };

struct Frame {
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d Axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d U() const { return this->Axis.unitOrthogonal(); }
  Eigen::Vector3d V() const { return this->Axis.cross(this->U()); }
  Eigen::Vector3d At(double x, double y, double z) const
  {
    return this->Origin + x * this->U() + y * this->V() + z * this->Axis;
  }
};

// A tube of the given radius from frame.Origin along frame.Axis (length is
// the cylindrical part; round ends add a hemisphere each), triangles of about
// equal size, normals outward.
inline vtkSmartPointer<vtkPolyData> MakeTube(double radius, double length, TubeEnd ends, const Frame& frame, int sides = 32)
{
  const double edge = 2 * M_PI * radius / sides;
  struct Ring { double Z, R; };
  std::vector<Ring> rings;
  const int hemisphereRings = std::max(2, static_cast<int>(std::lround(0.5 * M_PI * radius / edge)));
  if (ends == TubeEnd::Round)
  {
    for (int j = hemisphereRings - 1; j >= 1; --j)
    {
      const double phi = 0.5 * M_PI * j / hemisphereRings;
      rings.push_back({ -radius * std::sin(phi), radius * std::cos(phi) });
    }
  }
  const int cylinderRings = std::max(2, static_cast<int>(std::lround(length / (0.866 * edge))) + 1);
  for (int k = 0; k < cylinderRings; ++k)
  {
    rings.push_back({ length * k / (cylinderRings - 1), radius });
  }
  if (ends == TubeEnd::Round)
  {
    for (int j = 1; j < hemisphereRings; ++j)
    {
      const double phi = 0.5 * M_PI * j / hemisphereRings;
      rings.push_back({ length + radius * std::sin(phi), radius * std::cos(phi) });
    }
  }

  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> triangles;
  auto add = [&](vtkIdType a, vtkIdType b, vtkIdType c) {
    const vtkIdType ids[3] = { a, b, c };
    triangles->InsertNextCell(3, ids);
  };
  for (size_t k = 0; k < rings.size(); ++k)
  {
    const double shift = (k % 2) * 0.5; // staggered rings give near-equilateral triangles
    for (int i = 0; i < sides; ++i)
    {
      const double theta = 2 * M_PI * (i + shift) / sides;
      const Eigen::Vector3d p = frame.At(rings[k].R * std::cos(theta), rings[k].R * std::sin(theta), rings[k].Z);
      points->InsertNextPoint(p.data());
    }
  }
  auto id = [sides](size_t ring, int i) { return static_cast<vtkIdType>(ring * sides + ((i % sides) + sides) % sides); };
  for (size_t k = 0; k + 1 < rings.size(); ++k)
  {
    for (int i = 0; i < sides; ++i)
    {
      if (k % 2 == 0)
      {
        add(id(k, i), id(k, i + 1), id(k + 1, i));
        add(id(k, i + 1), id(k + 1, i + 1), id(k + 1, i));
      }
      else
      {
        add(id(k, i), id(k + 1, i + 1), id(k + 1, i));
        add(id(k, i), id(k, i + 1), id(k + 1, i + 1));
      }
    }
  }
  if (ends != TubeEnd::Open)
  {
    const double bottomZ = ends == TubeEnd::Round ? -radius : 0.0;
    const double topZ = ends == TubeEnd::Round ? length + radius : length;
    const vtkIdType bottom = points->InsertNextPoint(frame.At(0, 0, bottomZ).data());
    const vtkIdType top = points->InsertNextPoint(frame.At(0, 0, topZ).data());
    const size_t last = rings.size() - 1;
    for (int i = 0; i < sides; ++i)
    {
      add(bottom, id(0, i + 1), id(0, i));
      add(top, id(last, i), id(last, i + 1));
    }
  }
  vtkSmartPointer<vtkPolyData> tube = vtkSmartPointer<vtkPolyData>::New();
  tube->SetPoints(points);
  tube->SetPolys(triangles);
  return fc::PrepareSurface(tube, "test tube");
}

// A U: two parallel legs 4 radii apart joined by a half-circle bend, both
// ends flat and at the same height, so that a plane across one end also
// crosses the other.
inline vtkSmartPointer<vtkPolyData> MakeUTube(double radius, double legLength)
{
  vtkNew<vtkPoints> points;
  const double bend = 2 * radius;
  for (int k = 0; k <= 20; ++k)
    points->InsertNextPoint(-bend, 0, legLength * (1 - k / 20.0));
  for (int k = 1; k < 24; ++k)
  {
    const double angle = M_PI * k / 24;
    points->InsertNextPoint(-bend * std::cos(angle), 0, -bend * std::sin(angle));
  }
  for (int k = 0; k <= 20; ++k)
    points->InsertNextPoint(bend, 0, legLength * k / 20.0);
  vtkNew<vtkPolyLine> line;
  line->GetPointIds()->SetNumberOfIds(points->GetNumberOfPoints());
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    line->GetPointIds()->SetId(i, i);
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(line);
  vtkNew<vtkPolyData> path;
  path->SetPoints(points);
  path->SetLines(lines);
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(path);
  tube->SetRadius(radius);
  tube->SetNumberOfSides(32);
  tube->CappingOn();
  tube->Update();
  return fc::PrepareSurface(tube->GetOutput(), "test U tube");
}

} // namespace fctest
