#include "Stenosis.h"
#include "CurveGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fc {

const char* const StenosisDefinition =
  "100 * (1 - r_min / r_ref), r_ref = healthy radius at the narrowest point, interpolated between references "
  "taken proximally and distally; 0 when the point is not narrower than both; junctions and path ends skipped";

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

// The profile split into segments of consecutive usable radii: references
// are taken only within the candidate's segment, never across a junction.
struct SegmentedProfile {
  const std::vector<double>& S;
  const std::vector<double>& R;
  std::vector<int> Segment;       // -1 for unusable points
  std::vector<double> First, Last; // s range of each segment

  SegmentedProfile(const std::vector<double>& s, const std::vector<double>& r) : S(s), R(r), Segment(s.size(), -1)
  {
    bool open = false;
    for (size_t k = 0; k < s.size(); ++k)
    {
      if (!Usable(r[k])) { open = false; continue; }
      if (!open) { First.push_back(s[k]); Last.push_back(s[k]); open = true; }
      Segment[k] = static_cast<int>(First.size()) - 1;
      Last.back() = s[k];
    }
  }

  // Median radius over s in [a, b] within the segment of point i; NaN when
  // the window is not wholly on that segment (a clipped window on a tapering
  // vessel would bias the reference).
  double WindowMedian(size_t i, double a, double b) const
  {
    const int seg = this->Segment[i];
    const double clippedA = std::max(a, this->First[seg]), clippedB = std::min(b, this->Last[seg]);
    if (!(clippedB - clippedA >= (1.0 - 1e-9) * (b - a)))
    {
      return NaN;
    }
    std::vector<double> values;
    const size_t first = std::lower_bound(this->S.begin(), this->S.end(), clippedA) - this->S.begin();
    for (size_t j = first; j < this->S.size() && this->S[j] <= clippedB; ++j)
    {
      if (this->Segment[j] == seg) { values.push_back(this->R[j]); }
    }
    return MedianOf(values);
  }

  // Where the window does not fit (near a junction or an end): the median of
  // what the segment holds of it, or else of the radii between the point and
  // the window, so a narrowing close to an end keeps a reference and a
  // tapering end does not read as one. NaN when the side is empty.
  double PartialWindowMedian(size_t i, double a, double b) const
  {
    const int seg = this->Segment[i];
    std::vector<double> inWindow, between;
    for (size_t j = 0; j < this->S.size(); ++j)
    {
      if (this->Segment[j] != seg || j == i) { continue; }
      if (this->S[j] >= a && this->S[j] <= b) { inWindow.push_back(this->R[j]); }
      else if ((this->S[j] - this->S[i]) * (a - this->S[i]) > 0 && std::fabs(this->S[j] - this->S[i]) < std::fabs(a - this->S[i]))
      {
        between.push_back(this->R[j]);
      }
    }
    return MedianOf(inWindow.empty() ? between : inWindow);
  }
};

// Reference radius on one side of point i and the arc length it stands for.
struct SideReference {
  double Radius = NaN;
  double Center = NaN;
};

