// flowcenterline path OUTDIR --to OUTLET [--step MM] [--format json|csv|mrk|vtp] [-o FILE]
// The inlet-to-outlet route for planning, from what extract wrote in OUTDIR.
#include "CenterlineReader.h"
#include "Commands.h"
#include "Errors.h"
#include "PathExport.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace fc {

namespace {
const char* const PathUsage =
  "usage: flowcenterline path OUTDIR --to OUTLET [--step MM] [--format json|csv|mrk|vtp] [-o FILE]\n\n"
  "Resamples the route from the inlet to one outlet of an extract output folder (centerline.vtp and\n"
  "tree.json in OUTDIR) at a fixed step, with per point: position, unit tangent, rotation-minimising\n"
  "(parallel transport) normal and binormal, radius, arc length from the inlet, curvature.\n"
  "  --to OUTLET     outlet id (2, 3, ...) or name (\"outlet 1\") as tree.json lists them\n"
  "  --step MM       sample spacing, default 1 mm\n"
  "  --format F      json (schema Resources/Schema/path-v1.json, default), csv, mrk (a Slicer curve,\n"
  "                  .mrk.json) or vtp (VMTK's array names: MaximumInscribedSphereRadius, Abscissas,\n"
  "                  ParallelTransportNormals, FrenetTangent, FrenetNormal, FrenetBinormal, Curvature, Torsion)\n"
  "  -o FILE         output file, default OUTDIR/path-OUTLETID.json (.csv, .mrk.json, .vtp); - for\n"
  "                  standard output (json and csv)\n";

double ParseStep(const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value) || value <= 0)
  {
    throw InputError("--step: '" + text + "' is not a positive length in mm");
  }
  return value;
}
} // namespace

int RunPathCommand(int argc, char** argv)
{
  std::string folder, to, output, formatName = "json";
  double step = 1.0;
  for (int i = 2; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--help" || argument == "-h")
    {
      std::printf("%s", PathUsage);
      return 0;
    }
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        throw InputError(argument + " needs a value");
      }
      return argv[++i];
    };
    if (argument == "--to") to = value();
    else if (argument == "--step") step = ParseStep(value());
    else if (argument == "--format") formatName = value();
    else if (argument == "-o" || argument == "--output") output = value();
    else if (argument.size() > 1 && argument[0] == '-') throw InputError("path: unknown option " + argument + " (see --help)");
    else if (folder.empty()) folder = argument;
    else throw InputError("path: give one output folder (got '" + folder + "' and '" + argument + "')");
  }
  if (folder.empty() || to.empty())
  {
    std::fprintf(stderr, "%s", PathUsage);
    throw InputError(folder.empty() ? "path: give the extract output folder" : "path: give the outlet with --to OUTLET");
  }
  const PathFormat format = ParsePathFormat(formatName);
  const CenterlineResult result = ReadCenterlineFolder(folder);
  const int outlet = FindOutlet(result, to);
  const PlanningPath path = BuildPlanningPath(result, outlet, step);
  if (output == "-")
  {
    if (format == PathFormat::Json) std::printf("%s\n", FormatJson(BuildPathJson(path)).c_str());
    else if (format == PathFormat::Csv) std::printf("%s", FormatPathCsv(path).c_str());
    else throw InputError("-o -: only json and csv go to standard output");
    return 0;
  }
  if (output.empty())
  {
    output = folder + "/path-" + std::to_string(outlet) + PathFormatExtension(format);
  }
  WritePlanningPath(path, format, output);
  std::fprintf(stderr, "%s: %zu points, %.1f mm from the inlet to %s\n", output.c_str(), path.Samples.size(),
    path.Samples.back().Abscissa - path.Samples.front().Abscissa, path.OutletName.c_str());
  return 0;
}

} // namespace fc
