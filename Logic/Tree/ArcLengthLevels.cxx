#include "ArcLengthLevels.h"

#include "Errors.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace fc {

std::vector<double> ArcLengthPressureLevels(const CenterlineTree& tree, double stepFactor, double pmin, double pmax)
{
  if (!(std::isfinite(stepFactor) && stepFactor > 0 && stepFactor <= 10))
  {
    throw InputError("isobar levels: the arc-length step factor must be in (0, 10] radii, got " + std::to_string(stepFactor));
  }
  std::vector<std::pair<double, double>> wanted; // (pressure, tolerance)
  for (const TreeBranch& branch : SplitIntoBranches(tree))
  {
    const size_t n = branch.Nodes.size();
    if (n < 2) continue;
    std::vector<double> s(n, 0), p(n), r(n);
    for (size_t i = 0; i < n; ++i)
    {
      const CenterlineTreeNode& node = tree.Nodes[branch.Nodes[i]];
      p[i] = i > 0 ? std::min(node.Pressure, p[i - 1]) : node.Pressure;
      r[i] = node.Radius;
      if (i > 0) s[i] = s[i - 1] + (node.Position - tree.Nodes[branch.Nodes[i - 1]].Position).norm();
    }
    size_t segment = 0;
    auto at = [&](const std::vector<double>& values, double arc) {
      while (segment + 2 < n && s[segment + 1] < arc) ++segment;
      const double length = s[segment + 1] - s[segment];
      const double t = length > 0 ? std::clamp((arc - s[segment]) / length, 0.0, 1.0) : 0.0;
      return values[segment] + t * (values[segment + 1] - values[segment]);
    };
    double arc = 0, previousPressure = p[0];
    while (true)
    {
      const double radius = std::max(at(r, arc), 1e-6 * (s[n - 1] + 1));
      arc += stepFactor * radius;
      if (arc >= s[n - 1]) break;
      const double pressure = at(p, arc);
      wanted.emplace_back(pressure, 0.25 * std::fabs(previousPressure - pressure));
      previousPressure = pressure;
    }
  }
  std::sort(wanted.begin(), wanted.end());
  std::vector<double> levels;
  double lastTolerance = 0;
  for (const auto& [pressure, tolerance] : wanted)
  {
    if (!(pressure > pmin && pressure < pmax)) continue;
    if (!levels.empty() && pressure - levels.back() <= std::min(tolerance, lastTolerance)) continue;
    levels.push_back(pressure);
    lastTolerance = tolerance;
  }
  return levels;
}

} // namespace fc
