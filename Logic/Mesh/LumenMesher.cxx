#include "LumenMesher.h"

#include "Errors.h"
#include "FaceKey.h"
#include "MeshPieces.h"
#include "SelfIntersections.h"
#include "SizeField.h"
#include "SurfaceRemeshing.h"
#include "TetGenExchange.h"
#include "TetGenRunner.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <unordered_map>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMath.h>
#include <vtkPolyData.h>

#include <tetgen.h>

namespace fc {

namespace {
// TetGen -m splits a tetrahedron while its circumcenter lies outside the
// vertices' size balls, which leaves edges up to about twice the metric.
constexpr double MetricPerEdgeLength = 0.5;

// In the flowcenterline-tetgen helper when one is given: a TetGen crash
// there is a ComputeError here (TetGenRunner.h).
TetGenProcess HelperProcess(const MeshParameters& parameters)
{
  TetGenProcess process;
  process.Executable = parameters.TetGenExecutable;
  process.TimeoutSeconds = parameters.TetGenTimeoutSeconds;
  return process;
}


// Copies points and tetrahedra, swapping two corners of negative tetrahedra.
void CopyTetrahedra(const tetgenio& out, TetMesh& mesh)
{
  mesh.Points.resize(out.numberofpoints);
  for (int i = 0; i < out.numberofpoints; ++i)
  {
    mesh.Points[i] = Eigen::Vector3d(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  }
  mesh.Tetrahedra.resize(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    const int* corners = out.tetrahedronlist + t * out.numberofcorners;
    std::array<int, 4> tet = {corners[0], corners[1], corners[2], corners[3]};
    const Eigen::Vector3d& a = mesh.Points[tet[0]];
    const double volume = (mesh.Points[tet[1]] - a).dot((mesh.Points[tet[2]] - a).cross(mesh.Points[tet[3]] - a));
    if (volume < 0)
    {
      std::swap(tet[2], tet[3]);
    }
    mesh.Tetrahedra[t] = tet;
  }
}

// Orients each boundary face so that its normal points away from the
// tetrahedron it bounds. Returns the number of faces without a tetrahedron.
int OrientFacesOutward(TetMesh& mesh)
{
  std::unordered_map<FaceKey, int, FaceKeyHash> faceIndex;
  faceIndex.reserve(mesh.Faces.size() * 2);
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    const auto& face = mesh.Faces[f];
    faceIndex[SortedFaceKey(face[0], face[1], face[2])] = static_cast<int>(f);
  }
  std::vector<char> found(mesh.Faces.size(), 0);
  static const int faceCorners[4][4] = {{1, 2, 3, 0}, {0, 2, 3, 1}, {0, 1, 3, 2}, {0, 1, 2, 3}};
  for (const auto& tet : mesh.Tetrahedra)
  {
    for (const auto& fc : faceCorners)
    {
      auto it = faceIndex.find(SortedFaceKey(tet[fc[0]], tet[fc[1]], tet[fc[2]]));
      if (it == faceIndex.end())
      {
        continue;
      }
      auto& face = mesh.Faces[it->second];
      const Eigen::Vector3d& a = mesh.Points[face[0]];
      const Eigen::Vector3d n = (mesh.Points[face[1]] - a).cross(mesh.Points[face[2]] - a);
      if (n.dot(mesh.Points[tet[fc[3]]] - a) > 0)
      {
        std::swap(face[1], face[2]);
      }
      found[it->second] = 1;
    }
  }
  return static_cast<int>(std::count(found.begin(), found.end(), 0));
}

// TetGen's piecewise linear complex: the triangles of `surface` with their
// boundary ids (shifted by one: TetGen reads marker 0 as "none") and a size
// metric at each point.
void FillTetGenInput(vtkPolyData* surface, const std::vector<int>& boundaryIds, const std::vector<double>& metric,
  tetgenio& in)
{
  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  const vtkIdType numberOfCells = surface->GetNumberOfCells();
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(numberOfPoints);
  in.pointlist = new REAL[3 * numberOfPoints];
  in.numberofpointmtrs = 1;
  in.pointmtrlist = new REAL[numberOfPoints];
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    surface->GetPoint(v, in.pointlist + 3 * v);
    in.pointmtrlist[v] = metric[v];
  }
  in.numberoffacets = static_cast<int>(numberOfCells);
  in.facetlist = new tetgenio::facet[numberOfCells];
  in.facetmarkerlist = new int[numberOfCells];
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    surface->GetCellPoints(c, npts, pts);
    SetTriangleFacet(in.facetlist[c], static_cast<int>(pts[0]), static_cast<int>(pts[1]), static_cast<int>(pts[2]));
    in.facetmarkerlist[c] = boundaryIds[c] + 1;
  }
}

