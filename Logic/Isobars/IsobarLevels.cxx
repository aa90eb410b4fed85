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

std::vector<double> EqualVolumePressureLevels(const TetMesh& mesh, const std::vector<double>& pressure,
  double pmin, double pmax, int n)
{
  std::vector<std::pair<double, double>> samples; // pressure, control volume
  samples.reserve(static_cast<size_t>(mesh.NumberOfPoints()));
  std::vector<double> volume(mesh.NumberOfPoints(), 0);
  for (int t = 0; t < mesh.NumberOfTetrahedra(); ++t)
  {
    const double quarter = mesh.TetrahedronVolume(t) / 4;
    for (int k : mesh.Tetrahedra[t])
    {
      volume[k] += quarter;
    }
  }
  double total = 0;
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    if (pressure[i] > pmin && pressure[i] < pmax && volume[i] > 0)
    {
      samples.emplace_back(pressure[i], volume[i]);
      total += volume[i];
    }
  }
  std::vector<double> levels;
  if (samples.empty() || n < 1)
  {
    return levels;
  }
  std::sort(samples.begin(), samples.end());
  double cumulative = 0;
  int next = 1;
  for (const auto& sample : samples)
  {
    cumulative += sample.second;
    while (next <= n && cumulative >= total * next / (n + 1))
    {
      if (levels.empty() || sample.first > levels.back())
      {
        levels.push_back(sample.first);
      }
      ++next;
    }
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
