#include "IsobarLevels.h"

#include "Errors.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fc {

std::vector<double> UniformPressureLevels(double pmin, double pmax, int n)
{
  if (n < 2)
  {
    throw InputError("isobars: the number of pressure levels must be at least 2 (got " + std::to_string(n) + ")");
  }
  if (!std::isfinite(pmin) || !std::isfinite(pmax) || !(pmax > pmin))
  {
    throw InputError("isobars: the pressure range is empty or not finite (min " + std::to_string(pmin) +
      ", max " + std::to_string(pmax) + "); is the flow solved?");
  }
  std::vector<double> levels(n);
  for (int m = 1; m <= n; ++m)
  {
    levels[m - 1] = (pmax - pmin) / (n + 1) * m + pmin;
  }
  return levels;
}

int DefaultNumberOfLevels(const TetMesh& mesh)
{
  const double volume = std::fabs(mesh.Volume());
  double radius = 0;
  int caps = 0;
  for (const Boundary& boundary : mesh.Boundaries)
  {
    if (boundary.Radius > 0)
    {
      radius += boundary.Radius;
      ++caps;
    }
  }
  radius = caps > 0 ? radius / caps : 0.5 * std::cbrt(volume / (4 * M_PI));
  if (!(radius > 0) || !(volume > 0))
  {
    return 10;
  }
  const double n = std::ceil(2 * volume / (M_PI * radius * radius * radius));
  return static_cast<int>(std::clamp(n, 10.0, 2000.0));
}

} // namespace fc