SideReference ReferenceAt(const SegmentedProfile& p, size_t i, int side, double start, double windowLength)
{
  SideReference ref;
  const double a = side < 0 ? p.S[i] - start - windowLength : p.S[i] + start;
  ref.Radius = p.WindowMedian(i, a, a + windowLength);
  ref.Center = a + 0.5 * windowLength;
  if (!std::isfinite(ref.Radius))
  {
    ref.Radius = p.PartialWindowMedian(i, a, a + windowLength);
  }
  return ref;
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
  // The ends are skipped altogether: the cross-sections next to a cap are not
  // the lumen's (the flow is still developing there).
  const double endDistance = std::max(0.0, options.StenosisEndExclusionRadii) * scale;
  std::vector<double> radius = r;
  for (size_t k = 0; k < n; ++k)
  {
    if (s[k] < s.front() + endDistance || s[k] > s.back() - endDistance) { radius[k] = NaN; }
  }
  const SegmentedProfile profile(s, radius);
  const double nearDistance = options.StenosisReferenceNearRadii * scale;
  const double windowLength = std::max(1e-9, (options.StenosisReferenceFarRadii - options.StenosisReferenceNearRadii) * scale);
  const auto candidate = [&](size_t k) { return Usable(radius[k]); };

  // 1. Candidate: the point narrowest against the narrower of its two
  //    references (2-4 radii on either side): a narrowing is narrower than
  //    both of its sides, whereas a step down in calibre is not.
  int best = -1;
  double bestSeverity = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i)
  {
    if (!candidate(i))
    {
      continue;
    }
    const SideReference proximal = ReferenceAt(profile, i, -1, nearDistance, windowLength);
    const SideReference distal = ReferenceAt(profile, i, +1, nearDistance, windowLength);
    if (!std::isfinite(proximal.Radius) || !std::isfinite(distal.Radius))
    {
      continue;
    }
    const double narrowing = 1.0 - radius[i] / std::min(proximal.Radius, distal.Radius);
    if (narrowing > bestSeverity) { bestSeverity = narrowing; best = static_cast<int>(i); }
  }
  if (best < 0)
  {
    return m;
  }
  // 2. Move to the bottom of that narrowing.
  //    Only nearby: on a tapering vessel the radius falls all the way to the outlet.
  int i = best;
  const double reach = 0.5 * nearDistance;
  while (i > 0 && candidate(i - 1) && radius[i - 1] < radius[i] && s[best] - s[i - 1] <= reach) { --i; }
  while (i + 1 < static_cast<int>(n) && candidate(i + 1) && radius[i + 1] < radius[i] && s[i + 1] - s[best] <= reach) { ++i; }
  SideReference proximal = ReferenceAt(profile, i, -1, nearDistance, windowLength);
  SideReference distal = ReferenceAt(profile, i, +1, nearDistance, windowLength);
  if (!std::isfinite(proximal.Radius) || !std::isfinite(distal.Radius))
  {
    i = best; // keep the references the candidate had
    proximal = ReferenceAt(profile, i, -1, nearDistance, windowLength);
    distal = ReferenceAt(profile, i, +1, nearDistance, windowLength);
  }
  const double minimum = radius[i];

  // 3. References in healthy-looking vessel: beyond where the radius has
  //    recovered 90 % of the depth, and at least Near radii away.
  const int segment = profile.Segment[i];
  for (int iteration = 0; iteration < 2; ++iteration)
  {
    const double reference = 0.5 * (proximal.Radius + distal.Radius);
    if (!(reference > minimum))
    {
      break;
    }
    const double recovered = minimum + 0.9 * (reference - minimum);
    // Where the radius recovers on each side; a side that never recovers
    // (a tapering vessel, the segment end) keeps the fixed window.
    int left = i, right = i;
    while (left > 0 && profile.Segment[left - 1] == segment && radius[left] < recovered) { --left; }
    while (right + 1 < static_cast<int>(n) && profile.Segment[right + 1] == segment && radius[right] < recovered) { ++right; }
    const double proximalEnd = radius[left] >= recovered ? std::min(s[left], s[i] - nearDistance) : s[i] - nearDistance;
    const double distalStart = radius[right] >= recovered ? std::max(s[right], s[i] + nearDistance) : s[i] + nearDistance;
    // A refined window that falls off the segment keeps the earlier one.
    const double newProximal = profile.WindowMedian(i, proximalEnd - windowLength, proximalEnd);
    const double newDistal = profile.WindowMedian(i, distalStart, distalStart + windowLength);
    if (std::isfinite(newProximal)) { proximal = { newProximal, proximalEnd - 0.5 * windowLength }; }
    if (std::isfinite(newDistal)) { distal = { newDistal, distalStart + 0.5 * windowLength }; }
  }
  // The healthy radius at the narrowest point: the references interpolated
  // along the path, which follows a tapering vessel.
  const double t = distal.Center > proximal.Center
    ? std::clamp((s[i] - proximal.Center) / (distal.Center - proximal.Center), 0.0, 1.0) : 0.5;
  const double reference = proximal.Radius + t * (distal.Radius - proximal.Radius);
  const bool narrowing = minimum < std::min(proximal.Radius, distal.Radius);
  m.Valid = std::isfinite(reference) && reference > 0;
  m.MinimumRadius = minimum;
  m.ReferenceRadius = reference;
  m.ProximalReferenceRadius = proximal.Radius;
  m.DistalReferenceRadius = distal.Radius;
  m.PercentDiameterReduction = !m.Valid ? NaN : narrowing ? std::max(0.0, 100.0 * (1.0 - minimum / reference)) : 0.0;
  m.Abscissa = s[i];
  m.PointIndex = i;
  return m;
}

namespace {
// The radius with NaN within the exclusion distance of each junction (where
// the point's branch changes), in radii of the branch on each side.
std::vector<double> ExcludeJunctions(const PathProfile& path, const std::vector<double>& s,
  const std::vector<double>& radius, const MeasurementOptions& options)
{
  std::vector<double> r = radius;
  const size_t n = r.size();
  if (path.PointBranchIds.size() != n || !(options.StenosisJunctionExclusionRadii > 0))
  {
    return r;
  }
  const auto scaleOf = [&](size_t begin, size_t end) {
    std::vector<double> values;
    for (size_t k = begin; k < end; ++k)
    {
      if (Usable(radius[k])) { values.push_back(radius[k]); }
    }
    return MedianOf(values);
  };
  size_t runStart = 0;
  std::vector<std::pair<size_t, size_t>> runs; // [begin, end) of each branch along the path
  for (size_t k = 1; k <= n; ++k)
  {
    if (k == n || path.PointBranchIds[k] != path.PointBranchIds[k - 1])
    {
      runs.emplace_back(runStart, k);
      runStart = k;
    }
  }
  for (size_t j = 0; j + 1 < runs.size(); ++j)
  {
    // The junction lies between the last point of run j and the first of run j + 1.
    const double junction = s[runs[j].second - 1];
    const double before = options.StenosisJunctionExclusionRadii * scaleOf(runs[j].first, runs[j].second);
    const double after = options.StenosisJunctionExclusionRadii * scaleOf(runs[j + 1].first, runs[j + 1].second);
    for (size_t k = 0; k < n; ++k)
    {
      if ((std::isfinite(before) && s[k] <= junction && junction - s[k] <= before) ||
        (std::isfinite(after) && s[k] > junction && s[k] - junction <= after))
      {
        r[k] = NaN;
      }
    }
  }
  return r;
}
} // namespace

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
    const std::vector<double> s = CumulativeArcLength(path.Points);
    m = MeasureStenosisOnProfile(s, ExcludeJunctions(path, s, *radius, options), options);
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
