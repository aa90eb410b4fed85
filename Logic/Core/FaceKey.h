#pragma once
// A triangle of mesh point indices, independent of corner order: the key
// under which the tetrahedra sharing a face find each other.
#include <algorithm>
#include <cstddef>

namespace fc {

struct FaceKey {
  int A, B, C; // ascending
  bool operator==(const FaceKey& o) const { return this->A == o.A && this->B == o.B && this->C == o.C; }
};

struct FaceKeyHash {
  size_t operator()(const FaceKey& k) const
  {
    return (static_cast<size_t>(k.A) * 73856093u) ^ (static_cast<size_t>(k.B) * 19349663u) ^
      (static_cast<size_t>(k.C) * 83492791u);
  }
};

inline FaceKey SortedFaceKey(int a, int b, int c)
{
  int v[3] = { a, b, c };
  std::sort(v, v + 3);
  return { v[0], v[1], v[2] };
}

} // namespace fc
