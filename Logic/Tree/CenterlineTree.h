#pragma once
// The directed tree of isobar-piece centers (paper 3.4), rooted at the inlet,
// before it is turned into splines.
#include <Eigen/Core>
#include <vector>

namespace fc {

struct CenterlineTreeNode {
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  double Pressure = 0;
  double Radius = 0;     // equivalent radius of the piece, or the cap radius
  int Piece = -1;        // IsobarSet piece index; -1 for a cap center
  int BoundaryId = -1;   // inlet/outlet id for a cap node or a leaf that reaches an outlet
  int Parent = -1;
  std::vector<int> Children;
};

struct CenterlineTree {
  std::vector<CenterlineTreeNode> Nodes;
  int Root = -1;         // other nodes with Parent == -1 are orphans (not linked to the inlet)

  // Keeps the nodes flagged in `keep` (renumbered, order preserved); links to
  // dropped nodes are cut. A dropped root makes Root -1.
  void Compact(const std::vector<char>& keep);
  // Removes node `n` with one parent and one child, linking them directly.
  void Bypass(int n);
};

// One branch segment of the tree: node ids from its first node (the root or
// a bifurcation node) to its last (a bifurcation node or a leaf).
struct TreeBranch {
  std::vector<int> Nodes;
  int Parent = -1;
  std::vector<int> Children;
  int EndBoundaryId = -1;
};

// Branches in depth-first order (a parent before its children). A bifurcation
// node is the last node of its parent branch and the first of each child.
std::vector<TreeBranch> SplitIntoBranches(const CenterlineTree& tree);

} // namespace fc
