#pragma once
// What the subcommands share around a pipeline run: reading the input,
// printing progress on standard error, and forwarding Ctrl-C.
#include "CommandLineOptions.h"
#include "FlowCenterlinePipeline.h"

#include <vtkPolyData.h>

#include <functional>
#include <string>
#include <vtkSmartPointer.h>

namespace fc {

// Reads options.Input: a surface (STL, VTP, OBJ, PLY) or a labelmap / volume
// (NRRD, NIfTI, MetaImage, .seg.nrrd) through ITK, and resolves the
// endpoints into options.Pipeline.Endpoints: --inlet/--outlet, --endpoints
// FILE.mrk.json, ModelFaceID caps (--cap-ids), open rims, or
// --auto-endpoints (which also writes endpoints.mrk.json into the output
// folder, or beside the output file). Notes go to standard error unless quiet.
// InputError when the input is missing or unusable.
vtkSmartPointer<vtkPolyData> ReadInputSurface(CommandLineOptions& options);
// For callers holding const options: the same reading; the endpoints must
// then be given with --inlet/--outlet (InputError otherwise).
vtkSmartPointer<vtkPolyData> ReadInputSurface(const CommandLineOptions& options);

// Connects progress (stderr, one line per change of stage or detail unless
// quiet) and interruption to the pipeline.
// After a successful run with --auto-endpoints: the endpoints found, as a
// Slicer point list endpoints.mrk.json beside the output, for review. (Written
// only on success, so a failed run leaves nothing behind.)
void WriteDetectedEndpoints(const CommandLineOptions& options);

void ConnectPipeline(FlowCenterlinePipeline& pipeline, const CommandLineOptions& options);

// Runs a program's body and maps what it throws to the exit status (InputError
// 2, ComputeError 3, Cancelled 4, anything else 3), printing "program: message"
// on standard error; name() may add the input file to a message.
int RunReportingErrors(const char* program, const std::function<int()>& run,
  const std::function<std::string(const std::string&)>& name = {});

} // namespace fc
