#pragma once
// The mesh size field: the wall edge length asked for at each vertex of a
// capped surface. MeshLumen meshes to it; CoarsenFineSurface and the memory
// estimate follow the same field.
#include "CappedSurface.h"
#include "MeshParameters.h"

#include <vector>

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

// The fraction of the edges of `surface` (each counted from both its
// triangles) longer than factor x the mean of their ends' minimumEdgeLength.
// MeshLumen keeps a surface as it is (TetGen -Y) when no more than 1 % of
// its edges are longer than 1.5 x the minimum size (MinimumWallEdgeLength): a
// few long slivers of an input surface must not force refining all of it.
// With boundaryIds, only the edges of triangles tagged onlyBoundaryId count.
double FractionOfLongEdges(vtkPolyData* surface, const std::vector<double>& minimumEdgeLength, double factor,
  const std::vector<int>* boundaryIds = nullptr, int onlyBoundaryId = 0);

// Per vertex, 0 where the local radius (smoothed over ten rings) stays about
// the same along the wall and 1 where it changes by 0.6 of a unit per unit
// length or more (a stenosis' flank, a bifurcation's carina), spread to the
// wall within one local radius of such a place with a linear fall-off.
std::vector<double> EstimateCrossSectionChange(vtkPolyData* surface, const std::vector<double>& localRadius);

} // namespace fc
