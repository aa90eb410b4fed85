#pragma once
// Union-find with path halving. The smaller index becomes the root, so the
// sets' representatives, and whatever is numbered from them, do not depend
// on the order of the joins.
#include <algorithm>
#include <numeric>
#include <vector>

namespace fc {

struct DisjointSets {
  std::vector<int> Parent;

  DisjointSets() = default;
  explicit DisjointSets(size_t n) : Parent(n) { std::iota(this->Parent.begin(), this->Parent.end(), 0); }

  int Find(int i)
  {
    while (this->Parent[i] != i)
    {
      this->Parent[i] = this->Parent[this->Parent[i]];
      i = this->Parent[i];
    }
    return i;
  }
  // Joins the sets of a and b; returns the root of the joined set.
  int Join(int a, int b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
    {
      this->Parent[std::max(a, b)] = std::min(a, b);
    }
    return std::min(a, b);
  }
};

} // namespace fc
