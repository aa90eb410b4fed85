#include "SizeField.h"

#include "LocalRadius.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

#include <vtkMath.h>
#include <vtkPolyData.h>

namespace fc {

namespace {
// Relative radius gradients |dr/ds| of the smoothed radius below Straight
// count as an even calibre, from Changing on the mesh is as fine as for the
// pressure. On VMTK's aorta the gradient's median is 0.09 and its 90th
// percentile 0.75 (bumps, the bifurcation, the rims); a 70 % stenosis' flank
// reaches 0.64. Lower thresholds or a longer reach refined nearly all of the
// aorta (0.08 / 0.25, reach 2 R: 67k tetrahedra instead of 36k) for no gain
// in accuracy (measured, issue 14).
constexpr double Straight = 0.4;
constexpr double Changing = 0.6;
// The refinement reaches this many local radii beyond the change.
constexpr double Reach = 1.0;
// Rings of neighbour averaging before the gradient.
constexpr int SmoothingPasses = 10;
} // namespace

std::vector<double> EstimateCrossSectionChange(vtkPolyData* surface, const std::vector<double>& localRadius)
{
  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  std::vector<std::vector<vtkIdType>> neighbours(numberOfPoints);
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      neighbours[pts[i]].push_back(pts[(i + 1) % npts]);
    }
  }
  std::vector<Eigen::Vector3d> points(numberOfPoints);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    surface->GetPoint(v, points[v].data());
  }
  auto distance = [&](vtkIdType a, vtkIdType b) { return (points[a] - points[b]).norm(); };

  // The ray-cast radius of a real wall jumps from vertex to vertex (bumps,
  // rims): its gradient is taken after smoothing over a few rings.
  std::vector<double> radius = localRadius;
  for (int pass = 0; pass < SmoothingPasses; ++pass)
  {
    std::vector<double> smoothed(radius);
    for (vtkIdType v = 0; v < numberOfPoints; ++v)
    {
      if (neighbours[v].empty())
      {
        continue;
      }
      double sum = 0;
      for (vtkIdType u : neighbours[v])
      {
        sum += radius[u];
      }
      smoothed[v] = 0.5 * radius[v] + 0.5 * sum / neighbours[v].size();
    }
    radius.swap(smoothed);
  }
  std::vector<double> change(numberOfPoints, 0.0);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    double gradient = 0;
    for (vtkIdType u : neighbours[v])
    {
      const double length = distance(u, v);
      if (length > 0)
      {
        gradient = std::max(gradient, std::fabs(radius[u] - radius[v]) / length);
      }
    }
    change[v] = std::min(1.0, std::max(0.0, (gradient - Straight) / (Changing - Straight)));
  }
  // Spread with a linear fall-off over Reach local radii (edges taken both
  // ways: the triangles' edges are listed once per direction they occur).
  std::vector<std::vector<vtkIdType>> adjacency(numberOfPoints);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    for (vtkIdType u : neighbours[v])
    {
      adjacency[v].push_back(u);
      adjacency[u].push_back(v);
    }
  }
  std::priority_queue<std::pair<double, vtkIdType>> queue;
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    if (change[v] > 0)
    {
      queue.push({ change[v], v });
    }
  }
  while (!queue.empty())
  {
    const auto [value, v] = queue.top();
    queue.pop();
    if (value < change[v])
    {
      continue;
    }
    for (vtkIdType u : adjacency[v])
    {
      const double reach = Reach * std::max(1e-12, 0.5 * (localRadius[u] + localRadius[v]));
      const double spread = value - distance(u, v) / reach;
      if (spread > change[u])
      {
        change[u] = spread;
        queue.push({ spread, u });
      }
    }
  }
  return change;
}

double FractionOfLongEdges(vtkPolyData* surface, const std::vector<double>& minimumEdgeLength, double factor,
  const std::vector<int>* boundaryIds, int onlyBoundaryId)
{
  long long longEdges = 0, edges = 0;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    if (boundaryIds && (*boundaryIds)[c] != onlyBoundaryId)
    {
      continue;
    }
    surface->GetCellPoints(c, npts, pts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      const vtkIdType a = pts[i], b = pts[(i + 1) % npts];
      double pa[3], pb[3];
      surface->GetPoint(a, pa);
      surface->GetPoint(b, pb);
      const double length = std::sqrt(vtkMath::Distance2BetweenPoints(pa, pb));
      longEdges += length > factor * 0.5 * (minimumEdgeLength[a] + minimumEdgeLength[b]) ? 1 : 0;
      ++edges;
    }
  }
  return edges > 0 ? static_cast<double>(longEdges) / edges : 0.0;
}

WallSizes ComputeWallSizes(vtkPolyData* surface, const std::vector<int>& boundaryIds, const BoundaryList& boundaries,
  const MeshParameters& parameters)
{
  WallSizes sizes;
  sizes.LocalRadius = EstimateLocalRadius(surface, boundaryIds, boundaries);
  const size_t n = sizes.LocalRadius.size();
  sizes.EdgeLength.resize(n);
  sizes.AxisEdgeLength.resize(n);
  const bool centerline = parameters.Purpose == MeshParameters::SizeField::Centerline &&
    (parameters.StraightCellsAcrossDiameter < parameters.CellsAcrossDiameter ||
      parameters.StraightWallRefinement > parameters.WallRefinement);
  sizes.CrossSectionChange =
    centerline ? EstimateCrossSectionChange(surface, sizes.LocalRadius) : std::vector<double>(n, 0.0);
  for (size_t v = 0; v < n; ++v)
  {
    MeshParameters local = parameters;
    if (centerline)
    {
      const double change = sizes.CrossSectionChange[v];
      const double straight = std::max(1.0, parameters.StraightCellsAcrossDiameter);
      local.CellsAcrossDiameter = straight + (parameters.CellsAcrossDiameter - straight) * change;
      const double growth = std::max(parameters.WallRefinement, parameters.StraightWallRefinement);
      local.WallRefinement = growth + (parameters.WallRefinement - growth) * change;
    }
    sizes.EdgeLength[v] = WallEdgeLength(sizes.LocalRadius[v], local);
    sizes.AxisEdgeLength[v] = local.WallRefinement * sizes.EdgeLength[v];
  }
  return sizes;
}

} // namespace fc
