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
  IsobarCenter Center = IsobarCenter::AreaCentroid;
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
  // Closed pieces (bubbles around a local pressure extremum) are no cross-sections.
  bool IgnoreClosedPieces = true;
};

// Throws fc::InputError naming the first parameter out of range.
void ValidateTreeParameters(const TreeParameters& parameters);

} // namespace fc
