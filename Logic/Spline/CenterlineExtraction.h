#pragma once
// The centerline from a pressure field: isobars -> tree -> splines
// (paper 3.3-3.5), the three stages after the flow solve.
#include "CatmullRomSpline.h"
#include "CenterlineResult.h"
#include "CenterlineTree.h"
#include "IsobarSet.h"
#include "Progress.h"
#include "TetMesh.h"
#include "TreeParameters.h"

#include <vector>

namespace fc {

enum class LevelPlacement {
  Uniform,   // paper eq. 7: evenly spaced in pressure
  ArcLength  // evenly spaced along each branch (a first uniform pass measures arc length vs pressure)
};

struct CenterlineParameters {
  // 0: DefaultNumberOfLevels(mesh), about one level per half radius of length.
  // With arc-length placement this is the first (uniform) pass only.
  int NumberOfLevels = 0;
  // Arc-length by default: a Stokes pressure drop goes with r^-4, so uniform
  // levels leave wide segments with few centers and crowd stenoses.
  LevelPlacement Placement = LevelPlacement::ArcLength;
  // Arc-length placement: one level every ArcLengthStepFactor x local radius.
  double ArcLengthStepFactor = 0.25;
  // The paper's variant: march on a Delaunay tetrahedralization of the
  // pressure samples with slivers (q <= MinimumTetrahedronQuality) and
  // tetrahedra outside the lumen removed, instead of the lumen mesh itself.
  bool RetetrahedralizeSamples = false;
  double MinimumTetrahedronQuality = 0.1;
  TreeParameters Tree;
  SplineParameters Spline;
};

// Throws fc::InputError naming the first parameter out of range.
void ValidateCenterlineParameters(const CenterlineParameters& parameters);

// Splines through each branch of an optimised tree: Points, Pressure and
// EquivalentRadius (linear in the spline parameter between nodes) and
// Abscissa (arc length from the inlet; a child continues from its parent's
// end). Radius is left empty: it is measured from the wall elsewhere.
CenterlineResult TreeToCenterline(const CenterlineTree& tree, const BoundaryList& boundaries,
  const SplineParameters& parameters);

// The whole extraction on the lumen mesh with one pressure value per mesh
// point (mesh.Boundaries: inlet first, then outlets; their cap faces give the
// boundary pressures). Throws fc::InputError for bad input or parameters,
// fc::ComputeError when an outlet cannot be reached, fc::Cancelled.
CenterlineResult ExtractCenterline(const TetMesh& mesh, const std::vector<double>& pressure,
  const CenterlineParameters& parameters, const Progress& progress = Progress());

// ExtractCenterline with its intermediate products, for diagnostics and
// tests: the isobars of the final level set and the optimised tree.
struct CenterlineExtractionDetails {
  IsobarSet Isobars;
  CenterlineTree Tree;
  CenterlineResult Centerline;
};
CenterlineExtractionDetails ExtractCenterlineDetails(const TetMesh& mesh, const std::vector<double>& pressure,
  const CenterlineParameters& parameters, const Progress& progress = Progress());

} // namespace fc
