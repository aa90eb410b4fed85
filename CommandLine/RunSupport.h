#pragma once
// What the subcommands share around a pipeline run: reading the input,
// printing progress on standard error, and forwarding Ctrl-C.
#include "CommandLineOptions.h"
#include "FlowCenterlinePipeline.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace fc {

// Reads the surface named by options.Input (InputError when missing).
vtkSmartPointer<vtkPolyData> ReadInputSurface(const CommandLineOptions& options);

// Connects progress (stderr, one line per change of stage or detail unless
// quiet) and interruption to the pipeline.
void ConnectPipeline(FlowCenterlinePipeline& pipeline, const CommandLineOptions& options);

} // namespace fc
