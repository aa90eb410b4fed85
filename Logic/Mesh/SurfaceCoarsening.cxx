#include "SurfaceCoarsening.h"
#include "Boundary.h"
#include "SizeField.h"
#include "CappedSurface.h"
#include "SelfIntersections.h"
#include "SurfaceCheck.h"

#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkGenericCell.h>
#include <vtkQuadricDecimation.h>
#include <vtkNew.h>
#include <vtkStaticCellLocator.h>
#include <vtkStaticPointLocator.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace fc {

namespace {

// Wall triangles the mesh size needs: each wall triangle's area over that of
// an equilateral triangle of the local edge length.
double NeededWallTriangles(vtkPolyData* surface, const std::vector<int>& boundaryIds, const std::vector<double>& wallSize)
{
  double needed = 0;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    if (boundaryIds[c] != WallId)
    {
      continue;
    }
    surface->GetCellPoints(c, npts, pts);
    Eigen::Vector3d p[3];
    for (int i = 0; i < 3; ++i)
    {
      surface->GetPoint(pts[i], p[i].data());
    }
    const double size = (wallSize[pts[0]] + wallSize[pts[1]] + wallSize[pts[2]]) / 3;
    needed += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm() / (std::sqrt(3.0) / 4 * size * size);
  }
  return needed;
}

// A triangle collapsed to a line within rounding (twice its area below
// 1e-10 of its longest edge squared): TetGen 1.5 crashes on it when it must
// keep the surface. Long needles are not collapsed: on straight walls the
// decimation leaves some of aspect 5e6 (a 50 mm edge), as it did before.
bool HasDegenerateTriangle(vtkPolyData* surface)
{
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    if (npts != 3)
    {
      return true;
    }
    Eigen::Vector3d p[3];
    for (int i = 0; i < 3; ++i)
    {
      surface->GetPoint(pts[i], p[i].data());
    }
    const double longest = std::max({ (p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(), (p[0] - p[2]).squaredNorm() });
    if (!((p[1] - p[0]).cross(p[2] - p[0]).norm() > 1e-10 * longest))
    {
      return true;
    }
  }
  return false;
}

// The topology of `original` (closed, or open with as many rims),
// manifold, one consistently oriented piece, not crossing itself.
bool KeepsTopology(vtkPolyData* surface, const SurfaceDefects& original, size_t originalRims)
{
  const SurfaceDefects defects = AnalyseSurface(surface);
  if (defects.NumberOfTriangles == 0 || surface->GetNumberOfLines() > 0 || surface->GetNumberOfVerts() > 0 ||
    HasDegenerateTriangle(surface) || defects.NumberOfNonManifoldEdges > 0 || defects.NumberOfComponents != 1 ||
    defects.NumberOfInconsistentEdges > 0 || (defects.NumberOfBoundaryEdges == 0) != (original.NumberOfBoundaryEdges == 0) ||
    FindOpenRims(surface).size() != originalRims)
  {
    return false;
  }
  return FindSelfIntersections(surface, 1).empty();
}

vtkSmartPointer<vtkStaticCellLocator> Locator(vtkPolyData* surface)
{
  auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
  locator->SetDataSet(surface);
  locator->BuildLocator();
  return locator;
}

// Every point of `points` within `tolerance` of the surface of `locator`,
// but those `skip` marks.
bool Within(vtkPolyData* points, vtkStaticCellLocator* locator, double tolerance, const std::vector<char>* skip = nullptr)
{
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    if (skip && (*skip)[p])
    {
      continue;
    }
    double x[3], closest[3], d2;
    vtkIdType cellId;
    int subId;
    points->GetPoint(p, x);
    locator->FindClosestPoint(x, closest, cell, cellId, subId, d2);
    if (!(d2 <= tolerance * tolerance))
    {
      return false;
    }
  }
  return true;
}

// Quadric decimation can lay triangles along a straight vessel as long as the
// vessel, and TetGen, left to refine such a wall, leaves flat slivers along
// it with that edge: 1 % of the tetrahedra with an edge over 10 mm on the
// benchmark's segmented 55 mm trunk, and a straight marching-cubes tube
// coarsened for --min-cells-across 4 lost every isobar (their cells as wide
// as the lumen). So a decimation is refused when more than
// SliverEdgeFraction of its edges are longer than SliverEdgeFactor x the
// minimum wall size (MinimumWallEdgeLength). Measured: 21-24 % on
// marching-cubes tubes and that trunk (edges up to 32 x), 1.1-1.5 % on a
// smooth swept Y, none on VMTK's aorta subdivided twice.
constexpr double SliverEdgeFactor = 3.0;
constexpr double SliverEdgeFraction = 0.05;

} // namespace

