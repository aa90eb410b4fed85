#pragma once
// From isobar pieces to the optimised centerline tree (paper 3.4-3.5).
#include "Boundary.h"
#include "CenterlineTree.h"
#include "IsobarSet.h"
#include "TetMesh.h"
#include "TreeParameters.h"

#include <vector>

namespace fc {

// The raw directed forest: each piece (in order of falling pressure) becomes
// the child of the nearest piece on the closest higher level that has one
// within R'. Root: among the parentless pieces, the one nearest the inlet
// cap (highest level and largest when there is no inlet). For
// TreeLinkRule::Connectivity, `mesh` and `pressure` must be the ones the
// isobars came from.
CenterlineTree BuildIsobarTree(const IsobarSet& isobars, const BoundaryList& boundaries,
  const TreeParameters& parameters, const TetMesh* mesh = nullptr, const std::vector<double>* pressure = nullptr);

// Situation 1: keeps only the paths from the root to leaves that reach an
// outlet (one leaf per outlet: the nearest to its cap); sets those leaves'
// BoundaryId. boundaryPressure[k] is the highest pressure on boundary k's cap
// (empty: unknown). Throws fc::ComputeError naming each outlet no path reaches.
void PruneToOutlets(CenterlineTree& tree, const IsobarSet& isobars, const BoundaryList& boundaries,
  const std::vector<double>& boundaryPressure, const TreeParameters& parameters);

// Situation 2: a cap-center node before the root (inlet) and after each leaf
// that reaches an outlet. boundaryPressure[k] (mean cap pressure) gives the
// cap nodes' pressure; when empty it is extrapolated.
void ConnectToCaps(CenterlineTree& tree, const BoundaryList& boundaries, const std::vector<double>& boundaryPressure);

// Situation 3: removes crowded and kinked nodes; never the root, a leaf or a
// branch point.
void ThinTree(CenterlineTree& tree, const TreeParameters& parameters);

// Moves each split node upstream past the nodes within
// parameters.JunctionBackoffFactor x their radius of a daughter's first node
// (see TreeParameters); never past the root, a cap node or another split.
void BackOffJunctions(CenterlineTree& tree, const TreeParameters& parameters);

// parameters.SmoothingIterations Taubin lambda|mu passes (0.5, -0.53) over
// the positions of each branch's inner nodes: noise out, no shrinking.
void SmoothTree(CenterlineTree& tree, const TreeParameters& parameters);

// All of the above in order (back-off after ConnectToCaps, before ThinTree;
// SmoothTree last).
CenterlineTree BuildCenterlineTree(const IsobarSet& isobars, const BoundaryList& boundaries,
  const std::vector<double>& boundaryPressure, const std::vector<double>& boundaryMeanPressure,
  const TreeParameters& parameters, const TetMesh* mesh = nullptr, const std::vector<double>* pressure = nullptr);

// Highest and mean pressure on each boundary's cap faces (mesh.Faces tagged
// with its id), in mesh.Boundaries order; NaN for a boundary without faces.
void BoundaryPressures(const TetMesh& mesh, const std::vector<double>& pressure,
  std::vector<double>& highest, std::vector<double>& mean);

} // namespace fc
