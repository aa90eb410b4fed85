// A surface much finer than the mesh needs is coarsened before meshing:
// a Y bifurcation swept with 72 points around (2.25 times the triangles
// of the default 48) comes back at a fraction of its triangles, closed and
// manifold, every vertex within 5 % of the daughters' radius of the true
// wall; open ends keep their rims; a surface already at the mesh size is
// left as it is; and the pipeline meshes the fine Y coarsened, its
// centerline within 5 % of the radius of the true one away from the junction.
#include "BranchingPhantoms.h"
#include "FlowCenterlinePipeline.h"
#include "SurfaceCheck.h"
#include "SurfaceCoarsening.h"
#include "TestingMacros.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>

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
  return EXIT_SUCCESS;
}
