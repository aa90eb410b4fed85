// Issue 13: what PrepareSurface makes of surfaces that touch themselves in
// the degenerate ways real files do, and that a noisy marching-cubes vessel
// comes through it closed, manifold and free of self-intersections.
//  - a flap (a triangle and its reverse on one edge of a sphere: the edge is
//    shared by four triangles) cancels; repeated facets, either way round,
//    leave one triangle;
//  - the 70 % stenosis of PipelineFlatEndsTest with wall noise of 6 % of R on
//    a 0.05 R grid: merging points within 1e-6 of the diagonal folded its
//    sub-micron triangles into a flap ("the surface is not manifold") and,
//    the flap removed, into crossing triangles;
//  - the same at 45 degrees to the grid with 7 % noise, ends found with no
//    endpoints given: the inlet's sharp tip (its ring 0.36 R) was searched
//    too narrowly for the flat face beside it, and the end put on the tip.
#include "BoundaryCutter.h"
#include "CappedSurfaceChecks.h"
#include "MarchingCubesPhantoms.h"
#include "SelfIntersections.h"
#include "SurfaceCheck.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"
#include "VesselInput.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(5);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  return fc::PrepareSurface(sphere->GetOutput(), "sphere");
}

// The sphere's triangles, then `extra` ones on its points (and one new point).
vtkSmartPointer<vtkPolyData> WithExtraTriangles(vtkPolyData* sphere, const std::vector<std::array<vtkIdType, 3>>& extra)
{
  vtkNew<vtkPoints> points;
  points->DeepCopy(sphere->GetPoints());
  vtkNew<vtkCellArray> cells;
  cells->DeepCopy(sphere->GetPolys());
  for (const std::array<vtkIdType, 3>& t : extra) cells->InsertNextCell(3, t.data());
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(points);
  surface->SetPolys(cells);
  return surface;
}

int CheckSameSphere(vtkPolyData* prepared, vtkIdType triangles, const char* what)
{
  const fc::SurfaceDefects defects = fc::AnalyseSurface(prepared);
  std::printf("%s: %lld triangles (sphere %lld), %d edges shared by more than two\n", what,
    static_cast<long long>(prepared->GetNumberOfPolys()), static_cast<long long>(triangles),
    defects.NumberOfNonManifoldEdges);
  FC_CHECK(prepared->GetNumberOfPolys() == triangles);
  FC_CHECK(defects.IsClosedManifoldSingleComponent());
  FC_CHECK(defects.NumberOfInconsistentEdges == 0);
  return EXIT_SUCCESS;
}

