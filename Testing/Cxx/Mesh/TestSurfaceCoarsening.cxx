// A surface much finer than the mesh needs is coarsened before meshing:
// a Y bifurcation swept with 72 points around (2.25 times the triangles
// of the default 48) comes back at a fraction of its triangles, closed and
// manifold, every vertex within 5 % of the daughters' radius of the true
// wall; open ends keep their rims; a surface already at the mesh size is
// left as it is; and the pipeline meshes the fine Y coarsened, its
// centerline within 5 % of the radius of the true one away from the junction.
// A decimation that would leave triangles as long as the vessel is refused.
#include "BoundaryCutter.h"
#include "BranchingPhantoms.h"
#include "FlowCenterlinePipeline.h"
#include "MarchingCubesPhantoms.h"
#include "SurfaceCheck.h"
#include "SurfaceCoarsening.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkLinearSubdivisionFilter.h>
#include <vtkNew.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

// The wall of a capped phantom alone: open at its three ends.
vtkSmartPointer<vtkPolyData> OpenEnds(const fc::Phantom& phantom)
{
  vtkPolyData* capped = phantom.Capped.Surface;
  vtkDataArray* tags = capped->GetCellData()->GetArray(fc::BoundaryIdArrayName);
  vtkNew<vtkCellArray> wall;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < capped->GetNumberOfCells(); ++c)
  {
    if (static_cast<int>(tags->GetTuple1(c)) == fc::WallId)
    {
      capped->GetCellPoints(c, npts, pts);
      wall->InsertNextCell(npts, pts);
    }
  }
  auto open = vtkSmartPointer<vtkPolyData>::New();
  open->SetPoints(capped->GetPoints());
  open->SetPolys(wall);
  return open;
}

// Mean distance of the centerline points from the true centerline, more
// than 2 parent radii from the junction at (0, 0, 6).
double MeanCenterlineError(const fc::PipelineResult& result, const fc::Phantom& phantom)
{
  double sum = 0;
  int count = 0;
  for (const auto& branch : result.Centerline.Branches)
  {
    for (const Eigen::Vector3d& p : branch.Points)
    {
      if ((p - Eigen::Vector3d(0, 0, 6)).norm() > 2)
      {
        sum += phantom.DistanceToTrueCenterline(p);
        ++count;
      }
    }
  }
  return count > 0 ? sum / count : HUGE_VAL;
}

// The smallest twice the triangle area over its longest edge squared, and the
// shortest edge.
void WorstTriangle(vtkPolyData* surface, double& flatness, double& shortest)
{
  flatness = shortest = HUGE_VAL;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    Eigen::Vector3d p[3];
    for (int i = 0; i < 3; ++i) surface->GetPoint(pts[i], p[i].data());
    const double edges[3] = { (p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm() };
    const double longest = std::max({ edges[0], edges[1], edges[2] });
    flatness = std::min(flatness, (p[1] - p[0]).cross(p[2] - p[0]).norm() / (longest * longest));
    shortest = std::min({ shortest, edges[0], edges[1], edges[2] });
  }
}

} // namespace

