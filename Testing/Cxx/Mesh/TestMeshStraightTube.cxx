// Lumen mesh of the straight-tube phantom: volume, tags, orientation, size.
#include "LumenMesher.h"
#include "Errors.h"
#include "SurfaceChecks.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <Eigen/Geometry>
#include <map>

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

namespace {
// Divergence theorem: the outward boundary faces enclose the mesh volume.
double VolumeEnclosedByFaces(const fc::TetMesh& mesh)
{
  double volume = 0;
  for (const auto& f : mesh.Faces)
  {
    volume += mesh.Points[f[0]].dot(mesh.Points[f[1]].cross(mesh.Points[f[2]])) / 6.0;
  }
  return volume;
}
} // namespace

int main()
{
  const double radius = 1.0, length = 10.0;
  const fc::Phantom phantom = fc::MakeStraightTube(radius, length);
  const fc::TetMesh mesh = fc::MeshLumen(phantom.Capped);
  std::printf("straight tube R=1 L=10: %d points, %d tetrahedra, %zu boundary faces\n", mesh.NumberOfPoints(),
    mesh.NumberOfTetrahedra(), mesh.Faces.size());

  FC_CHECK(mesh.NumberOfTetrahedra() > 0);
  double minVolume = 1e300;
  for (int t = 0; t < mesh.NumberOfTetrahedra(); ++t)
  {
    minVolume = std::min(minVolume, mesh.TetrahedronVolume(t));
  }
  FC_CHECK(minVolume > 0);
  const double surfaceVolume = fctest::CheckSurface(phantom.Capped.Surface).SignedVolume;
  FC_CHECK_NEAR(mesh.Volume(), surfaceVolume, 0.005 * surfaceVolume);
  FC_CHECK_NEAR(VolumeEnclosedByFaces(mesh), mesh.Volume(), 1e-6 * surfaceVolume);

  // Every face tagged with a known id; caps keep their areas.
  FC_CHECK(mesh.FaceBoundaryIds.size() == mesh.Faces.size());
  std::map<int, int> faceCount;
  for (int id : mesh.FaceBoundaryIds)
  {
    faceCount[id]++;
  }
  FC_CHECK(faceCount.size() == 3);
  FC_CHECK(faceCount.count(fc::WallId) && faceCount.count(fc::InletId) && faceCount.count(fc::FirstOutletId));
  FC_CHECK(mesh.Boundaries.size() == 2);
  for (const fc::Boundary& b : phantom.Capped.Boundaries)
  {
    FC_CHECK_NEAR(mesh.BoundaryArea(b.Id), b.Area, 1e-6 * b.Area);
  }
  // Outward normals of the caps.
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    const auto& face = mesh.Faces[f];
    const Eigen::Vector3d n =
      (mesh.Points[face[1]] - mesh.Points[face[0]]).cross(mesh.Points[face[2]] - mesh.Points[face[0]]);
    if (mesh.FaceBoundaryIds[f] == fc::InletId)
    {
      FC_CHECK(n.z() < 0);
    }
    if (mesh.FaceBoundaryIds[f] == fc::FirstOutletId)
    {
      FC_CHECK(n.z() > 0);
    }
  }

  // At least 6 cells across the diameter: edges near the axis are <= 2R / 6.
  double longestAxialEdge = 0;
  for (const auto& tet : mesh.Tetrahedra)
  {
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        const Eigen::Vector3d& a = mesh.Points[tet[i]];
        const Eigen::Vector3d& b = mesh.Points[tet[j]];
        if (a.head<2>().norm() < 0.5 * radius && b.head<2>().norm() < 0.5 * radius)
        {
          longestAxialEdge = std::max(longestAxialEdge, (a - b).norm());
        }
      }
    }
  }
  std::printf("longest edge near the axis: %.3f (diameter / %.1f)\n", longestAxialEdge, 2 * radius / longestAxialEdge);
  FC_CHECK(longestAxialEdge <= 2 * radius / 6);

  // A finer request gives more cells.
  fc::MeshParameters fine;
  fine.CellsAcrossDiameter = 14;
  const fc::TetMesh fineMesh = fc::MeshLumen(fc::MakeStraightTube(radius, 2.0).Capped, fine);
  const fc::TetMesh coarseMesh = fc::MeshLumen(fc::MakeStraightTube(radius, 2.0).Capped);
  std::printf("L=2: %d tetrahedra at %g cells across (the default), %d at 14\n", coarseMesh.NumberOfTetrahedra(),
    fc::MeshParameters().CellsAcrossDiameter,
    fineMesh.NumberOfTetrahedra());
  FC_CHECK(fineMesh.NumberOfTetrahedra() > coarseMesh.NumberOfTetrahedra());

  // Bad input.
  fc::CappedSurface untagged;
  untagged.Surface = phantom.ClosedSurface;
  FC_CHECK_THROWS(fc::MeshLumen(untagged), fc::InputError);
  fc::CappedSurface empty;
  FC_CHECK_THROWS(fc::MeshLumen(empty), fc::InputError);
  // Two crossing tubes in one surface: TetGen reports a self-intersection.
  const fc::Phantom other = fc::MakeStraightTube(radius, length);
  vtkNew<vtkTransform> shift;
  shift->Translate(0.5, 0, 0.3);
  shift->RotateY(20);
  vtkNew<vtkTransformPolyDataFilter> moved;
  moved->SetInputData(other.Capped.Surface);
  moved->SetTransform(shift);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(phantom.Capped.Surface);
  append->AddInputConnection(moved->GetOutputPort());
  append->Update();
  fc::CappedSurface crossing;
  crossing.Surface = append->GetOutput();
  crossing.Boundaries = phantom.Capped.Boundaries;
  FC_CHECK_THROWS(fc::MeshLumen(crossing), fc::ComputeError);
  return EXIT_SUCCESS;
}
