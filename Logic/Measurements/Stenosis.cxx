#include "Stenosis.h"
#include "CurveGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fc {

namespace {
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

bool Usable(double r)
{
  return std::isfinite(r) && r > 0;
}

double MedianOf(std::vector<double>& values)
{
  if (values.empty())
  {
    return NaN;
  }
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  if (values.size() % 2 == 1)
  {
    return values[mid];
  }
  const double upper = values[mid];
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + mid));
}

// Median radius over s in [a, b]; NaN when the window is not wholly on the
// profile (a clipped window on a tapering vessel would bias the reference).
double WindowMedian(const std::vector<double>& s, const std::vector<double>& r, double a, double b)
{
  const double clippedA = std::max(a, s.front()), clippedB = std::min(b, s.back());
  if (!(clippedB - clippedA >= (1.0 - 1e-9) * (b - a)))
  {
    return NaN;
  }
  std::vector<double> values;
  const size_t first = std::lower_bound(s.begin(), s.end(), clippedA) - s.begin();
  for (size_t j = first; j < s.size() && s[j] <= clippedB; ++j)
  {
    if (Usable(r[j]))
    {
      values.push_back(r[j]);
    }
  }
  return MedianOf(values);
}

double MeanOfAvailable(double a, double b)
{
  if (std::isfinite(a) && std::isfinite(b)) { return 0.5 * (a + b); }
  if (std::isfinite(a)) { return a; }
  return b;
}
} // namespace

