#include "LocalRadius.h"

#include <Eigen/Geometry>
#include <array>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <vtkPolyData.h>

namespace fc {

namespace {

using Vector3 = Eigen::Vector3d;

// Uniform grid of triangles for nearest-hit ray casting (3-D DDA through the
// cells, Moeller-Trumbore per triangle). About 30x faster than
// vtkOBBTree::IntersectWithLine with all hits, which took 0.8 s on the aorta.
class TriangleRayGrid {
public:
  TriangleRayGrid(vtkPolyData* surface)
  {
    const vtkIdType numberOfCells = surface->GetNumberOfCells();
    this->Corners.resize(numberOfCells);
    std::vector<std::array<Vector3, 2>> boxes(numberOfCells);
    this->Min = Vector3::Constant(HUGE_VAL);
    Vector3 max = Vector3::Constant(-HUGE_VAL);
    double extentSum = 0;
    vtkIdType npts;
    const vtkIdType* pts;
    for (vtkIdType c = 0; c < numberOfCells; ++c)
    {
      surface->GetCellPoints(c, npts, pts);
      for (int i = 0; i < 3; ++i)
      {
        surface->GetPoint(pts[i], this->Corners[c][i].data());
      }
      const auto& t = this->Corners[c];
      boxes[c] = { t[0].cwiseMin(t[1]).cwiseMin(t[2]), t[0].cwiseMax(t[1]).cwiseMax(t[2]) };
      this->Min = this->Min.cwiseMin(boxes[c][0]);
      max = max.cwiseMax(boxes[c][1]);
      extentSum += (boxes[c][1] - boxes[c][0]).maxCoeff();
    }
    const Vector3 span = (max - this->Min).cwiseMax(1e-12);
    // Cells about the mean triangle size, at most ~8 per triangle.
    this->Cell = std::max(extentSum / std::max<vtkIdType>(1, numberOfCells),
      std::cbrt(span.prod() / (8.0 * std::max<vtkIdType>(1, numberOfCells))));
    this->Cell = std::max(this->Cell, 1e-9 * span.maxCoeff());
    for (int k = 0; k < 3; ++k)
    {
      this->Size[k] = std::max(1, static_cast<int>(std::ceil(span[k] / this->Cell)));
    }
    std::vector<int> count(static_cast<size_t>(this->Size.prod()) + 1, 0);
    auto forCells = [&](vtkIdType c, auto&& visit) {
      const Eigen::Array3i low = this->CellOf(boxes[c][0]), high = this->CellOf(boxes[c][1]);
      for (int i = low[0]; i <= high[0]; ++i)
        for (int j = low[1]; j <= high[1]; ++j)
          for (int k = low[2]; k <= high[2]; ++k)
            visit(this->Index(Eigen::Array3i(i, j, k)));
    };
    for (vtkIdType c = 0; c < numberOfCells; ++c)
    {
      forCells(c, [&](int cell) { ++count[cell + 1]; });
    }
    for (size_t i = 1; i < count.size(); ++i)
    {
      count[i] += count[i - 1];
    }
    this->Start = count;
    this->Triangles.resize(count.back());
    for (vtkIdType c = 0; c < numberOfCells; ++c)
    {
      forCells(c, [&](int cell) { this->Triangles[count[cell]++] = static_cast<int>(c); });
    }
    this->Stamp.assign(numberOfCells, -1);
  }

  // Distance to the nearest triangle hit along the unit direction, beyond
  // minDistance, skipping the excluded triangles; infinity for none.
  double Nearest(const Vector3& origin, const Vector3& direction, double minDistance,
    const std::vector<vtkIdType>& excluded)
  {
    ++this->Ray;
    for (vtkIdType c : excluded)
    {
      this->Stamp[c] = this->Ray;
    }
    Eigen::Array3i cell = this->CellOf(origin);
    Vector3 tMax, tDelta;
    Eigen::Array3i step;
    for (int k = 0; k < 3; ++k)
    {
      const double d = direction[k];
      step[k] = d > 0 ? 1 : -1;
      const double boundary = this->Min[k] + (cell[k] + (d > 0 ? 1 : 0)) * this->Cell;
      tMax[k] = d != 0 ? (boundary - origin[k]) / d : HUGE_VAL;
      tDelta[k] = d != 0 ? this->Cell / std::fabs(d) : HUGE_VAL;
    }
    double nearest = HUGE_VAL;
    while (true)
    {
      const int index = this->Index(cell);
      for (int p = this->Start[index]; p < this->Start[index + 1]; ++p)
      {
        const int t = this->Triangles[p];
        if (this->Stamp[t] == this->Ray)
        {
          continue;
        }
        this->Stamp[t] = this->Ray;
        const double hit = this->Hit(t, origin, direction);
        if (hit > minDistance && hit < nearest)
        {
          nearest = hit;
        }
      }
      int axis;
      tMax.minCoeff(&axis);
      if (nearest <= tMax[axis])
      {
        return nearest; // no later cell can hold a nearer hit
      }
      cell[axis] += step[axis];
      if (cell[axis] < 0 || cell[axis] >= this->Size[axis])
      {
        return nearest;
      }
      tMax[axis] += tDelta[axis];
    }
  }

private:
  Eigen::Array3i CellOf(const Vector3& p) const
  {
    Eigen::Array3i c;
    for (int k = 0; k < 3; ++k)
    {
      c[k] = std::min(this->Size[k] - 1, std::max(0, static_cast<int>(std::floor((p[k] - this->Min[k]) / this->Cell))));
    }
    return c;
  }
  int Index(const Eigen::Array3i& c) const { return (c[0] * this->Size[1] + c[1]) * this->Size[2] + c[2]; }

  // Moeller-Trumbore: ray parameter of the hit, or -1. A small tolerance on
  // the barycentric bounds keeps rays through shared edges from slipping by.
  double Hit(int t, const Vector3& origin, const Vector3& direction) const
  {
    const auto& c = this->Corners[t];
    const Vector3 e1 = c[1] - c[0], e2 = c[2] - c[0];
    const Vector3 q = direction.cross(e2);
    const double det = e1.dot(q);
    if (std::fabs(det) < 1e-300)
    {
      return -1;
    }
    const double inverse = 1.0 / det;
    const Vector3 s = origin - c[0];
    const double u = s.dot(q) * inverse;
    constexpr double eps = 1e-9;
    if (u < -eps || u > 1 + eps)
    {
      return -1;
    }
    const Vector3 r = s.cross(e1);
    const double v = direction.dot(r) * inverse;
    if (v < -eps || u + v > 1 + eps)
    {
      return -1;
    }
    return e2.dot(r) * inverse;
  }

  std::vector<std::array<Vector3, 3>> Corners;
  std::vector<int> Start, Triangles;
  std::vector<int> Stamp;
  int Ray = 0;
  Vector3 Min;
  double Cell = 1;
  Eigen::Array3i Size;
};

} // namespace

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
  TriangleRayGrid grid(surface);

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
    double nearest = grid.Nearest(p, -n, 1e-9 * diagonal, incidentCells[v]);
    if (nearest > 2 * diagonal)
    {
      nearest = std::numeric_limits<double>::infinity();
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