int Flaps()
{
  const vtkSmartPointer<vtkPolyData> sphere = Sphere();
  const vtkIdType n = sphere->GetNumberOfPolys();
  vtkIdType npts;
  const vtkIdType* t;
  sphere->GetPolys()->GetCellAtId(7, npts, t);
  FC_CHECK(npts == 3);

  // A flap on edge (t0, t1): a point beside the edge's middle, and the
  // triangle to it both ways round.
  vtkSmartPointer<vtkPolyData> flap = WithExtraTriangles(sphere, {});
  double a[3], b[3];
  flap->GetPoint(t[0], a);
  flap->GetPoint(t[1], b);
  const vtkIdType c = flap->GetPoints()->InsertNextPoint(
    0.5 * (a[0] + b[0]) + 1e-4, 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]));
  vtkNew<vtkCellArray> cells;
  cells->DeepCopy(flap->GetPolys());
  const vtkIdType up[3] = { t[0], t[1], c }, down[3] = { t[1], t[0], c };
  cells->InsertNextCell(3, up);
  cells->InsertNextCell(3, down);
  flap->SetPolys(cells);
  FC_CHECK(fc::AnalyseSurface(flap).NumberOfNonManifoldEdges == 1);
  if (CheckSameSphere(fc::PrepareSurface(flap, "sphere with a flap"), n, "flap") != EXIT_SUCCESS) return EXIT_FAILURE;

  // A facet written three times: twice as it is, once reversed.
  const vtkSmartPointer<vtkPolyData> repeated =
    WithExtraTriangles(sphere, { { t[0], t[1], t[2] }, { t[2], t[1], t[0] }, { t[1], t[2], t[0] } });
  if (CheckSameSphere(fc::PrepareSurface(repeated, "sphere with repeated facets"), n, "repeated facets") != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

fc::MarchingCubesPhantom NoisyStenosis(double angle, double noise)
{
  const fc::Phantom source = fc::MakeStenosisTube(1.0, 12.0, 0.7, 4.0, 24);
  fc::MarchingCubesOptions options;
  options.Spacing = 0.05;
  options.Rotation = fc::RotationDegrees(angle, Eigen::Vector3d(0.3, 1.0, 0.2));
  options.NoiseSigma = noise;
  options.Seed = 13;
  return fc::MakeMarchingCubesPhantom(source, options);
}

int NoisyMarchingCubesStenosis()
{
  const fc::MarchingCubesPhantom mc = NoisyStenosis(0, 0.06);
  fc::VesselInputOptions inputOptions;
  inputOptions.Inlet = mc.Vessel.Endpoints.front();
  inputOptions.Outlets.assign(mc.Vessel.Endpoints.begin() + 1, mc.Vessel.Endpoints.end());
  const fc::VesselInput input = fc::ResolveEndpoints(mc.Vessel.ClosedSurface, inputOptions, "noisy stenosis");
  const fc::SurfaceDefects defects = fc::AnalyseSurface(input.Surface);
  std::printf("noisy stenosis: %lld triangles, %d non-manifold edges, %d boundary edges, %d components\n",
    static_cast<long long>(input.Surface->GetNumberOfPolys()), defects.NumberOfNonManifoldEdges,
    defects.NumberOfBoundaryEdges, defects.NumberOfComponents);
  FC_CHECK(defects.IsClosedManifoldSingleComponent());
  const fc::CappedSurface capped = fc::CutAndCapBoundaries(input.Surface, input.Endpoints);
  FC_CHECK(fctest::CheckCappedSurface(capped, input.Endpoints.size(), nullptr) == EXIT_SUCCESS);
  const std::vector<fc::TriangleIntersection> crossings = fc::FindSelfIntersections(capped.Surface, 10);
  std::printf("  capped: %zu pairs of crossing triangles\n", crossings.size());
  FC_CHECK(crossings.empty());
  return EXIT_SUCCESS;
}

int EndsOfObliqueNoisyStenosis()
{
  const fc::MarchingCubesPhantom mc = NoisyStenosis(45, 0.07);
  const double R = mc.Vessel.NominalRadius;
  fc::VesselInputOptions inputOptions;
  inputOptions.AutoEndpoints = true;
  const fc::VesselInput input = fc::ResolveEndpoints(mc.Vessel.ClosedSurface, inputOptions, "oblique noisy stenosis");
  FC_CHECK(input.Endpoints.size() == mc.Vessel.Endpoints.size());
  for (const Eigen::Vector3d& q : input.Endpoints)
  {
    size_t k = 0;
    for (size_t j = 1; j < mc.Vessel.Endpoints.size(); ++j)
    {
      if ((mc.Vessel.Endpoints[j] - q).norm() < (mc.Vessel.Endpoints[k] - q).norm()) k = j;
    }
    const double toPlane = std::fabs((q - mc.Vessel.Endpoints[k]).dot(mc.EndNormals[k]));
    const double toCentre = (q - mc.Vessel.Endpoints[k]).norm();
    std::printf("oblique noisy stenosis: found end %.3f R off end %zu's plane, %.3f R from its centre\n", toPlane / R, k,
      toCentre / R);
    FC_CHECK(toPlane <= 1e-3 * R);
    FC_CHECK(toCentre <= 1.0 * R);
  }
  const fc::CappedSurface capped = fc::CutAndCapBoundaries(input.Surface, input.Endpoints);
  FC_CHECK(fctest::CheckCappedSurface(capped, input.Endpoints.size(), nullptr) == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions([] {
    FC_CHECK(Flaps() == EXIT_SUCCESS);
    FC_CHECK(NoisyMarchingCubesStenosis() == EXIT_SUCCESS);
    FC_CHECK(EndsOfObliqueNoisyStenosis() == EXIT_SUCCESS);
    return EXIT_SUCCESS;
  });
}