StenosisMeasurement MeasureStenosisOnProfile(const std::vector<double>& s, const std::vector<double>& r,
  const MeasurementOptions& options)
{
  StenosisMeasurement m;
  const size_t n = s.size();
  if (n < 3 || r.size() != n)
  {
    return m;
  }
  std::vector<double> usable;
  for (double v : r)
  {
    if (Usable(v)) { usable.push_back(v); }
  }
  // Healthy-size scale of the vessel: distances are counted in its radii.
  const double scale = MedianOf(usable);
  if (!Usable(scale))
  {
    return m;
  }
  const double nearDistance = options.StenosisReferenceNearRadii * scale;
  const double windowLength = std::max(1e-9, (options.StenosisReferenceFarRadii - options.StenosisReferenceNearRadii) * scale);

  // 1. Candidate: the point whose radius falls furthest below the references
  //    2-4 radii on either side.
  int best = -1, bestOneSided = -1;
  double bestSeverity = -std::numeric_limits<double>::infinity(), bestOneSidedSeverity = bestSeverity;
  for (size_t i = 0; i < n; ++i)
  {
    if (!Usable(r[i]))
    {
      continue;
    }
    const double proximal = WindowMedian(s, r, s[i] - nearDistance - windowLength, s[i] - nearDistance);
    const double distal = WindowMedian(s, r, s[i] + nearDistance, s[i] + nearDistance + windowLength);
    const double reference = MeanOfAvailable(proximal, distal);
    if (!std::isfinite(reference))
    {
      continue;
    }
    const double severity = 1.0 - r[i] / reference;
    if (std::isfinite(proximal) && std::isfinite(distal))
    {
      // Rank by the narrower side: a narrowing is narrower than both of its
      // sides, whereas a step down in calibre (past a bifurcation) is not.
      const double narrowing = 1.0 - r[i] / std::min(proximal, distal);
      if (narrowing > bestSeverity) { bestSeverity = narrowing; best = static_cast<int>(i); }
    }
    else if (severity > bestOneSidedSeverity)
    {
      bestOneSidedSeverity = severity;
      bestOneSided = static_cast<int>(i);
    }
  }
  if (best < 0)
  {
    best = bestOneSided;
  }
  if (best < 0)
  {
    return m;
  }
  // 2. Move to the bottom of that narrowing.
  //    Only nearby: on a tapering vessel the radius falls all the way to the outlet.
  int i = best;
  const double reach = 0.5 * nearDistance;
  while (i > 0 && Usable(r[i - 1]) && r[i - 1] < r[i] && s[best] - s[i - 1] <= reach) { --i; }
  while (i + 1 < static_cast<int>(n) && Usable(r[i + 1]) && r[i + 1] < r[i] && s[i + 1] - s[best] <= reach) { ++i; }
  const auto referencesAt = [&](int k, double& p, double& d) {
    p = WindowMedian(s, r, s[k] - nearDistance - windowLength, s[k] - nearDistance);
    d = WindowMedian(s, r, s[k] + nearDistance, s[k] + nearDistance + windowLength);
  };
  double proximal, distal;
  referencesAt(i, proximal, distal);
  double bestProximal, bestDistal;
  referencesAt(best, bestProximal, bestDistal);
  if ((std::isfinite(bestProximal) && !std::isfinite(proximal)) || (std::isfinite(bestDistal) && !std::isfinite(distal)))
  {
    i = best; // keep the references the candidate had
    proximal = bestProximal;
    distal = bestDistal;
  }
  const double minimum = r[i];

  // 3. References in healthy-looking vessel: beyond where the radius has
  //    recovered 90 % of the depth, and at least Near radii away.
  double reference = MeanOfAvailable(proximal, distal);
  for (int iteration = 0; iteration < 2 && std::isfinite(reference) && reference > minimum; ++iteration)
  {
    const double recovered = minimum + 0.9 * (reference - minimum);
    // Where the radius recovers on each side; a side that never recovers
    // (a tapering vessel, the path end) keeps the fixed window.
    int left = i, right = i;
    while (left > 0 && !(Usable(r[left]) && r[left] >= recovered)) { --left; }
    while (right + 1 < static_cast<int>(n) && !(Usable(r[right]) && r[right] >= recovered)) { ++right; }
    const bool leftRecovered = Usable(r[left]) && r[left] >= recovered;
    const bool rightRecovered = Usable(r[right]) && r[right] >= recovered;
    const double proximalEnd = leftRecovered ? std::min(s[left], s[i] - nearDistance) : s[i] - nearDistance;
    const double distalStart = rightRecovered ? std::max(s[right], s[i] + nearDistance) : s[i] + nearDistance;
    double newProximal = WindowMedian(s, r, proximalEnd - windowLength, proximalEnd);
    double newDistal = WindowMedian(s, r, distalStart, distalStart + windowLength);
    // A refined window that falls off the path keeps the fixed one.
    if (!std::isfinite(newProximal)) { newProximal = proximal; }
    if (!std::isfinite(newDistal)) { newDistal = distal; }
    const double newReference = MeanOfAvailable(newProximal, newDistal);
    if (!std::isfinite(newReference))
    {
      break;
    }
    proximal = newProximal;
    distal = newDistal;
    reference = newReference;
  }
  m.Valid = std::isfinite(reference) && reference > 0;
  m.MinimumRadius = minimum;
  m.ReferenceRadius = reference;
  m.ProximalReferenceRadius = proximal;
  m.DistalReferenceRadius = distal;
  m.PercentDiameterReduction = m.Valid ? 100.0 * (1.0 - minimum / reference) : NaN;
  m.Abscissa = s[i];
  m.PointIndex = i;
  return m;
}

StenosisMeasurement MeasureStenosis(const PathProfile& path, const MeasurementOptions& options)
{
  const std::vector<double>* radius = nullptr;
  std::string name;
  if (!path.EquivalentRadius.empty() && path.EquivalentRadius.size() == path.Points.size())
  {
    radius = &path.EquivalentRadius;
    name = "EquivalentRadius";
  }
  else if (!path.Radius.empty() && path.Radius.size() == path.Points.size())
  {
    radius = &path.Radius;
    name = "Radius";
  }
  StenosisMeasurement m;
  if (radius)
  {
    m = MeasureStenosisOnProfile(CumulativeArcLength(path.Points), *radius, options);
  }
  m.OutletId = path.OutletId;
  m.OutletName = path.OutletName;
  m.RadiusArrayName = name;
  if (m.PointIndex >= 0)
  {
    const int index = m.PointIndex;
    m.Point = path.Points[index];
    if (path.Abscissa.size() == path.Points.size())
    {
      m.Abscissa = path.Abscissa[index];
    }
    m.BranchId = path.PointBranchIds[index];
    m.PointIndex = path.PointIndices[index];
  }
  return m;
}

} // namespace fc
