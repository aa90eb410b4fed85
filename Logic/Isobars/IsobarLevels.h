#pragma once
// Where to put the isobaric levels.
#include "TetMesh.h"

#include <vector>

namespace fc {

// Paper eq. 7: P_m = (pmax - pmin) / (n + 1) * m + pmin, m = 1..n; the
// extremes themselves are left out (too little data there).
// Throws fc::InputError when n < 2 or pmax <= pmin.
std::vector<double> UniformPressureLevels(double pmin, double pmax, int n);

// n levels in (pmin, pmax) with equal lumen volume between neighbours (the
// mesh points' control volumes, by pressure): where the pressure falls
// slowly, in wide vessels, they lie as close as where it falls fast. Fewer
// when several would coincide; none for an empty range.
std::vector<double> EqualVolumePressureLevels(const TetMesh& mesh, const std::vector<double>& pressure,
  double pmin, double pmax, int n);

// Default number of levels: about one level per half radius of centerline
// length. Length and radius are estimated from the mesh alone:
//   r = mean cap radius (fc::Boundary::Radius; when there are no caps,
//       r = cbrt(V / (4 pi)) / 2, a tube of aspect 8 guess),
//   L = V / (pi r^2), n = ceil(L / (0.5 r)) = ceil(2 V / (pi r^3)),
// clamped to [10, 2000].
int DefaultNumberOfLevels(const TetMesh& mesh);

} // namespace fc
