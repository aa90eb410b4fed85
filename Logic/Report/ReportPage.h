#pragma once
// `flowcenterline report`: pictures and an HTML page for an extract output
// folder. Reads centerline.vtp, tree.json and measurements.csv, and when
// present surface.vtp and isobars.vtp; computes nothing of the centerline anew.
#include <string>
#include <vector>

namespace fc {

struct ReportOptions {
  std::string SurfaceFile;   // vessel surface when the folder has no surface.vtp (STL, VTP, OBJ, PLY)
  int Width = 1200;
  int Height = 900;
};

struct ReportFiles {
  std::vector<std::string> Written;   // every file written, index.html last
  std::vector<std::string> Skipped;   // pictures left out, with why
};

// Writes into reportFolder (created when missing): centerline.png,
// isobars.png (when isobars.vtp exists), radius-OUTLETID.png per path and
// index.html. Throws InputError for a folder that is not extract output,
// ComputeError when no display is available for rendering.
ReportFiles WriteReport(const std::string& extractFolder, const std::string& reportFolder,
  const ReportOptions& options = ReportOptions());

} // namespace fc
