#include "NamedPhantoms.h"
#include "BranchingPhantoms.h"
#include "Errors.h"
#include "TubePhantoms.h"

#include <cmath>

namespace fc {

const std::vector<std::string>& PhantomNames()
{
  static const std::vector<std::string> names = { "straight", "torus", "helix", "stenosis", "y", "trifurcation" };
  return names;
}

Phantom MakeNamedPhantom(const std::string& name)
{
  if (name == "straight") return MakeStraightTube(2.0, 30.0);
  if (name == "torus") return MakeTorusTube(2.0, 10.0);
  if (name == "helix") return MakeHelixTube(1.5, 6.0, 12.0, 1.5);
  if (name == "stenosis") return MakeStenosisTube(2.0, 30.0, 0.7, 8.0);
  if (name == "y") return MakeYBifurcation(2.0, 1.6, M_PI / 3, 12.0, 12.0);
  if (name == "trifurcation") return MakeTrifurcation(2.0, { 1.6, 1.2, 1.0 }, 12.0, 12.0);
  std::string known;
  for (const std::string& n : PhantomNames())
  {
    known += (known.empty() ? "" : ", ") + n;
  }
  throw InputError("phantom: unknown name '" + name + "' (" + known + ")");
}

} // namespace fc
