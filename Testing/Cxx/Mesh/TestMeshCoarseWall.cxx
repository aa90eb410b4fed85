// A surface coarser than MinimumCellsAcrossDiameter resolves (a tube of
// needles, as a decimation leaves a straight vessel) is not kept as it is:
// its wall is remeshed to that size, no finer, and the interior follows. Asking
// for more cells across (MinimumCellsAcrossDiameter = CellsAcrossDiameter)
// refines it to the CellsAcrossDiameter size: shorter wall edges, more cells.
#include "LumenMesher.h"
#include "NeedleTube.h"
#include "TestingMacros.h"

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {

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
    const fc::CappedSurface tube = fctest::MakeNeedleTube(32, 10, 2);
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
    // The wall is remeshed to edges no longer than the size asked for,
    // 2 R / N, and then kept. The local radius of this 32-gon is within 1 %
    // of 1.
    FC_CHECK(coarseLongest <= 1.02 * 2.0 / 4);
    FC_CHECK(fineLongest <= 1.02 * 2.0 / 8);
    FC_CHECK(coarseMean > 1.15 * fineMean);
    FC_CHECK(coarse.NumberOfTetrahedra() < 0.8 * fine.NumberOfTetrahedra());
    // The remeshed wall lies on the input, its chords inside it: a circle
    // sampled every 2 R / 4 keeps 2 sin(1/2) = 0.959 of its area.
    const double prismVolume = 10 * tube.Boundaries[0].Area;
    FC_CHECK(coarse.Volume() <= prismVolume * (1 + 1e-9));
    FC_CHECK(coarse.Volume() >= 2 * std::sin(0.5) * prismVolume);
    FC_CHECK(fine.Volume() >= coarse.Volume());
    return EXIT_SUCCESS;
  });
}