vtkSmartPointer<vtkPolyData> CoarsenFineSurface(vtkPolyData* surface, const CappedSurface& capped,
  const MeshParameters& parameters)
{
  vtkPolyData* cappedSurface = capped.Surface;
  vtkDataArray* tags = cappedSurface ? cappedSurface->GetCellData()->GetArray(BoundaryIdArrayName) : nullptr;
  if (!surface || !tags || !(parameters.CellsAcrossDiameter > 0))
  {
    return nullptr;
  }
  std::vector<int> boundaryIds(cappedSurface->GetNumberOfCells());
  vtkIdType wallTriangles = 0;
  for (vtkIdType c = 0; c < cappedSurface->GetNumberOfCells(); ++c)
  {
    boundaryIds[c] = static_cast<int>(tags->GetTuple1(c));
    wallTriangles += boundaryIds[c] == WallId ? 1 : 0;
  }
  // The wall edge length MeshLumen will ask for.
  const WallSizes sizes = ComputeWallSizes(cappedSurface, boundaryIds, capped.Boundaries, parameters);
  const std::vector<double>& localRadius = sizes.LocalRadius;
  const std::vector<double>& wallSize = sizes.EdgeLength;
  const double needed = NeededWallTriangles(cappedSurface, boundaryIds, wallSize);
  // The kept surface may have edges up to twice the wall size (MeshLumen's
  // rule); 3.5 x the needed count of equilateral triangles stays well within
  // it (the aorta subdivided to 207k triangles: 4.4 % of R from VMTK's
  // centerline, `PipelineAccuracyReport aorta subdivide=2`; 2.5 x: 5.0-5.2 %).
  // Worth it when it at least halves the surface.
  const double margins[] = { 3.5, 5.0 };
  if (!(needed > 0) || !(2 * margins[0] * needed < wallTriangles))
  {
    return nullptr;
  }
  const double thinnest = *std::min_element(localRadius.begin(), localRadius.end());

  // Quadric decimation (volume preserving) keeps well-shaped triangles, which
  // TetGen can keep as they are (-Y); DecimatePro's slivers made it refine the
  // wall to more tetrahedra than the fine input had (the subdivided aorta:
  // 200k instead of 92k, measured). Its result is accepted only within
  // 5 % of the thinnest radius of the input, both ways.
  const double tolerance = 0.05 * thinnest;
  const SurfaceDefects original = AnalyseSurface(surface);
  // Points the comparison skips: open ends are cut and capped again, so
  // their rims may move; points no triangle uses are not on the surface.
  const std::vector<std::vector<vtkIdType>> openRims = FindOpenRims(surface);
  const size_t rims = openRims.size();
  std::vector<char> skip(surface->GetNumberOfPoints(), 1);
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      skip[pts[i]] = 0;
    }
  }
  for (const auto& rim : openRims)
  {
    for (vtkIdType p : rim)
    {
      skip[p] = 1;
    }
  }
  vtkNew<vtkStaticCellLocator> inputLocator;
  inputLocator->SetDataSet(surface);
  inputLocator->BuildLocator();
  // The size at a point of a decimation: the one at the nearest point of the
  // capped surface.
  vtkNew<vtkStaticPointLocator> cappedPoints;
  cappedPoints->SetDataSet(cappedSurface);
  cappedPoints->BuildLocator();
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputData(surface);
  decimate->VolumePreservationOn();
  vtkNew<vtkCleanPolyData> merge;
  merge->ToleranceIsAbsoluteOn();
  merge->SetAbsoluteTolerance(1e-3 * thinnest);
  merge->ConvertPolysToLinesOff(); // a collapsed triangle goes, it does not become a line
  merge->ConvertLinesToPointsOff();
  merge->ConvertStripsToPolysOff();
  for (double margin : margins)
  {
    const double kept = margin * needed / wallTriangles; // of every part of the surface alike
    if (kept >= 0.5)
    {
      break;
    }
    decimate->SetTargetReduction(1.0 - kept);
    decimate->Update();
    // The decimation can leave a point within float precision of another
    // (edges of 2e-7 mm on a subdivided coronary), a triangle of no area that
    // crashes TetGen: such points are merged and their triangles dropped.
    merge->SetInputConnection(decimate->GetOutputPort());
    merge->Update();
    vtkPolyData* coarse = merge->GetOutput();
    std::vector<double> coarseSize(coarse->GetNumberOfPoints());
    for (vtkIdType v = 0; v < coarse->GetNumberOfPoints(); ++v)
    {
      coarseSize[v] = MinimumWallEdgeLength(wallSize[cappedPoints->FindClosestPoint(coarse->GetPoint(v))], parameters);
    }
    if (FractionOfLongEdges(coarse, coarseSize, SliverEdgeFactor) > SliverEdgeFraction)
    {
      break; // keeping more triangles keeps the long ones (the arch: 24 %, then 21 %)
    }
    if (KeepsTopology(coarse, original, rims) && Within(coarse, inputLocator, tolerance) &&
      Within(surface, Locator(coarse), tolerance, &skip))
    {
      auto result = vtkSmartPointer<vtkPolyData>::New();
      result->DeepCopy(coarse);
      return result;
    }
  }
  return nullptr;
}

} // namespace fc
