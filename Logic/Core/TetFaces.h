#pragma once
// The faces of a tetrahedral mesh: those two tetrahedra share, and those of
// only one (the mesh boundary). Found by bucketing the faces by their lowest
// point, without a hash map (aorta, 164k tets: the centerline stage
// 0.45-0.50 -> 0.37-0.39 s, measured).
#include "TetMesh.h"

#include <array>
#include <vector>

namespace fc {

struct TetFaces {
  struct Shared {
    int T, U;                      // the two tetrahedra
    std::array<int, 3> Vertices;   // ascending point ids
  };
  struct Single {
    int T;
    std::array<int, 3> Vertices;   // ascending point ids
  };
  std::vector<Shared> Interior; // ordered by lowest point, then by T
  std::vector<Single> Boundary; // same order
};

TetFaces FindTetFaces(const TetMesh& mesh);

} // namespace fc
