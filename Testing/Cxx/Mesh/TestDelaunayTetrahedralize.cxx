// Delaunay tetrahedralization of a point cloud: fills the convex hull.
#include "Errors.h"
#include "LumenMesher.h"
#include "TestingMacros.h"

#include <Eigen/Geometry>
#include <random>

int main()
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i)
  {
    points.emplace_back(i & 1 ? 2.0 : 0.0, i & 2 ? 3.0 : 0.0, i & 4 ? 1.0 : 0.0);
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.05, 0.95);
  for (int i = 0; i < 500; ++i)
  {
    points.emplace_back(2 * unit(random), 3 * unit(random), unit(random));
  }
  const fc::TetMesh mesh = fc::DelaunayTetrahedralize(points);
  std::printf("%d points -> %d tetrahedra, %zu hull faces\n", mesh.NumberOfPoints(), mesh.NumberOfTetrahedra(),
    mesh.Faces.size());
  FC_CHECK(mesh.NumberOfPoints() == static_cast<int>(points.size()));
  FC_CHECK_NEAR(mesh.Volume(), 6.0, 1e-9);
  for (int t = 0; t < mesh.NumberOfTetrahedra(); ++t)
  {
    FC_CHECK(mesh.TetrahedronVolume(t) > 0);
  }
  double enclosed = 0;
  for (const auto& f : mesh.Faces)
  {
    enclosed += mesh.Points[f[0]].dot(mesh.Points[f[1]].cross(mesh.Points[f[2]])) / 6.0;
  }
  FC_CHECK_NEAR(enclosed, 6.0, 1e-9);
  FC_CHECK_THROWS(fc::DelaunayTetrahedralize({Eigen::Vector3d::Zero()}), fc::InputError);
  return EXIT_SUCCESS;
}
