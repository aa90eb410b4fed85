// A surface coarser than MinimumCellsAcrossDiameter resolves (a tube of
// needles, as a decimation leaves a straight vessel) is not kept: TetGen
// refines its wall to that size, no finer, and the interior follows. Asking
// for more cells across (MinimumCellsAcrossDiameter = CellsAcrossDiameter)
// refines it to the CellsAcrossDiameter size: shorter wall edges, more cells.
#include "LumenMesher.h"
#include "TestingMacros.h"

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>

namespace {

using Triangle = std::array<vtkIdType, 3>;

vtkSmartPointer<vtkPolyData> MakeSurface(const std::vector<Eigen::Vector3d>& points, const std::vector<Triangle>& triangles)
{
  vtkNew<vtkPoints> p;
  for (const auto& x : points) p->InsertNextPoint(x.data());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : triangles) polys->InsertNextCell(3, t.data());
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(p);
  surface->SetPolys(polys);
  return surface;
}

// A cylinder of radius 1 with `rings` rings along its length: long wall
// triangles (needles, as a decimation leaves a straight vessel), caps fanned
// around their centers.
fc::CappedSurface MakeNeedleTube(int around, double length, int rings)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<Triangle> triangles;
  std::vector<int> ids;
  for (int ring = 0; ring < rings; ++ring)
    for (int i = 0; i < around; ++i)
    {
      const double a = 2 * M_PI * i / around;
      points.emplace_back(std::cos(a), std::sin(a), ring * length / (rings - 1));
    }
  points.emplace_back(0, 0, 0);
  points.emplace_back(0, 0, length);
  const vtkIdType bottom = rings * around, top = rings * around + 1;
  for (int ring = 0; ring + 1 < rings; ++ring)
    for (int i = 0; i < around; ++i)
    {
      const vtkIdType a = ring * around + i, b = ring * around + (i + 1) % around;
      const vtkIdType c = a + around, d = b + around;
      triangles.push_back({ a, b, d }); ids.push_back(fc::WallId);
      triangles.push_back({ a, d, c }); ids.push_back(fc::WallId);
    }
  const vtkIdType last = (rings - 1) * around;
  for (int i = 0; i < around; ++i)
  {
    triangles.push_back({ bottom, (i + 1) % around, i }); ids.push_back(fc::InletId);
    triangles.push_back({ top, last + i, last + (i + 1) % around }); ids.push_back(fc::FirstOutletId);
  }
  fc::CappedSurface capped;
  capped.Surface = MakeSurface(points, triangles);
  vtkNew<vtkIntArray> tags;
  tags->SetName(fc::BoundaryIdArrayName);
  for (int id : ids) tags->InsertNextValue(id);
  capped.Surface->GetCellData()->AddArray(tags);
  const double capArea = 0.5 * around * std::sin(2 * M_PI / around);
  for (int k = 0; k < 2; ++k)
  {
    fc::Boundary b;
    b.Id = k == 0 ? fc::InletId : fc::FirstOutletId;
    b.Name = k == 0 ? "inlet" : "outlet 1";
    b.Center = Eigen::Vector3d(0, 0, k * length);
    b.Normal = Eigen::Vector3d(0, 0, k == 0 ? -1 : 1);
    b.Area = capArea;
    b.Radius = std::sqrt(capArea / M_PI);
    b.RequestedPoint = b.Center;
    capped.Boundaries.push_back(b);
  }
  return capped;
}

// Longest and mean edge of the mesh's wall faces.
std::pair<double, double> WallEdges(const fc::TetMesh& mesh)
{
  double longest = 0, sum = 0;
  int count = 0;
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    if (mesh.FaceBoundaryIds[f] != fc::WallId) continue;
    for (int k = 0; k < 3; ++k)
    {
      const double length = (mesh.Points[mesh.Faces[f][k]] - mesh.Points[mesh.Faces[f][(k + 1) % 3]]).norm();
      longest = std::max(longest, length);
      sum += length;
      ++count;
    }
  }
  return { longest, sum / std::max(1, count) };
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions([&] {
    // R = 1, 10 long, wall triangles 10 long: no default keeps it.
    const fc::CappedSurface tube = MakeNeedleTube(32, 10, 2);
    fc::MeshParameters parameters; // 8 cells across, 4 to be kept
    const fc::TetMesh coarse = fc::MeshLumen(tube, parameters);
    parameters.MinimumCellsAcrossDiameter = parameters.CellsAcrossDiameter;
    const fc::TetMesh fine = fc::MeshLumen(tube, parameters);
    const auto [coarseLongest, coarseMean] = WallEdges(coarse);
    const auto [fineLongest, fineMean] = WallEdges(fine);
    std::printf("refined to 4 cells across: %d tetrahedra, wall edges mean %.3f, longest %.3f\n",
      coarse.NumberOfTetrahedra(), coarseMean, coarseLongest);
    std::printf("refined to 8 cells across: %d tetrahedra, wall edges mean %.3f, longest %.3f\n",
      fine.NumberOfTetrahedra(), fineMean, fineLongest);
    // TetGen splits a wall edge while half of it exceeds the size metric,
    // half the edge length asked for (LumenMesher.cxx): edges up to 2 R / N.
    // The local radius of this 32-gon is within 1 % of 1.
    FC_CHECK(coarseLongest <= 1.02 * 2.0 / 4);
    FC_CHECK(fineLongest <= 1.02 * 2.0 / 8);
    FC_CHECK(coarseMean > 1.15 * fineMean);
    FC_CHECK(coarse.NumberOfTetrahedra() < 0.8 * fine.NumberOfTetrahedra());
    FC_CHECK_NEAR(coarse.Volume(), fine.Volume(), 1e-9 * fine.Volume());
    return EXIT_SUCCESS;
  });
}
