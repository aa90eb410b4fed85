// flowcenterline extract SURFACE --inlet ... --outlet ... -o OUTDIR
// The whole method: flow, isobaric surfaces, tree, splines, measurements, outputs.
#include "AtomicFile.h"
#include "CenterlineOutputs.h"
#include "CenterlinePolyData.h"
#include "IsobarOutput.h"
#include "Commands.h"
#include "CommandLineOptions.h"
#include "Errors.h"
#include "RunSupport.h"
#include "Summary.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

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
                "  surface.vtp               the capped surface (BoundaryId: 0 wall, 1 inlet, 2.. outlets)\n"
                "  isobars.vtp               isobaric surfaces (Level, Piece, Pressure)\n"
                "A failed run writes nothing and leaves earlier results in OUTDIR as they were.\n"
                "SURFACE: STL, VTP, OBJ or PLY.\n\n"
                "--estimate-memory: only cut the ends and print, as one JSON line on standard output, the\n"
                "lumen volume (mm^3), the expected tetrahedra and peak memory (bytes) of this run and the\n"
                "--max-memory limit it is checked against; writes nothing, -o is not needed. For schedulers\n"
                "(Workflow/ asks a cluster for memory and time from it).\n\n%s",
      SharedOptionsHelp());
    return 0;
  }
  // --estimate-memory is extract's own flag; the rest are the shared options.
  std::vector<char*> arguments;
  bool estimateOnly = false;
  for (int i = 0; i < argc; ++i)
  {
    if (i >= 2 && !std::strcmp(argv[i], "--estimate-memory"))
    {
      estimateOnly = true;
      continue;
    }
    arguments.push_back(argv[i]);
  }
  CommandLineOptions options = ParseCommandLine(static_cast<int>(arguments.size()), arguments.data(), 2);
  if (options.Output.empty() && !estimateOnly)
  {
    throw InputError("give the output folder with -o OUTDIR");
  }
  const vtkSmartPointer<vtkPolyData> surface = ReadInputSurface(options);
  FlowCenterlinePipeline pipeline;
  ConnectPipeline(pipeline, options);
  if (estimateOnly)
  {
    const MemoryEstimate estimate = pipeline.EstimateRun(surface, options.Pipeline);
    std::printf("{\"lumen_volume_mm3\": %.6g, \"tetrahedra\": %.0f, \"memory_bytes\": %.0f, \"limit_bytes\": %.0f}\n",
      estimate.LumenVolume, estimate.Tetrahedra, estimate.Bytes, MemoryGuard::LimitBytes());
    return 0;
  }
  PipelineResult result = pipeline.Run(surface, options.Pipeline);

  // Everything is computed before the first file is written. A new folder is
  // filled under a temporary name and renamed into place when complete; in an
  // existing folder each file replaces its predecessor only once written.
  const auto start = std::chrono::steady_clock::now();
  WriteOutputFolder(options.Output, [&](const std::string& folder) {
    WriteCenterlineOutputs(result.Centerline, result.Measurements, folder);
    // The capped surface and the isobaric surfaces, for the report and viewers.
    WritePolyDataFile(result.Capped.Surface, folder + "/surface.vtp");
    WriteIsobarSurfaces(result.Mesh, result.Flow.Pressure, folder + "/isobars.vtp");
  });
  result.StageSeconds.emplace_back("write", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());

  double total = 0;
  for (const auto& stage : result.StageSeconds)
  {
    total += stage.second;
  }
  if (!options.Quiet)
  {
    std::fprintf(stderr, "%zu branches, %zu outlets; %.2f s\n", result.Centerline.Branches.size(),
      result.Centerline.Boundaries.size() - 1, total);
  }
  if (options.SummaryJson)
  {
    std::printf("%s\n", BuildSummaryJsonLine(result.Centerline, &result.Measurements, result.StageSeconds).c_str());
  }
  return 0;
}

} // namespace fc
