// KeepInletPiece: pieces of a lumen mesh that touch the rest only at a point
// or not at all are dropped with their faces, points renumbered; an outlet
// on a piece of its own is an error naming it.
#include "Errors.h"
#include "LumenMesher.h"
#include "MeshPieces.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <cstdio>

namespace {

// A tetrahedron with its four faces on the wall, one corner at `corner`
// (an existing point: the two pieces touch there) or at `at` when corner < 0.
void AddLooseTetrahedron(fc::TetMesh& mesh, const Eigen::Vector3d& at, int corner = -1)
{
  const int first = mesh.NumberOfPoints();
  const int a = corner >= 0 ? corner : first;
  if (corner < 0) mesh.Points.push_back(at);
  const Eigen::Vector3d base = mesh.Points[a];
  mesh.Points.push_back(base + Eigen::Vector3d(0.2, 0, 0));
  mesh.Points.push_back(base + Eigen::Vector3d(0, 0.2, 0));
  mesh.Points.push_back(base + Eigen::Vector3d(0, 0, 0.2));
  const int b = mesh.NumberOfPoints() - 3, c = b + 1, d = b + 2;
  mesh.Tetrahedra.push_back({ a, b, c, d });
  for (const std::array<int, 3>& face : { std::array<int, 3>{ a, c, b }, { a, b, d }, { a, d, c }, { b, c, d } })
  {
    mesh.Faces.push_back(face);
    mesh.FaceBoundaryIds.push_back(fc::WallId);
  }
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions([&] {
    const fc::TetMesh tube = fc::MeshLumen(fc::MakeStraightTube(1.0, 6.0).Capped);
    fc::TetMesh same = tube;
    FC_CHECK(fc::KeepInletPiece(same).Pieces == 0);
    FC_CHECK(fc::KeepInletPiece(same).Describe().empty());
    FC_CHECK(same.Tetrahedra == tube.Tetrahedra && same.Points == tube.Points && same.Faces == tube.Faces);

    // One piece apart, one touching the tube at a wall point.
    fc::TetMesh loose = tube;
    int wallPoint = loose.Faces[0][0];
    for (size_t f = 0; f < loose.Faces.size(); ++f)
    {
      if (loose.FaceBoundaryIds[f] == fc::WallId) { wallPoint = loose.Faces[f][0]; break; }
    }
    AddLooseTetrahedron(loose, Eigen::Vector3d(5, 5, 3));
    AddLooseTetrahedron(loose, Eigen::Vector3d::Zero(), wallPoint);
    const fc::DroppedMeshPieces dropped = fc::KeepInletPiece(loose);
    std::printf("%s\n", dropped.Describe().c_str());
    FC_CHECK(dropped.Pieces == 2 && dropped.Tetrahedra == 2);
    FC_CHECK_NEAR(dropped.Volume, 2 * 0.2 * 0.2 * 0.2 / 6, 1e-12);
    FC_CHECK(!dropped.Describe().empty());
    FC_CHECK(loose.NumberOfTetrahedra() == tube.NumberOfTetrahedra());
    FC_CHECK(loose.NumberOfPoints() == tube.NumberOfPoints());
    FC_CHECK(loose.Faces.size() == tube.Faces.size() && loose.FaceBoundaryIds == tube.FaceBoundaryIds);
    FC_CHECK_NEAR(loose.Volume(), tube.Volume(), 1e-9);
    for (const auto& tet : loose.Tetrahedra)
    {
      for (int p : tet) FC_CHECK(p >= 0 && p < loose.NumberOfPoints());
    }

    // An outlet cap on a piece of its own: the lumen falls apart there.
    fc::TetMesh split = tube;
    AddLooseTetrahedron(split, Eigen::Vector3d(5, 5, 3));
    split.FaceBoundaryIds.back() = fc::FirstOutletId;
    FC_CHECK_THROWS(fc::KeepInletPiece(split), fc::ComputeError);
    return EXIT_SUCCESS;
  });
}
