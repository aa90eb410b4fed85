#pragma once
// Parsing of the options every subcommand shares: the input, the endpoints and
// the parameters of each stage. Unknown options and malformed values are
// InputErrors that name the option.
#include "FlowCenterlinePipeline.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fc {

struct CommandLineOptions {
  std::string Input;                  // surface file, labelmap, segmentation or volume
  // Input and endpoint options (read by ReadInputSurface):
  std::string SegmentName;            // --segment NAME (.seg.nrrd)
  std::optional<int> Label;           // --label N
  std::optional<std::pair<double, double>> Threshold; // --threshold LOW[,HIGH]
  std::string EndpointsFile;          // --endpoints FILE.mrk.json
  bool AutoEndpoints = false;         // --auto-endpoints
  std::vector<int> CapIds;            // --cap-ids ID,ID,...
  bool InletGiven = false;            // --inlet was given (Pipeline.Endpoints[0] is it)
  std::string Output;                 // -o: file (flow) or folder (extract)
  PipelineParameters Pipeline;
  bool SummaryJson = false;           // --summary-json: one JSON line on stdout
  bool Quiet = false;                 // --quiet: no progress on stderr
  std::string TetGenNote;             // why TetGen runs in process (no helper found), else empty
  std::vector<std::string> Positional;
  std::map<std::string, std::string> Extra; // subcommand-specific --key value pairs
};

// Parses argv[first..]. extraKeys: options (without "--") the subcommand
// takes besides the shared ones; each takes one value.
CommandLineOptions ParseCommandLine(int argc, char** argv, int first, const std::vector<std::string>& extraKeys = {});

// The shared options, for --help.
const char* SharedOptionsHelp();

} // namespace fc
