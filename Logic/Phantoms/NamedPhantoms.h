#pragma once
// The phantoms by name, at the sizes the command line's `phantom` command
// writes and the benchmark measures (radii 1-2 mm, about 30 mm long).
#include "Phantom.h"

#include <string>
#include <vector>

namespace fc {

// straight, torus, helix, stenosis, y, trifurcation.
const std::vector<std::string>& PhantomNames();

// Throws fc::InputError for a name not in PhantomNames().
Phantom MakeNamedPhantom(const std::string& name);

} // namespace fc
