#include "RunSupport.h"
#include "Commands.h"
#include "Errors.h"
#include "SurfaceReader.h"

#include <cstdio>
#include <memory>
#include <thread>

namespace fc {

vtkSmartPointer<vtkPolyData> ReadInputSurface(const CommandLineOptions& options)
{
  if (options.Input.empty())
  {
    throw InputError("no input surface given (see --help)");
  }
  return ReadSurface(options.Input);
}

void ConnectPipeline(FlowCenterlinePipeline& pipeline, const CommandLineOptions& options)
{
  auto last = std::make_shared<std::string>();
  const bool quiet = options.Quiet;
  pipeline.SetProgressCallback([&pipeline, last, quiet](const std::string& stage, double fraction, const std::string& detail) {
    if (InterruptRequested)
    {
      pipeline.Cancel();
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
