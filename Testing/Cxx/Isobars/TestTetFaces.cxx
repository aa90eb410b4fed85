// FindTetFaces: the faces two tetrahedra share and the boundary faces, checked
// against a plain map of every face on a synthetic vessel mesh.
#include "TestingMacros.h"
#include "TetFaces.h"
#include "Isobars/SyntheticVesselMesh.h"

#include <algorithm>
#include <map>

namespace {

std::array<int, 3> Sorted(int a, int b, int c)
{
  std::array<int, 3> v = { a, b, c };
  std::sort(v.begin(), v.end());
  return v;
}

bool HasFace(const fc::TetMesh& mesh, int t, const std::array<int, 3>& face)
{
  const auto& tet = mesh.Tetrahedra[t];
  for (int v : face)
  {
    if (std::find(tet.begin(), tet.end(), v) == tet.end())
    {
      return false;
    }
  }
  return true;
}

} // namespace

int TestTetFaces()
{
  // Two tetrahedra on either side of the triangle (1, 2, 3).
  fc::TetMesh pair;
  pair.Points = { { 0, 0, -1 }, { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  pair.Tetrahedra = { { 0, 1, 3, 2 }, { 4, 1, 2, 3 } };
  fc::TetFaces faces = fc::FindTetFaces(pair);
  FC_CHECK(faces.Interior.size() == 1);
  FC_CHECK(faces.Boundary.size() == 6);
  FC_CHECK(faces.Interior[0].Vertices == (std::array<int, 3>{ 1, 2, 3 }));
  FC_CHECK(faces.Interior[0].T == 0 && faces.Interior[0].U == 1);

  // A third tetrahedron on the same face (not a manifold): two of them pair,
  // the third keeps it as a single face.
  pair.Points.push_back({ 0.3, 0.3, 2 });
  pair.Tetrahedra.push_back({ 5, 1, 2, 3 });
  faces = fc::FindTetFaces(pair);
  FC_CHECK(faces.Interior.size() == 1);
  FC_CHECK(faces.Boundary.size() == 10);

  // Against a map of every face on a vessel mesh.
  const fctest::SyntheticVessel torus = fctest::HalfTorus(1.0, 4.0, 6, 48);
  const fc::TetMesh& mesh = torus.Mesh;
  std::map<std::array<int, 3>, int> uses;
  for (const auto& tet : mesh.Tetrahedra)
  {
    ++uses[Sorted(tet[1], tet[2], tet[3])];
    ++uses[Sorted(tet[0], tet[2], tet[3])];
    ++uses[Sorted(tet[0], tet[1], tet[3])];
    ++uses[Sorted(tet[0], tet[1], tet[2])];
  }
  size_t shared = 0, single = 0;
  for (const auto& entry : uses)
  {
    FC_CHECK(entry.second == 1 || entry.second == 2);
    (entry.second == 2 ? shared : single) += 1;
  }
  faces = fc::FindTetFaces(mesh);
  FC_CHECK(faces.Interior.size() == shared);
  FC_CHECK(faces.Boundary.size() == single);
  for (const auto& face : faces.Interior)
  {
    FC_CHECK(uses.at(face.Vertices) == 2);
    FC_CHECK(face.T != face.U);
    FC_CHECK(HasFace(mesh, face.T, face.Vertices) && HasFace(mesh, face.U, face.Vertices));
  }
  for (const auto& face : faces.Boundary)
  {
    FC_CHECK(uses.at(face.Vertices) == 1);
    FC_CHECK(HasFace(mesh, face.T, face.Vertices));
  }
  FC_CHECK(faces.Boundary.size() > 0 && faces.Interior.size() > faces.Boundary.size());
  return EXIT_SUCCESS;
}

int main()
{
  return fctest::RunReportingExceptions(TestTetFaces);
}
