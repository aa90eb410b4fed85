#include "TetFaces.h"

#include <algorithm>

namespace fc {

TetFaces FindTetFaces(const TetMesh& mesh)
{
  const int tetCount = mesh.NumberOfTetrahedra();
  const int pointCount = mesh.NumberOfPoints();
  static const int corners[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
  struct Face {
    int B, C, T; // the two higher points, the tetrahedron
  };
  auto sorted = [&](int t, int f) {
    const auto& tet = mesh.Tetrahedra[t];
    std::array<int, 3> v = { tet[corners[f][0]], tet[corners[f][1]], tet[corners[f][2]] };
    std::sort(v.begin(), v.end());
    return v;
  };
  // Counting sort of the faces by their lowest point.
  std::vector<int> start(pointCount + 1, 0);
  for (int t = 0; t < tetCount; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      ++start[sorted(t, f)[0] + 1];
    }
  }
  for (int p = 0; p < pointCount; ++p)
  {
    start[p + 1] += start[p];
  }
  std::vector<Face> faces(start.back());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int t = 0; t < tetCount; ++t)
    {
      for (int f = 0; f < 4; ++f)
      {
        const std::array<int, 3> v = sorted(t, f);
        faces[fill[v[0]]++] = { v[1], v[2], t };
      }
    }
  }
  // Within a bucket (a few dozen faces) pair equal faces; a face found a
  // third time stays single, as a hash map keyed by the face would leave it.
  TetFaces result;
  result.Interior.reserve(2 * static_cast<size_t>(tetCount) + 16);
  std::vector<char> paired;
  for (int a = 0; a < pointCount; ++a)
  {
    const int first = start[a], count = start[a + 1] - start[a];
    paired.assign(count, 0);
    for (int i = 0; i < count; ++i)
    {
      if (paired[i])
      {
        continue;
      }
      const Face& fi = faces[first + i];
      for (int j = i + 1; j < count; ++j)
      {
        const Face& fj = faces[first + j];
        if (!paired[j] && fj.B == fi.B && fj.C == fi.C)
        {
          paired[i] = paired[j] = 1;
          result.Interior.push_back({ fi.T, fj.T, { a, fi.B, fi.C } });
          break;
        }
      }
      if (!paired[i])
      {
        result.Boundary.push_back({ fi.T, { a, fi.B, fi.C } });
      }
    }
  }
  return result;
}

} // namespace fc