// TetGen 1.5 as packaged crashes (instead of throwing) on a self-
// intersecting PLC: in process that ends the program; in the helper it is an
// error, found before meshing here rather than after the crash. Our grid
// search takes ~20 ms on the aorta; TetGen's own -d check ~0.4 s, so it runs
// only to confirm what the grid search finds.
void CheckNoSelfIntersections(vtkPolyData* surface, const std::vector<int>& boundaryIds, const TetGenProcess& helper,
  const Progress& progress)
{
  const std::vector<TriangleIntersection> intersections = FindSelfIntersections(surface, 1000, progress);
  // The grid test works in floating point with tolerances: triangles that
  // only touch (a flat cap meeting a wall that bends at the rim) can read as
  // crossing. TetGen's exact -d check decides those few cases.
  if (intersections.empty())
  {
    return;
  }
  tetgenio in, exact;
  FillTetGenInput(surface, boundaryIds, std::vector<double>(surface->GetNumberOfPoints(), 0.0), in);
  RunTetGen("pdzQ", in, exact, helper, progress);
  if (exact.numberoftrifaces > 0)
  {
    const std::string count = intersections.size() >= 1000 ? "1000 or more" : std::to_string(intersections.size());
    throw ComputeError("Tetrahedral meshing failed: " + TetGenErrorMeaning(3) + " (" + count +
      " pairs of intersecting triangles, one near " + FormatPoint(intersections.front().Point.data()) +
      "). Repair the surface or move the cut planes away from the defect.");
  }
  progress.Check();
}

// Returns the heap that TetGen freed to the system. glibc keeps freed small
// blocks in its heap, and the solver's large factors are mapped separately,
// so without this the ~40 MB TetGen used on the aorta stays resident and
// adds to the flow stage's peak.
void ReleaseFreedMemory()
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

} // namespace

