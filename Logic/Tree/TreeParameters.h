#pragma once
// Parameters of the centerline tree: linking (paper 3.4) and the three
// optimisations of paper 3.5.
#include "IsobarSet.h"

namespace fc {

// How a piece finds its parent on the previous level.
enum class TreeLinkRule {
  Distance,     // paper: nearest center within R'
  Connectivity  // nearest center within R' among the pieces joined to it through the tetrahedra between the levels
};

struct TreeParameters {
  IsobarCenter Center = IsobarCenter::ProjectedCentroid;
  TreeLinkRule Link = TreeLinkRule::Distance;
  // R' = LinkRadiusFactor x max(equivalent radius of child, of parent).
  double LinkRadiusFactor = 2.5;
  // A leaf reaches outlet k when its center is within this factor x
  // max(leaf radius, cap radius) of the cap center, or when its piece is on
  // the last level above the outlet's pressure and k is the nearest outlet.
  double OutletReachFactor = 2.0;
  // Situation 2: join the root to the inlet cap center and each leaf to its outlet's.
  bool ConnectCaps = true;
  // Thinning, Situation 3: Thres1 (degrees) on the angle between p(i-2)p(i-1)
  // and p(i+1)p(i+2); Thres2 = ThinningDistanceFactor x local radius on
  // dist(p(i-1), p(i)). 180 degrees / 0 disable the rules.
  double ThinningAngleDegrees = 75;
  double ThinningDistanceFactor = 0.25;
  // Taubin smoothing passes (lambda 0.5, mu -0.53) over the inner nodes of
  // each branch (ends and branch points stay): a rough wall moves each piece
  // center independently, and the spline passes through every node.
  int SmoothingIterations = 1;
  // Closed pieces (bubbles around a local pressure extremum) are no cross-sections.
  bool IgnoreClosedPieces = true;
  // Pieces that separate no inlet from an outlet (IsobarPiece::CrossSection:
  // caps on the wall around the stagnation point of a flow divider, or
  // around pressure bumps next to the wall) are no cross-sections either.
  bool IgnoreNonCrossSections = true;
  // Pieces whose equivalent radius is below this factor x their CellSize
  // (the area-weighted median edge of the tetrahedra they cut) are no
  // cross-sections either:
  // next to a rough wall the pressure leaves patches a few cells wide in the
  // pockets between bumps, which would link into the tree as a branch's end.
  // Measured with the mean over the tetrahedra, before the median replaced
  // it: such patches 0.41-0.55, true cross-sections 2.1 or more (the
  // phantoms at 4 cells across, the aorta 3.1). 0 keeps every piece.
  double MinimumRadiusPerCellSize = 1.0;
  // Pieces centred within two cap radii of an inlet or outlet cap and
  // narrower than CapPocketRadiusFactor x that cap's radius are no
  // cross-sections either. Next to a cap cut obliquely across the vessel the
  // isobars meet the cap and are dropped (IsobarPiece::CrossSection); on a
  // rough wall what is left there are patches in the pockets between bumps,
  // in the corner the cap makes with the wall, which the tree followed: a
  // 70 % stenosis on a grid at 45 degrees with noise of 7 % of R, its path
  // 0.8 R off the axis over the last two radii (max 83 % of R; 7.9 % without
  // them, PipelineFlatEndsTest stenosis 0.05 45 0.07). 0 keeps them.
  double CapPocketRadiusFactor = 0.5;
  // The last pieces of a parent before a split bend toward both daughters
  // and span the start of each: their centers lie toward the flow divider.
  // Walking up from each split, a node closer than JunctionBackoffFactor x
  // its radius to the first node of a daughter is dropped, and the daughters
  // join the first node that is not: the branch point (one per split).
  // 0 keeps the split where the isobars put it.
  double JunctionBackoffFactor = 1.3;
  // Two splits closer than JunctionMergeFactor x the upstream split's radius
  // (along the tree) are one split with more daughters: a trifurcation
  // reaches the isobars as two bifurcations one or two levels apart.
  double JunctionMergeFactor = 1.5;
};

// Throws fc::InputError naming the first parameter out of range.
void ValidateTreeParameters(const TreeParameters& parameters);

} // namespace fc
