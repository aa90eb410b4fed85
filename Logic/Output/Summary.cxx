#include "Summary.h"
#include "Json.h"
#include "PathProfile.h"

namespace fc {

std::string BuildSummaryJsonLine(const CenterlineResult& result, const CenterlineMeasurements* measurements,
  const StageTimings& timingsSeconds)
{
  JsonValue summary = JsonValue::MakeObject();
  summary.Set("status", "ok");
  summary.Set("branches", static_cast<int>(result.Branches.size()));
  int outlets = 0;
  for (const Boundary& boundary : result.Boundaries)
  {
    outlets += boundary.Id != InletId ? 1 : 0;
  }
  summary.Set("outlets", outlets);
  if (measurements)
  {
    summary.Set("bifurcations", static_cast<int>(measurements->Bifurcations.size()));
  }
  double totalLength = 0;
  for (const CenterlineBranch& branch : result.Branches)
  {
    totalLength += branch.Length();
  }
  summary.Set("total_length_mm", totalLength);
  JsonValue paths = JsonValue::MakeArray();
  for (const PathProfile& profile : BuildPathProfiles(result))
  {
    JsonValue path = JsonValue::MakeObject();
    path.Set("outlet_id", profile.OutletId);
    path.Set("outlet_name", profile.OutletName);
    JsonValue branchIds = JsonValue::MakeArray();
    for (int id : profile.BranchIds) { branchIds.Append(id); }
    path.Set("branch_ids", std::move(branchIds));
    path.Set("length_mm", profile.Length());
    if (measurements)
    {
      for (const StenosisMeasurement& s : measurements->Stenoses)
      {
        if (s.OutletId == profile.OutletId)
        {
          path.Set("stenosis_percent", s.Valid ? JsonValue(s.PercentDiameterReduction) : JsonValue());
        }
      }
    }
    paths.Append(std::move(path));
  }
  summary.Set("paths", std::move(paths));
  JsonValue timings = JsonValue::MakeObject();
  for (const auto& timing : timingsSeconds)
  {
    timings.Set(timing.first, timing.second);
  }
  summary.Set("timings_s", std::move(timings));
  return FormatJson(summary, -1);
}

std::string BuildSummaryJsonLine(const CenterlineResult& result, const CenterlineMeasurements* measurements,
  const std::map<std::string, double>& timingsSeconds)
{
  return BuildSummaryJsonLine(result, measurements, StageTimings(timingsSeconds.begin(), timingsSeconds.end()));
}

} // namespace fc
