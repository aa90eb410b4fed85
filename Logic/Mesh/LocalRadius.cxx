#include "LocalRadius.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBBTree.h>
#include <vtkPoints.h>

namespace fc {

std::vector<double> EstimateLocalRadius(vtkPolyData* surface, const std::vector<int>& boundaryIds,
  const BoundaryList& boundaries)
{
  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  const vtkIdType numberOfCells = surface->GetNumberOfCells();
  std::vector<Eigen::Vector3d> normals(numberOfPoints, Eigen::Vector3d::Zero());
  std::vector<double> capRadius(numberOfPoints, 0);
  std::vector<std::vector<vtkIdType>> neighbours(numberOfPoints);
  std::vector<std::vector<vtkIdType>> incidentCells(numberOfPoints);
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    Eigen::Vector3d p[3];
    for (int i = 0; i < 3; ++i)
    {
      surface->GetPoint(pts[i], p[i].data());
      incidentCells[pts[i]].push_back(c);
      neighbours[pts[i]].push_back(pts[(i + 1) % 3]);
      neighbours[pts[i]].push_back(pts[(i + 2) % 3]);
    }
    const int id = boundaryIds[c];
    if (id == WallId)
    {
      // Area-weighted normal of the wall triangles only: at a cap rim the
      // ray must cross the lumen, not run along the axis.
      const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
      for (int i = 0; i < 3; ++i)
      {
        normals[pts[i]] += n;
      }
    }
    else
    {
      for (const Boundary& b : boundaries)
      {
        if (b.Id == id)
        {
          for (int i = 0; i < 3; ++i)
          {
            capRadius[pts[i]] = std::max(capRadius[pts[i]], b.Radius);
          }
        }
      }
    }
  }

  double bounds[6];
  surface->GetBounds(bounds);
  const double diagonal = std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
    std::pow(bounds[5] - bounds[4], 2));
  vtkNew<vtkOBBTree> tree;
  tree->SetDataSet(surface);
  tree->BuildLocator();
  vtkNew<vtkPoints> hits;
  vtkNew<vtkIdList> hitCells;

  std::vector<double> radius(numberOfPoints, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> estimates;
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    const double length = normals[v].norm();
    if (length == 0)
    {
      continue;
    }
    const Eigen::Vector3d n = normals[v] / length;
    Eigen::Vector3d p;
    surface->GetPoint(v, p.data());
    const Eigen::Vector3d end = p - 2 * diagonal * n;
    tree->IntersectWithLine(p.data(), end.data(), hits, hitCells);
    double nearest = std::numeric_limits<double>::infinity();
    for (vtkIdType h = 0; h < hits->GetNumberOfPoints(); ++h)
    {
      const vtkIdType cell = hitCells->GetId(h);
      if (std::find(incidentCells[v].begin(), incidentCells[v].end(), cell) != incidentCells[v].end())
      {
        continue;
      }
      Eigen::Vector3d x;
      hits->GetPoint(h, x.data());
      const double d = (x - p).norm();
      if (d > 1e-9 * diagonal)
      {
        nearest = std::min(nearest, d);
      }
    }
    if (std::isfinite(nearest))
    {
      radius[v] = 0.5 * nearest;
      estimates.push_back(radius[v]);
    }
  }

  // Clamp outliers (rays leaving through a cap, grazing hits) around the median.
  double median = 0;
  if (!estimates.empty())
  {
    std::nth_element(estimates.begin(), estimates.begin() + estimates.size() / 2, estimates.end());
    median = estimates[estimates.size() / 2];
  }
  for (const Boundary& b : boundaries)
  {
    median = median > 0 ? median : b.Radius;
  }
  double largestCap = 0;
  for (const Boundary& b : boundaries)
  {
    largestCap = std::max(largestCap, b.Radius);
  }
  const double upper = std::max(3 * median, 1.5 * largestCap);
  const double lower = 0.1 * median;
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    if (capRadius[v] > 0 && normals[v].norm() == 0)
    {
      radius[v] = capRadius[v];
    }
    else if (!std::isfinite(radius[v]))
    {
      radius[v] = capRadius[v] > 0 ? capRadius[v] : median;
    }
    radius[v] = std::min(upper, std::max(lower, radius[v]));
  }

  // Smooth over neighbours so the size field varies gradually.
  for (int iteration = 0; iteration < 3; ++iteration)
  {
    std::vector<double> smoothed(radius);
    for (vtkIdType v = 0; v < numberOfPoints; ++v)
    {
      if (neighbours[v].empty())
      {
        continue;
      }
      double sum = 0;
      for (vtkIdType w : neighbours[v])
      {
        sum += radius[w];
      }
      smoothed[v] = 0.5 * radius[v] + 0.5 * sum / neighbours[v].size();
    }
    radius.swap(smoothed);
  }
  return radius;
}

} // namespace fc
