#pragma once
// Level placement by arc length: pressure levels evenly spaced in pressure
// crowd where the pressure falls fast (a stenosis) and leave wide, slow
// parts bare. From a first tree, these levels put centers at equal
// arc-length steps along every branch instead.
#include "CenterlineTree.h"

#include <vector>

namespace fc {

// Walks every branch of `tree` (built from a first, uniform set of levels)
// and places a level every stepFactor x local radius of arc length, reading
// the pressure at that arc length off the branch (linear between nodes,
// made non-increasing downstream). The union over branches is sorted, and a
// level closer than a quarter step (in pressure) to the previous one is
// dropped. Only levels strictly inside (pmin, pmax) are returned.
// Throws fc::InputError when stepFactor is not in (0, 10].
std::vector<double> ArcLengthPressureLevels(const CenterlineTree& tree, double stepFactor, double pmin, double pmax);

} // namespace fc
