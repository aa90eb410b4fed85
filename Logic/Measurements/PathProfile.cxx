#include "PathProfile.h"

namespace fc {

namespace {
// Appends values[first..] of one branch attribute, or marks the path attribute
// unavailable (cleared for good) when the branch lacks it.
void AppendAttribute(std::vector<double>& pathValues, bool& available, const std::vector<double>& branchValues,
  size_t numberOfBranchPoints, size_t first)
{
  if (!available)
  {
    return;
  }
  if (branchValues.size() != numberOfBranchPoints)
  {
    available = false;
    pathValues.clear();
    return;
  }
  pathValues.insert(pathValues.end(), branchValues.begin() + first, branchValues.end());
}
} // namespace

double PathProfile::Length() const
{
  double length = 0;
  for (size_t i = 1; i < this->Points.size(); ++i)
  {
    length += (this->Points[i] - this->Points[i - 1]).norm();
  }
  return length;
}

PathProfile BuildPathProfile(const CenterlineResult& result, int outletBoundaryId)
{
  PathProfile profile;
  profile.OutletId = outletBoundaryId;
  for (const Boundary& boundary : result.Boundaries)
  {
    if (boundary.Id == outletBoundaryId)
    {
      profile.OutletName = boundary.Name;
    }
  }
  profile.BranchIds = result.PathToOutlet(outletBoundaryId);
  bool hasRadius = true, hasEquivalentRadius = true, hasPressure = true, hasAbscissa = true;
  for (int id : profile.BranchIds)
  {
    const CenterlineBranch& branch = result.Branches[id];
    const size_t n = branch.Points.size();
    // Same junction rule as CenterlineResult::PathPoints.
    const size_t first =
      (!profile.Points.empty() && n > 0 && (profile.Points.back() - branch.Points.front()).norm() < 1e-9) ? 1 : 0;
    if (first >= n)
    {
      continue;
    }
    profile.Points.insert(profile.Points.end(), branch.Points.begin() + first, branch.Points.end());
    AppendAttribute(profile.Radius, hasRadius, branch.Radius, n, first);
    AppendAttribute(profile.EquivalentRadius, hasEquivalentRadius, branch.EquivalentRadius, n, first);
    AppendAttribute(profile.Pressure, hasPressure, branch.Pressure, n, first);
    AppendAttribute(profile.Abscissa, hasAbscissa, branch.Abscissa, n, first);
    for (size_t i = first; i < n; ++i)
    {
      profile.PointBranchIds.push_back(id);
      profile.PointIndices.push_back(static_cast<int>(i));
    }
  }
  return profile;
}

std::vector<PathProfile> BuildPathProfiles(const CenterlineResult& result)
{
  std::vector<PathProfile> profiles;
  for (const Boundary& boundary : result.Boundaries)
  {
    if (boundary.Id != InletId)
    {
      profiles.push_back(BuildPathProfile(result, boundary.Id));
    }
  }
  return profiles;
}

} // namespace fc
