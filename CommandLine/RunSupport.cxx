#include "RunSupport.h"
#include "Commands.h"
#include "Errors.h"
#include "AtomicFile.h"
#include "Markups.h"
#include "VesselInput.h"

#include <cstdio>
#include <memory>
#include <thread>

namespace fc {

namespace {

VesselInputOptions InputOptions(const CommandLineOptions& options)
{
  VesselInputOptions input;
  input.Labelmap.SegmentName = options.SegmentName;
  input.Labelmap.Selection.Label = options.Label;
  input.Labelmap.Selection.Threshold = options.Threshold;
  input.AutoEndpoints = options.AutoEndpoints;
  input.CapIds = options.CapIds;
  const std::vector<Eigen::Vector3d>& given = options.Pipeline.Endpoints;
  if (options.InletGiven && !given.empty())
  {
    input.Inlet = given.front();
    input.Outlets.assign(given.begin() + 1, given.end());
  }
  if (!options.EndpointsFile.empty())
  {
    std::vector<MarkedPoint> points;
    for (const MarkupsControlPoint& point : ReadPointListMarkups(options.EndpointsFile))
    {
      points.push_back({ point.Position, point.Selected });
    }
    SetEndpointsFromMarkedPoints(points, input, options.EndpointsFile);
  }
  return input;
}

bool HasExtension(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  return dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
}

} // namespace

vtkSmartPointer<vtkPolyData> ReadInputSurface(CommandLineOptions& options)
{
  const VesselInput input = ReadVesselInput(options.Input, InputOptions(options));
  if (!options.Quiet)
  {
    for (const std::string& note : input.Notes)
    {
      std::fprintf(stderr, "note: %s\n", note.c_str());
    }
  }
  options.Pipeline.Endpoints = input.Endpoints;
  options.AutoEndpoints = options.AutoEndpoints && input.EndpointsDetected;
  return input.Surface;
}

void WriteDetectedEndpoints(const CommandLineOptions& options)
{
  if (!options.AutoEndpoints)
  {
    return;
  }
  std::string folder = options.Output.empty() ? std::string(".") : options.Output;
  if (!options.Output.empty() && HasExtension(options.Output))
  {
    const size_t slash = options.Output.find_last_of('/');
    folder = slash == std::string::npos ? std::string(".") : options.Output.substr(0, slash);
  }
  MakeDirectories(folder);
  std::vector<MarkupsControlPoint> points;
  for (size_t k = 0; k < options.Pipeline.Endpoints.size(); ++k)
  {
    MarkupsControlPoint point;
    point.Label = k == 0 ? "inlet" : "outlet " + std::to_string(k);
    point.Position = options.Pipeline.Endpoints[k];
    point.Selected = k != 0;
    point.Description = "found by --auto-endpoints";
    points.push_back(point);
  }
  const std::string path = folder + "/endpoints.mrk.json";
  WriteJsonFile(BuildPointListMarkups(points), path);
  if (!options.Quiet)
  {
    std::fprintf(stderr, "note: endpoints written to %s for review\n", path.c_str());
  }
}



vtkSmartPointer<vtkPolyData> ReadInputSurface(const CommandLineOptions& options)
{
  CommandLineOptions copy = options;
  const vtkSmartPointer<vtkPolyData> surface = ReadInputSurface(copy);
  if (copy.Pipeline.Endpoints != options.Pipeline.Endpoints)
  {
    throw InputError("this command needs the endpoints given with --inlet X,Y,Z --outlet X,Y,Z");
  }
  return surface;
}

int RunReportingErrors(const char* program, const std::function<int()>& run,
  const std::function<std::string(const std::string&)>& name)
{
  auto named = [&name](const char* message) { return name ? name(message) : std::string(message); };
  try
  {
    return run();
  }
  catch (const InputError& error)
  {
    std::fprintf(stderr, "%s: %s\n", program, named(error.what()).c_str());
    return 2;
  }
  catch (const ComputeError& error)
  {
    std::fprintf(stderr, "%s: %s\n", program, named(error.what()).c_str());
    return 3;
  }
  catch (const Cancelled&)
  {
    std::fprintf(stderr, "%s: interrupted; nothing was written\n", program);
    return 4;
  }
  catch (const std::exception& error)
  {
    std::fprintf(stderr, "%s: internal error: %s\n", program, error.what());
    return 3;
  }
}

std::atomic<bool> InterruptRequested{ false };
bool SlicerProgressOutput = false;

void ConnectPipeline(FlowCenterlinePipeline& pipeline, const CommandLineOptions& options)
{
  auto last = std::make_shared<std::string>();
  auto lastFraction = std::make_shared<double>(-1);
  const bool quiet = options.Quiet;
  if (!quiet && !options.TetGenNote.empty())
  {
    std::fprintf(stderr, "note: %s\n", options.TetGenNote.c_str());
  }
  pipeline.SetProgressCallback([&pipeline, last, lastFraction, quiet](
                                 const std::string& stage, double fraction, const std::string& detail) {
    if (InterruptRequested)
    {
      pipeline.Cancel();
    }
    if (SlicerProgressOutput)
    {
      // Slicer's progress bar; a line per 0.5 % is plenty.
      if (fraction - *lastFraction >= 0.005 || fraction >= 1.0)
      {
        std::printf("<filter-progress>%.4f</filter-progress>\n", fraction);
        std::fflush(stdout);
        *lastFraction = fraction;
      }
      return;
    }
    const std::string line = stage + (detail.empty() ? "" : ": " + detail);
    if (!quiet && line != *last)
    {
      std::fprintf(stderr, "[%3.0f%%] %s\n", 100 * fraction, line.c_str());
      *last = line;
    }
  });
}

} // namespace fc
