#include "OpenEndPhantoms.h"

#include <Eigen/Geometry>

#include <vtkCleanPolyData.h>
#include <vtkClipPolyData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cmath>

namespace fc {

vtkSmartPointer<vtkPolyData> OpenVesselEnds(const MarchingCubesPhantom& phantom, RimShape shape, double depth)
{
  const Phantom& vessel = phantom.Vessel;
  vtkPolyData* surface = vessel.ClosedSurface;
  vtkNew<vtkDoubleArray> side; // positive beyond a cut
  side->SetNumberOfTuples(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double x[3];
    surface->GetPoint(i, x);
    const Eigen::Vector3d p(x[0], x[1], x[2]);
    double value = -1;
    for (size_t k = 0; k < vessel.Endpoints.size(); ++k)
    {
      const Eigen::Vector3d& t = phantom.EndTangents[k];
      const Eigen::Vector3d cut = vessel.Endpoints[k] - depth * vessel.NominalRadius * t;
      const Eigen::Vector3d d = p - cut;
      if (d.norm() > 4 * vessel.NominalRadius)
      {
        continue; // far from this end
      }
      const Eigen::Vector3d u = t.unitOrthogonal(), w = t.cross(u);
      const double theta = std::atan2(d.dot(w), d.dot(u));
      const double R = vessel.NominalRadius;
      double offset = 0;
      switch (shape)
      {
        case RimShape::Tilted:
          offset = std::tan(25 * M_PI / 180.0) * d.dot(u);
          break;
        case RimShape::Warped:
          offset = 0.35 * R * std::sin(2 * theta) + 0.1 * R * std::cos(3 * theta);
          break;
        case RimShape::SawTooth:
        {
          const double phase = 6 * (theta + M_PI) / (2 * M_PI);
          offset = 0.5 * R * (phase - std::floor(phase) - 0.5);
          break;
        }
      }
      value = std::max(value, d.dot(t) - offset);
    }
    side->SetValue(i, value);
  }
  vtkNew<vtkPolyData> marked;
  marked->ShallowCopy(surface);
  marked->GetPointData()->SetScalars(side);
  vtkNew<vtkClipPolyData> clip;
  clip->SetInputData(marked);
  clip->SetValue(0.0);
  clip->InsideOutOn(); // keep what is below the cuts
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clip->GetOutputPort());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  auto open = vtkSmartPointer<vtkPolyData>::New();
  open->ShallowCopy(clean->GetOutput());
  open->GetPointData()->SetScalars(nullptr);
  return open;
}

} // namespace fc
