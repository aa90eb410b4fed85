#include "CenterlineMeasurements.h"

namespace fc {

CenterlineMeasurements ComputeCenterlineMeasurements(const CenterlineResult& result,
  const MeasurementOptions& options, const Progress& progress)
{
  CenterlineMeasurements measurements;
  for (size_t id = 0; id < result.Branches.size(); ++id)
  {
    progress.Check();
    measurements.Branches.push_back(MeasureBranch(result, static_cast<int>(id), options));
  }
  measurements.Bifurcations = MeasureBifurcations(result, options);
  for (const PathProfile& path : BuildPathProfiles(result))
  {
    progress.Check();
    measurements.Stenoses.push_back(MeasureStenosis(path, options));
  }
  return measurements;
}

} // namespace fc
