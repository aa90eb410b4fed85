// flowcenterline: vessel centerlines from steady flow, without a GUI.
//
// Exit status: 0 success, 1 usage, 2 bad input, 3 a stage failed,
// 4 interrupted. Errors go to standard error as "flowcenterline: ...".
#include "Commands.h"
#include "Errors.h"
#include "RunSupport.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace {

void RequestInterrupt(int)
{
  fc::InterruptRequested = true;
}

void PrintUsage(FILE* stream)
{
  std::fprintf(stream,
    "usage: flowcenterline COMMAND [options]\n\n"
    "Commands:\n"
    "  extract   centerlines of a vessel surface: flow -> isobaric surfaces -> tree -> splines\n"
    "  flow      boundaries, lumen mesh and steady flow only; writes the flow field (.vtu)\n"
    "  path      the route from the inlet to one outlet, resampled, for surgical planning\n"
    "  report    pictures and an HTML page of an extract result\n"
    "  batch     many cases from a CSV list, continuing past failures, resumable\n"
    "  phantom   writes a test vessel with an analytic centerline and prints its endpoints\n\n"
    "flowcenterline COMMAND --help shows a command's options.\n");
}

// Errors of the later stages speak of "the vessel surface" or "the inlet";
// in a batch log the input file must be named too.
std::string NameInput(int argc, char** argv, const std::string& message)
{
  const std::string command = argv[1];
  if (argc < 3 || argv[2][0] == '-' || (command != "extract" && command != "flow" && command != "path"))
  {
    return message;
  }
  const std::string input = argv[2];
  const std::string name = input.substr(input.find_last_of('/') + 1);
  return message.find(name) != std::string::npos ? message : input + ": " + message;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))
  {
    PrintUsage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 1 : 0;
  }
  std::signal(SIGINT, RequestInterrupt);
  std::signal(SIGTERM, RequestInterrupt);
  const std::string command = argv[1];
  return fc::RunReportingErrors(
    "flowcenterline",
    [&]() {
      if (command == "flow")
      {
        return fc::RunFlowCommand(argc, argv);
      }
      if (command == "extract")
      {
        return fc::RunExtractCommand(argc, argv);
      }
      if (command == "phantom")
      {
        return fc::RunPhantomCommand(argc, argv);
      }
      if (command == "path")
      {
        return fc::RunPathCommand(argc, argv);
      }
      if (command == "report")
      {
        return fc::RunReportCommand(argc, argv);
      }
      if (command == "batch")
      {
        return fc::RunBatchCommand(argc, argv);
      }
      std::fprintf(stderr, "flowcenterline: unknown command '%s'\n", command.c_str());
      PrintUsage(stderr);
      return 1;
    },
    [&](const std::string& message) { return NameInput(argc, argv, message); });
}
