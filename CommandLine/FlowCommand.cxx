// flowcenterline flow SURFACE --inlet ... --outlet ... -o flow.vtu
// Boundaries, lumen mesh and steady flow; writes the mesh with pressure and velocity.
#include "AtomicFile.h"
#include "Commands.h"
#include "CommandLineOptions.h"
#include "Errors.h"
#include "FlowFieldWriter.h"
#include "RunSupport.h"

#include <cstdio>
#include <cstring>
#include <filesystem>

namespace fc {

int RunFlowCommand(int argc, char** argv)
{
  if (argc > 2 && (!std::strcmp(argv[2], "--help") || !std::strcmp(argv[2], "-h")))
  {
    std::printf("usage: flowcenterline flow SURFACE --inlet X,Y,Z --outlet X,Y,Z [--outlet ...] -o flow.vtu [options]\n\n"
                "Cuts and caps the inlet and outlets, meshes the lumen with tetrahedra and solves steady\n"
                "incompressible flow. Writes flow.vtu: the mesh with point data pressure (Pa) and velocity\n"
                "(mm/s) and cell data BoundaryId (0 wall, 1 inlet, 2.. outlets; -1 tetrahedra).\n"
                "SURFACE: STL, VTP, OBJ or PLY.\n\n%s",
      SharedOptionsHelp());
    return 0;
  }
  CommandLineOptions options = ParseCommandLine(argc, argv, 2);
  if (options.Output.empty())
  {
    throw InputError("give the output file with -o flow.vtu");
  }
  if (options.Output.size() < 4 || options.Output.substr(options.Output.size() - 4) != ".vtu")
  {
    throw InputError(options.Output + ": the flow field is written as VTK unstructured grid; name it *.vtu");
  }
  const vtkSmartPointer<vtkPolyData> surface = ReadInputSurface(options);
  FlowCenterlinePipeline pipeline;
  ConnectPipeline(pipeline, options);
  const PipelineResult result = pipeline.RunFlow(surface, options.Pipeline);
  // As extract makes its output folder: only once there is something to put in it.
  MakeDirectories(std::filesystem::u8path(options.Output).parent_path().u8string());
  WriteFlowField(options.Output, result.Mesh, result.Flow);
  WriteDetectedEndpoints(options);

  const FlowField& flow = result.Flow;
  std::fprintf(stderr, "%d tetrahedra, %d points; inflow %.6g mm^3/s, outflow %.6g mm^3/s; inlet pressure %.6g Pa\n",
    result.Mesh.NumberOfTetrahedra(), result.Mesh.NumberOfPoints(), flow.Inflow(), flow.Outflow(),
    flow.BoundaryMeanPressure.count(InletId) ? flow.BoundaryMeanPressure.at(InletId) : 0.0);
  if (options.SummaryJson)
  {
    std::printf("{\"status\":\"ok\",\"tetrahedra\":%d,\"points\":%d,\"inflow\":%.9g,\"outflow\":%.9g,"
                "\"reynolds\":%.6g,\"linear_iterations\":%d,\"timings_s\":{",
      result.Mesh.NumberOfTetrahedra(), result.Mesh.NumberOfPoints(), flow.Inflow(), flow.Outflow(),
      flow.ReynoldsNumber, flow.LinearIterations);
    for (size_t i = 0; i < result.StageSeconds.size(); ++i)
    {
      std::printf("%s\"%s\":%.4f", i ? "," : "", result.StageSeconds[i].first.c_str(), result.StageSeconds[i].second);
    }
    std::printf("}}\n");
  }
  return 0;
}

} // namespace fc
