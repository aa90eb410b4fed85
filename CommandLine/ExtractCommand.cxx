// flowcenterline extract SURFACE --inlet ... --outlet ... -o OUTDIR
// The whole method: flow, isobaric surfaces, tree, splines, measurements, outputs.
#include "AtomicFile.h"
#include "CenterlineOutputs.h"
#include "Commands.h"
#include "CommandLineOptions.h"
#include "Errors.h"
#include "RunSupport.h"
#include "Summary.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>

namespace fc {

int RunExtractCommand(int argc, char** argv)
{
  if (argc > 2 && (!std::strcmp(argv[2], "--help") || !std::strcmp(argv[2], "-h")))
  {
    std::printf("usage: flowcenterline extract SURFACE --inlet X,Y,Z --outlet X,Y,Z [--outlet ...] -o OUTDIR [options]\n\n"
                "Extracts the centerline by simulating steady flow through the vessel. Writes to OUTDIR:\n"
                "  centerline.vtp            one polyline per branch segment (BranchId, ParentBranchId; Radius,\n"
                "                            EquivalentRadius, Pressure, Abscissa and VMTK's names as aliases)\n"
                "  paths.vtp                 one polyline per outlet, from the inlet (the route a catheter follows)\n"
                "  curves/branch-N.mrk.json  one Slicer Markups curve per branch segment (LPS)\n"
                "  endpoints.mrk.json        the inlet (unselected) and outlets (selected) as a Slicer point list\n"
                "  tree.json                 branches, parents, bifurcations, the branch path to each outlet\n"
                "  measurements.csv          per-branch length, tortuosity, curvature, radii\n"
                "A failed run writes nothing and leaves earlier results in OUTDIR as they were.\n"
                "SURFACE: STL, VTP, OBJ or PLY.\n\n%s",
      SharedOptionsHelp());
    return 0;
  }
  const CommandLineOptions options = ParseCommandLine(argc, argv, 2);
  if (options.Output.empty())
  {
    throw InputError("give the output folder with -o OUTDIR");
  }
  const vtkSmartPointer<vtkPolyData> surface = ReadInputSurface(options);
  FlowCenterlinePipeline pipeline;
  ConnectPipeline(pipeline, options);
  PipelineResult result = pipeline.Run(surface, options.Pipeline);

  // Everything is computed before the first file is written.
  const auto start = std::chrono::steady_clock::now();
  struct stat info;
  const bool folderExisted = stat(options.Output.c_str(), &info) == 0;
  try
  {
    WriteCenterlineOutputs(result.Centerline, result.Measurements, options.Output);
  }
  catch (...)
  {
    if (!folderExisted)
    {
      std::string command = options.Output;
      // Remove what this run created; an existing folder keeps its earlier files.
      std::remove((command + "/curves").c_str());
      std::remove(command.c_str());
    }
    throw;
  }
  result.StageSeconds.emplace_back("write", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());

  double total = 0;
  for (const auto& stage : result.StageSeconds)
  {
    total += stage.second;
  }
  std::fprintf(stderr, "%zu branches, %zu outlets; %.2f s\n", result.Centerline.Branches.size(),
    result.Centerline.Boundaries.size() - 1, total);
  if (options.SummaryJson)
  {
    std::printf("%s\n", BuildSummaryJsonLine(result.Centerline, &result.Measurements, result.StageSeconds).c_str());
  }
  return 0;
}

} // namespace fc