TetMesh MeshLumen(const CappedSurface& capped, const MeshParameters& parameters, const Progress& progress)
{
  vtkPolyData* surface = capped.Surface;
  if (!surface || surface->GetNumberOfPolys() == 0 || surface->GetNumberOfPoints() < 4)
  {
    throw InputError("MeshLumen: the capped surface has no triangles");
  }
  if (surface->GetNumberOfCells() != surface->GetNumberOfPolys())
  {
    throw InputError("MeshLumen: the capped surface must hold triangles only (it has lines, vertices or strips)");
  }
  vtkDataArray* tags = surface->GetCellData()->GetArray(BoundaryIdArrayName);
  if (!tags)
  {
    throw InputError(std::string("MeshLumen: the capped surface has no \"") + BoundaryIdArrayName + "\" cell array");
  }
  if (!(parameters.CellsAcrossDiameter >= 1) || !(parameters.RadiusEdgeRatio > 1.0) ||
    !(parameters.WallRefinement >= 1) || parameters.MaxEdgeLength < 0 ||
    !(parameters.MinimumCellsAcrossDiameter >= 1) || !(parameters.StraightCellsAcrossDiameter >= 1) ||
    !(parameters.StraightWallRefinement >= 1))
  {
    throw InputError("MeshLumen: invalid mesh parameters (CellsAcrossDiameter >= 1, RadiusEdgeRatio > 1, "
                     "WallRefinement >= 1, MaxEdgeLength >= 0, MinimumCellsAcrossDiameter >= 1, "
                     "StraightCellsAcrossDiameter >= 1, StraightWallRefinement >= 1)");
  }
  progress.Report("Meshing lumen", 0.0);

  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  const vtkIdType numberOfCells = surface->GetNumberOfCells();
  std::vector<int> boundaryIds(numberOfCells);
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    boundaryIds[c] = static_cast<int>(tags->GetTuple1(c));
    if (boundaryIds[c] < 0)
    {
      throw InputError("MeshLumen: BoundaryId of triangle " + std::to_string(c) + " is negative");
    }
  }

  // Size field: wall edge length from the local diameter (SizeField.h).
  const WallSizes sizes = ComputeWallSizes(surface, boundaryIds, capped.Boundaries, parameters);
  const std::vector<double>& wallSize = sizes.EdgeLength;
  progress.Check();

  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    surface->GetCellPoints(c, npts, pts);
    if (npts != 3)
    {
      throw InputError("MeshLumen: cell " + std::to_string(c) + " of the capped surface is not a triangle");
    }
  }
  // Keep the surface as given (-Y) when it already resolves the vessel;
  // otherwise its wall is remeshed to the minimum size and that is kept
  // (SurfaceRemeshing.h), or, failing that, TetGen refines it.
  std::vector<double> minimumSize(numberOfPoints);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    minimumSize[v] = MinimumWallEdgeLength(wallSize[v], parameters);
  }
  const bool keepInput = FractionOfLongEdges(surface, minimumSize, 1.5) <= 0.01;

  if (parameters.CheckSelfIntersections)
  {
    CheckNoSelfIntersections(surface, boundaryIds, HelperProcess(parameters), progress);
  }

  // With a kept surface the wall triangles already fix the size there; the
  // metric lets cells grow toward the axis. Otherwise the metric also
  // drives the refinement of the wall itself, to the size a kept surface
  // must resolve (MinimumCellsAcrossDiameter), no finer: TetGen sizes the
  // interior from the wall, and refining a coarse wall to
  // CellsAcrossDiameter cost 3.8 times the tetrahedra (736k instead of
  // 196k on a decimated 12-outlet tree; 390k at 6), with every accuracy
  // test within its bound either way.
  // A remeshed wall is kept like an input one, its cells growing toward the
  // axis by WallRefinement; not by StraightWallRefinement as a kept wall's
  // straight parts do, since the remeshed wall is already at the coarser
  // MinimumCellsAcrossDiameter size. On the decimated 12-outlet tree: 69,669
  // tetrahedra held at the wall's size, 42,857 grown by 1.25, 28,036 by the
  // kept walls' factors; but those put a stenosis decimated by 95-98 % 1.6-
  // 2.4 % of R off its axis, against 0.45-0.78 % grown by 1.25 (0.44-1.03 %
  // at the wall's size).
  std::vector<double> keptMetric(numberOfPoints), refinedMetric(numberOfPoints), remeshedMetric(numberOfPoints);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    keptMetric[v] = MetricPerEdgeLength * sizes.AxisEdgeLength[v];
    refinedMetric[v] = MetricPerEdgeLength * minimumSize[v];
    remeshedMetric[v] = refinedMetric[v] * parameters.WallRefinement;
  }
  // Remeshed only where the wall itself is coarse (a decimated model's
  // slivers); when only the caps are (a flat cut across a fine wall), TetGen
  // splits their plane as it must, and a fine wall, noisy perhaps (a
  // thresholded scan), stays as it is.
  RemeshedSurface remeshed;
  if (!keepInput && parameters.RemeshCoarseWall &&
    FractionOfLongEdges(surface, minimumSize, 1.5, &boundaryIds, WallId) > 0.01)
  {
    progress.Report("Meshing lumen", 0.05, "remeshing the coarse wall");
    remeshed = RemeshToEdgeLength(surface, boundaryIds, minimumSize, {remeshedMetric});
    // A remesh that crosses itself (two vessels closer than the mesh size)
    // is dropped: TetGen then refines the input's wall.
    const bool crossing = remeshed.Surface && !FindSelfIntersections(remeshed.Surface, 1, progress).empty();
    if (!remeshed.Surface || crossing)
    {
      remeshed.Surface = nullptr;
      progress.Report("Meshing lumen", 0.05, std::string("the remeshed wall ") +
        (crossing ? "crosses itself" : "is not closed") + "; TetGen refines the wall as given");
    }
    progress.Check();
  }

  auto switchesFor = [&](bool kept) {
    std::ostringstream switches;
    switches << "pzQm" << (kept ? "Y" : "") << "q" << parameters.RadiusEdgeRatio;
    if (parameters.MinDihedralAngle > 0)
    {
      switches << "/" << parameters.MinDihedralAngle;
    }
    return switches.str();
  };

  // TetGen's input, output and pools live in this scope only; their memory
  // goes back to the system before the solver allocates its factors.
  TetMesh mesh;
  {
    tetgenio in, out;
    if (remeshed.Surface)
    {
      FillTetGenInput(remeshed.Surface, remeshed.BoundaryIds, remeshed.PointFields[0], in);
    }
    else
    {
      FillTetGenInput(surface, boundaryIds, keepInput ? keptMetric : refinedMetric, in);
    }
    const bool kept = keepInput || remeshed.Surface;
    progress.Report("Meshing lumen", 0.1,
      "TetGen -" + switchesFor(kept) + (remeshed.Surface ? " on the wall remeshed to " +
        std::to_string(remeshed.Surface->GetNumberOfPolys()) + " triangles" : ""));
    try
    {
      RunTetGen(switchesFor(kept), in, out, HelperProcess(parameters), progress);
    }
    catch (const TetGenFailed& failure)
    {
      // A surface TetGen 1.5 cannot keep triangle by triangle (-Y) it may
      // still mesh when free to split the wall; only when that fails too is
      // the run an error, the first failure's. (Collapsed triangles, which
      // crash it either way, are merged away before: SurfaceCoarsening.)
      if (!kept)
      {
        throw;
      }
      progress.Report("Meshing lumen", 0.1, "TetGen could not keep the surface as it is; meshing again with the wall refined (-" +
        switchesFor(false) + ")");
      in.deinitialize();
      in.initialize();
      FillTetGenInput(surface, boundaryIds, refinedMetric, in);
      out.deinitialize(); // whatever a failed run left
      out.initialize();
      try
      {
        RunTetGen(switchesFor(false), in, out, HelperProcess(parameters), progress);
      }
      catch (const TetGenFailed&)
      {
        throw failure;
      }
    }
    progress.Check();

    CopyTetrahedra(out, mesh);
    if (mesh.Tetrahedra.empty())
    {
      throw ComputeError("Tetrahedral meshing produced no tetrahedra: the capped surface encloses no volume");
    }
    mesh.Faces.resize(out.numberoftrifaces);
    mesh.FaceBoundaryIds.resize(out.numberoftrifaces);
    for (int f = 0; f < out.numberoftrifaces; ++f)
    {
      mesh.Faces[f] = {out.trifacelist[3 * f], out.trifacelist[3 * f + 1], out.trifacelist[3 * f + 2]};
      const int marker = out.trifacemarkerlist ? out.trifacemarkerlist[f] : 0;
      if (marker <= 0)
      {
        const Eigen::Vector3d& p = mesh.Points[mesh.Faces[f][0]];
        throw ComputeError("Tetrahedral meshing left a boundary face without a boundary tag near " + FormatPoint(p.data()));
      }
      mesh.FaceBoundaryIds[f] = marker - 1;
    }
  }
  ReleaseFreedMemory();
  if (mesh.Faces.empty())
  {
    throw ComputeError("Tetrahedral meshing produced no boundary faces");
  }
  if (OrientFacesOutward(mesh) > 0)
  {
    throw ComputeError("Tetrahedral meshing returned boundary faces that bound no tetrahedron");
  }
  mesh.Boundaries = capped.Boundaries;
  const DroppedMeshPieces dropped = KeepInletPiece(mesh);
  progress.Report("Meshing lumen", 1.0,
    std::to_string(mesh.NumberOfTetrahedra()) + " tetrahedra" + (dropped.Pieces ? "; " + dropped.Describe() : ""));
  return mesh;
}

