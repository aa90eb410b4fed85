#pragma once
// The mesh size field: the wall edge length asked for at each vertex of a
// capped surface. MeshLumen meshes to it; CoarsenFineSurface and the memory
// estimate follow the same field.
#include "CappedSurface.h"
#include "MeshParameters.h"

#include <cmath>
#include <vector>

#include <vtkMath.h>
#include <vtkPolyData.h>

namespace fc {

struct WallSizes {
  std::vector<double> LocalRadius;        // EstimateLocalRadius
  std::vector<double> CrossSectionChange; // 0..1 (all 0 for SizeField::Pressure)
  std::vector<double> EdgeLength;         // wall edge length per vertex, mm
  std::vector<double> AxisEdgeLength;     // the same toward the axis (x WallRefinement), mm
};

// boundaryIds: one tag per triangle.
WallSizes ComputeWallSizes(vtkPolyData* surface, const std::vector<int>& boundaryIds, const BoundaryList& boundaries,
  const MeshParameters& parameters);

// The edge length a wall must resolve to be meshed as it is (TetGen -Y): the
// wall size at MinimumCellsAcrossDiameter instead of CellsAcrossDiameter.
double MinimumWallEdgeLength(double wallEdgeLength, const MeshParameters& parameters);

// The fraction of the edges of `surface` longer than factor x the mean of
// their ends' minimumEdgeLength(point). MeshLumen keeps a surface as it is
// (TetGen -Y) when no more than 1 % of its edges are longer than 1.5 x the
// minimum size: a few long slivers of an input surface must not force
// refining all of it.
template <class MinimumEdgeLength>
double FractionOfLongEdges(vtkPolyData* surface, MinimumEdgeLength minimumEdgeLength, double factor);

// Per vertex, 0 where the local radius (smoothed over ten rings) stays about
// the same along the wall and 1 where it changes by 0.6 of a unit per unit
// length or more (a stenosis' flank, a bifurcation's carina), spread to the
// wall within one local radius of such a place with a linear fall-off.
std::vector<double> EstimateCrossSectionChange(vtkPolyData* surface, const std::vector<double>& localRadius);

template <class MinimumEdgeLength>
double FractionOfLongEdges(vtkPolyData* surface, MinimumEdgeLength minimumEdgeLength, double factor)
{
  long long longEdges = 0, edges = 0;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      double a[3], b[3];
      surface->GetPoint(pts[i], a);
      surface->GetPoint(pts[(i + 1) % npts], b);
      const double length = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      const double minimum = 0.5 * (minimumEdgeLength(pts[i]) + minimumEdgeLength(pts[(i + 1) % npts]));
      longEdges += length > factor * minimum ? 1 : 0;
      ++edges;
    }
  }
  return edges > 0 ? static_cast<double>(longEdges) / edges : 0.0;
}

} // namespace fc
