#include "CenterlineOutputs.h"
#include "AtomicFile.h"
#include "CenterlinePolyData.h"
#include "Markups.h"
#include "MeasurementsCsv.h"
#include "TreeJson.h"

namespace fc {

std::vector<std::string> WriteCenterlineOutputs(const CenterlineResult& result,
  const CenterlineMeasurements& measurements, const std::string& folder, const Progress& progress)
{
  MakeDirectories(folder);
  const std::string prefix = folder.empty() ? std::string() : folder + "/";
  std::vector<std::string> written;
  progress.Report("Writing outputs", 0.0, "centerline.vtp");
  WriteCenterlinePolyData(result, prefix + "centerline.vtp");
  written.push_back(prefix + "centerline.vtp");
  progress.Report("Writing outputs", 0.3, "paths.vtp");
  WritePathsPolyData(result, prefix + "paths.vtp");
  written.push_back(prefix + "paths.vtp");
  progress.Report("Writing outputs", 0.5, "curves");
  for (const std::string& path : WriteBranchCurveMarkups(result, prefix + "curves"))
  {
    written.push_back(path);
  }
  progress.Report("Writing outputs", 0.8, "endpoints, tree, measurements");
  WriteEndpointMarkups(result, prefix + "endpoints.mrk.json");
  written.push_back(prefix + "endpoints.mrk.json");
  WriteTreeJson(result, measurements, prefix + "tree.json");
  written.push_back(prefix + "tree.json");
  WriteMeasurementsCsv(measurements, prefix + "measurements.csv");
  written.push_back(prefix + "measurements.csv");
  progress.Report("Writing outputs", 1.0);
  return written;
}

} // namespace fc
