// The local vessel radius the pressure preconditioner's conductivity uses:
// on a pipe of radius 1 every point, wall and axis alike, gets about 1, and
// the axis is 1 from the wall; in a Y with daughters of radius 0.5 the
// daughters' points get about 0.5 and the parent's about 1.
#include "BranchingPhantoms.h"
#include "DualMeshOperators.h"
#include "LocalVesselRadius.h"
#include "LumenMesher.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cstdio>

namespace {

struct Range {
  double Low = HUGE_VAL, High = -HUGE_VAL;
  int Count = 0;
  void Add(double value)
  {
    this->Low = std::min(this->Low, value);
    this->High = std::max(this->High, value);
    ++this->Count;
  }
};

} // namespace

int main()
{
  const fc::TetMesh pipe = fc::MeshLumen(fc::MakeStraightTube(1.0, 8.0).Capped);
  const fc::DualMeshOperators pipeOps(pipe);
  const Eigen::SparseMatrix<double> pipeAdjacency = pipeOps.Laplacian();
  const std::vector<double> distance = fc::WallDistance(pipe, pipeAdjacency);
  const std::vector<double> radius = fc::LocalVesselRadius(pipe, pipeAdjacency);
  Range axis, all;
  for (int i = 0; i < pipe.NumberOfPoints(); ++i)
  {
    const Eigen::Vector3d& x = pipe.Points[i];
    if (x.z() > 2 && x.z() < 6)
    {
      all.Add(radius[i]);
      if (x.head<2>().norm() < 0.05)
      {
        axis.Add(distance[i]);
      }
    }
  }
  std::printf("pipe R 1: wall distance on the axis %.3f-%.3f (%d points), local radius %.3f-%.3f (%d points)\n",
    axis.Low, axis.High, axis.Count, all.Low, all.High, all.Count);
  FC_CHECK(axis.Count > 0 && axis.Low > 0.9 && axis.High < 1.1);
  FC_CHECK(all.Count > 100 && all.Low > 0.85 && all.High < 1.1);

  // A wall point whose neighbours are all on the wall (a bump's tip: a
  // tetrahedron standing on a wall face) has nothing uphill; it takes the
  // radius around it instead of 0, which would leave it no conductivity.
  {
    fc::TetMesh bumped = pipe;
    int f = 0;
    while (bumped.FaceBoundaryIds[f] != fc::WallId || bumped.Points[bumped.Faces[f][0]].z() < 3) ++f;
    const std::array<int, 3> face = bumped.Faces[f];
    const Eigen::Vector3d& a = bumped.Points[face[0]];
    const Eigen::Vector3d normal = (bumped.Points[face[1]] - a).cross(bumped.Points[face[2]] - a).normalized();
    const Eigen::Vector3d center = (a + bumped.Points[face[1]] + bumped.Points[face[2]]) / 3;
    const int tip = bumped.NumberOfPoints();
    bumped.Points.push_back(center + 0.05 * normal); // faces point out of the lumen
    bumped.Tetrahedra.push_back({ face[0], face[1], face[2], tip });
    bumped.Faces[f] = { face[0], face[1], tip };
    bumped.Faces.push_back({ face[1], face[2], tip });
    bumped.Faces.push_back({ face[2], face[0], tip });
    bumped.FaceBoundaryIds.push_back(fc::WallId);
    bumped.FaceBoundaryIds.push_back(fc::WallId);
    FC_CHECK(bumped.TetrahedronVolume(bumped.NumberOfTetrahedra() - 1) > 0);
    const fc::DualMeshOperators bumpedOps(bumped);
    const std::vector<double> bumpedRadius = fc::LocalVesselRadius(bumped, bumpedOps.Laplacian());
    std::printf("bump tip on the pipe wall: local radius %.3f\n", bumpedRadius[tip]);
    FC_CHECK(bumpedRadius[tip] > 0.85 && bumpedRadius[tip] < 1.1);
  }

  // Daughters at +-30 degrees from the junction (0, 0, 6), 6 long.
  const fc::TetMesh y = fc::MeshLumen(fc::MakeYBifurcation(1.0, 0.5, M_PI / 3, 6.0, 6.0).Capped);
  const fc::DualMeshOperators yOps(y);
  const std::vector<double> yRadius = fc::LocalVesselRadius(y, yOps.Laplacian());
  Range parent, daughters;
  for (int i = 0; i < y.NumberOfPoints(); ++i)
  {
    const double z = y.Points[i].z();
    if (z > 1 && z < 4.5)
    {
      parent.Add(yRadius[i]);
    }
    else if (z > 8.5 && z < 10.5)
    {
      daughters.Add(yRadius[i]);
    }
  }
  std::printf("Y: parent R 1: %.3f-%.3f (%d points); daughters R 0.5: %.3f-%.3f (%d points)\n", parent.Low,
    parent.High, parent.Count, daughters.Low, daughters.High, daughters.Count);
  FC_CHECK(parent.Count > 100 && parent.Low > 0.85 && parent.High < 1.1);
  FC_CHECK(daughters.Count > 100 && daughters.Low > 0.4 && daughters.High < 0.6);
  return EXIT_SUCCESS;
}