TetMesh DelaunayTetrahedralize(const std::vector<Eigen::Vector3d>& points)
{
  if (points.size() < 4)
  {
    throw InputError("DelaunayTetrahedralize: at least 4 points are needed (got " + std::to_string(points.size()) + ")");
  }
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points.size());
  in.pointlist = new REAL[3 * points.size()];
  for (size_t i = 0; i < points.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      in.pointlist[3 * i + k] = points[i][k];
    }
  }
  RunTetGen("zQ", in, out, TetGenProcess()); // no facets: nothing to cross
  TetMesh mesh;
  CopyTetrahedra(out, mesh);
  if (mesh.Tetrahedra.empty())
  {
    throw ComputeError("Delaunay tetrahedralization produced no tetrahedra: the points are coplanar");
  }
  // Convex hull: faces used by exactly one tetrahedron.
  std::unordered_map<FaceKey, std::array<int, 4>, FaceKeyHash> faceUse;
  faceUse.reserve(mesh.Tetrahedra.size() * 4);
  static const int faceCorners[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (const auto& tet : mesh.Tetrahedra)
  {
    for (const auto& fc : faceCorners)
    {
      auto& use = faceUse[SortedFaceKey(tet[fc[0]], tet[fc[1]], tet[fc[2]])];
      if (use[3] == 0)
      {
        use = {tet[fc[0]], tet[fc[1]], tet[fc[2]], 1};
      }
      else
      {
        ++use[3];
      }
    }
  }
  for (const auto& entry : faceUse)
  {
    if (entry.second[3] == 1)
    {
      mesh.Faces.push_back({entry.second[0], entry.second[1], entry.second[2]});
      mesh.FaceBoundaryIds.push_back(WallId);
    }
  }
  OrientFacesOutward(mesh);
  return mesh;
}

} // namespace fc