int main()
{
  const double daughterRadius = 0.8;
  const fc::Phantom fine = fc::MakeYBifurcation(1.0, daughterRadius, M_PI / 3, 6.0, 6.0, 72);
  fc::MeshParameters mesh;
  mesh.CellsAcrossDiameter = 6; // coarse, for a fast test
  const vtkSmartPointer<vtkPolyData> coarse = fc::CoarsenFineSurface(fine.ClosedSurface, fine.Capped, mesh);
  FC_CHECK(coarse);
  const fc::SurfaceDefects defects = fc::AnalyseSurface(coarse);
  double worst = 0;
  for (vtkIdType p = 0; p < coarse->GetNumberOfPoints(); ++p)
  {
    Eigen::Vector3d x;
    coarse->GetPoint(p, x.data());
    // Away from the cap rims and the junction, where the distance to the
    // centerline is not the distance to the wall.
    if (x.z() > 1 && (x.z() < 5 || x.z() > 8) && x.z() < 10)
    {
      worst = std::max(worst, std::fabs(fine.DistanceToTrueCenterline(x) - fine.TrueRadiusAt(x)));
    }
  }
  std::printf("fine Y: %lld triangles -> %lld; off the true wall by up to %.4f mm\n",
    (long long)fine.ClosedSurface->GetNumberOfPolys(), (long long)defects.NumberOfTriangles, worst);
  FC_CHECK(defects.NumberOfTriangles < fine.ClosedSurface->GetNumberOfPolys() / 3);
  FC_CHECK(defects.IsClosedManifoldSingleComponent() && defects.NumberOfInconsistentEdges == 0);
  FC_CHECK(worst <= 0.05 * daughterRadius);

  // Open ends: as many rims, still open.
  const vtkSmartPointer<vtkPolyData> open = OpenEnds(fine);
  const vtkSmartPointer<vtkPolyData> coarseOpen = fc::CoarsenFineSurface(open, fine.Capped, mesh);
  FC_CHECK(coarseOpen);
  std::printf("open fine Y: %lld triangles -> %lld, %zu rims\n", (long long)open->GetNumberOfPolys(),
    (long long)coarseOpen->GetNumberOfPolys(), fc::FindOpenRims(coarseOpen).size());
  FC_CHECK(coarseOpen->GetNumberOfPolys() < open->GetNumberOfPolys() / 3);
  FC_CHECK(fc::FindOpenRims(coarseOpen).size() == 3);

  // A subdivided model (16 coplanar triangles for each of the original's):
  // the decimation left points within float precision of each other on such
  // a coronary (a triangle of no area, on which TetGen crashed); they are
  // merged. Every triangle keeps some area and no edge is shorter than a
  // thousandth of the thinnest radius.
  const fc::Phantom plainY = fc::MakeYBifurcation(1.0, daughterRadius, M_PI / 3, 6.0, 6.0, 48);
  vtkNew<vtkLinearSubdivisionFilter> subdivide;
  subdivide->SetInputData(plainY.ClosedSurface);
  subdivide->SetNumberOfSubdivisions(1);
  subdivide->Update();
  const fc::CappedSurface subdividedCapped = fc::CutAndCapBoundaries(subdivide->GetOutput(), plainY.Endpoints);
  const vtkSmartPointer<vtkPolyData> coarseSubdivided = fc::CoarsenFineSurface(subdivide->GetOutput(), subdividedCapped, mesh);
  FC_CHECK(coarseSubdivided);
  double flatness, shortest;
  WorstTriangle(coarseSubdivided, flatness, shortest);
  std::printf("subdivided Y: %lld triangles -> %lld; worst 2 x triangle area / longest edge^2 %.3g, shortest edge %.3g mm\n",
    (long long)subdivide->GetOutput()->GetNumberOfPolys(), (long long)coarseSubdivided->GetNumberOfPolys(), flatness, shortest);
  FC_CHECK(flatness > 1e-10);
  FC_CHECK(shortest > 1e-3 * daughterRadius);

  // At about the mesh size already: left alone.
  const fc::Phantom plain = fc::MakeYBifurcation(1.0, daughterRadius, M_PI / 3, 6.0, 6.0, 24);
  FC_CHECK(!fc::CoarsenFineSurface(plain.ClosedSurface, plain.Capped, mesh));

  // The pipeline meshes the coarsened surface, and its centerline moves no
  // more than the surface may: 5 % of the radius (measured: 1.8 %, against
  // 0.03 % for the fine surface meshed as it is, at twice the tetrahedra).
  fc::PipelineParameters parameters;
  parameters.Endpoints = fine.Endpoints;
  parameters.Mesh = mesh;
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult run = pipeline.Run(fine.ClosedSurface, parameters);
  const double error = MeanCenterlineError(run, fine);
  std::printf("pipeline: capped surface %lld triangles, %d tetrahedra, centerline mean error %.4f mm\n",
    (long long)run.Capped.Surface->GetNumberOfPolys(), run.Mesh.NumberOfTetrahedra(), error);
  FC_CHECK(run.Capped.Surface->GetNumberOfPolys() < fine.ClosedSurface->GetNumberOfPolys() / 3);
  FC_CHECK(error < 0.05 * daughterRadius);

  // A straight marching-cubes tube, as a segmentation gives it: decimated,
  // its triangles would run the tube's whole length, and TetGen would leave
  // slivers along the wall with that edge (a tube coarsened for 4 cells
  // across then lost every isobar). The decimation is refused: the mesh has
  // no edge longer than the diameter, and the centerline is on the axis
  // (MeanCenterlineError leaves out the middle 4 mm, the Y's junction), at 6
  // and at the default 4 minimum cells across.
  fc::MarchingCubesOptions grid;
  grid.Spacing = 0.125;
  const fc::MarchingCubesPhantom tube = fc::MakeMarchingCubesPhantom(fc::MakeStraightTube(1.0, 12.0, 24), grid);
  for (const double minimumCells : { 6.0, 4.0 })
  {
    fc::PipelineParameters straight;
    straight.Endpoints = tube.Vessel.Endpoints;
    straight.Mesh.MinimumCellsAcrossDiameter = minimumCells;
    const fc::PipelineResult tubeRun = pipeline.Run(tube.Vessel.ClosedSurface, straight);
    double longest = 0;
    for (const auto& tet : tubeRun.Mesh.Tetrahedra)
    {
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          longest = std::max(longest, (tubeRun.Mesh.Points[tet[i]] - tubeRun.Mesh.Points[tet[j]]).norm());
    }
    const double tubeError = MeanCenterlineError(tubeRun, tube.Vessel);
    std::printf("marching-cubes tube, %lld triangles, minimum %.0f cells across: %d tetrahedra, longest edge %.3f mm, "
                "centerline mean error %.4f mm\n",
      (long long)tube.Vessel.ClosedSurface->GetNumberOfPolys(), minimumCells, tubeRun.Mesh.NumberOfTetrahedra(), longest,
      tubeError);
    FC_CHECK(longest < 2.0);
    FC_CHECK(tubeError < 0.01);
  }
  return EXIT_SUCCESS;
}
