#pragma once
// The subcommands of flowcenterline. Each returns the exit status and throws
// fc::InputError / fc::ComputeError / fc::Cancelled, which main() reports.
#include <atomic>

namespace fc {

// Set by SIGINT/SIGTERM; long runs stop at their next progress check.
extern std::atomic<bool> InterruptRequested;
// Progress as a Slicer CLI module reports it: <filter-progress> lines on
// standard output (FlowCenterlineCLI), instead of lines on standard error.
extern bool SlicerProgressOutput;

int RunFlowCommand(int argc, char** argv);
int RunExtractCommand(int argc, char** argv);
int RunPhantomCommand(int argc, char** argv);
int RunPathCommand(int argc, char** argv);
int RunReportCommand(int argc, char** argv);
int RunBatchCommand(int argc, char** argv);

} // namespace fc
