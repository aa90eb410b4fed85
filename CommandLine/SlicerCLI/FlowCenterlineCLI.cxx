// FlowCenterlineCLI: the computation as a 3D Slicer CLI module, so that
// inside Slicer it runs in a process of its own (a crash in a stage, TetGen's
// included, ends this process, not Slicer) and can be scripted with
// slicer.cli.run.
//
//   FlowCenterlineCLI --xml     prints the SlicerExecutionModel description
//   FlowCenterlineCLI [--endpoints F.fcsv|F.mrk.json] [--auto-endpoints] [--output-folder DIR]
//                     [advanced flags] SURFACE.vtp CENTERLINE.vtp MEASUREMENTS.csv
//
// The flags are `flowcenterline extract`'s (the description writes them with "_"
// for "-", as Slicer requires; both are taken); the run is that command's, with
// progress as Slicer reads it (<filter-progress> on standard output). Exit
// status as flowcenterline's: 0, 1 usage, 2 bad input, 3 a stage failed, 4
// interrupted.
#include "Commands.h"
#include "Errors.h"
#include "FlowCenterlineCLIXml.h"
#include "FlowCenterlinePipeline.h"
#include "RunSupport.h"

#include <vtksys/SystemInformation.hxx>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string Number(double value)
{
  std::ostringstream text;
  text.precision(10);
  text << value;
  return text.str();
}

// The description, its defaults those of the library (one source for them).
std::string ModuleDescription()
{
  const fc::PipelineParameters defaults;
  const std::vector<std::pair<std::string, std::string>> values = {
    { "levels", std::to_string(defaults.Centerline.NumberOfLevels) },
    { "linkFactor", Number(defaults.Centerline.Tree.LinkRadiusFactor) },
    { "thinningAngle", Number(defaults.Centerline.Tree.ThinningAngleDegrees) },
    { "thinningDistance", Number(defaults.Centerline.Tree.ThinningDistanceFactor) },
    { "minQuality", Number(defaults.Centerline.MinimumTetrahedronQuality) },
    { "cellsAcross", Number(defaults.Mesh.CellsAcrossDiameter) },
    { "viscosity", Number(defaults.Flow.Viscosity) },
    { "density", Number(defaults.Flow.Density) },
    { "inletSpeed", Number(defaults.Flow.InletSpeed) },
  };
  std::string xml = fc::FlowCenterlineCLIXml;
  for (const auto& entry : values)
  {
    const std::string key = "@" + entry.first + "@";
    for (size_t at = xml.find(key); at != std::string::npos; at = xml.find(key))
    {
      xml.replace(at, key.size(), entry.second);
    }
  }
  return xml;
}

void RequestInterrupt(int)
{
  fc::InterruptRequested = true;
}

// Test-only: FLOWCENTERLINE_CLI_TEST_FAULT=abort makes the run end as a crash
// would (SIGABRT, after the first progress line), =hang makes it wait until
// it is killed (writing its process id to test-pid.txt in the output folder),
// so that the Slicer module's tests can check a crashing and a cancelled
// compute. Unset in normal use.
void ApplyTestFault(const std::string& outputFolder)
{
  const char* fault = std::getenv("FLOWCENTERLINE_CLI_TEST_FAULT");
  if (!fault || !*fault)
  {
    return;
  }
  std::printf("<filter-progress>0.01</filter-progress>\n");
  std::fflush(stdout);
  if (!std::strcmp(fault, "abort"))
  {
    std::fprintf(stderr, "FlowCenterlineCLI: FLOWCENTERLINE_CLI_TEST_FAULT=abort: aborting\n");
    std::fflush(stderr);
    std::abort();
  }
  if (!std::strcmp(fault, "hang"))
  {
    if (!outputFolder.empty())
    {
      std::ofstream(fs::u8path(outputFolder) / "test-pid.txt") << vtksys::SystemInformation().GetProcessId() << "\n";
    }
    for (;;)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
}

void CopyInto(const fs::path& from, const std::string& to)
{
  std::error_code error;
  fs::copy_file(from, fs::u8path(to), fs::copy_options::overwrite_existing, error);
  if (error)
  {
    throw fc::InputError(to + ": could not be written: " + error.message());
  }
}

int Run(int argc, char** argv)
{
  // Slicer passes the indexed parameters last, in index order: the surface,
  // then the two outputs.
  std::vector<std::string> flags, positional;
  std::string outputFolder;
  for (int i = 1; i < argc; ++i)
  {
    // Slicer's description parser allows only letters, digits and "_" in a
    // long flag: the description says --cells_across for extract's --cells-across.
    std::string argument = argv[i];
    if (argument.rfind("--", 0) == 0)
    {
      std::replace(argument.begin(), argument.end(), '_', '-');
    }
    if (argument == "--output-folder" && i + 1 < argc)
    {
      outputFolder = argv[++i];
    }
    else if (argument.rfind("--", 0) == 0)
    {
      flags.push_back(argument);
      const bool takesValue = argument != "--auto-endpoints" && argument != "--no-intersection-check" &&
        argument != "--navier-stokes" && argument != "--retetrahedralize";
      if (takesValue && i + 1 < argc)
      {
        flags.push_back(argv[++i]);
      }
    }
    else
    {
      positional.push_back(argument);
    }
  }
  if (positional.size() != 3)
  {
    std::fprintf(stderr, "usage: FlowCenterlineCLI [flags] SURFACE CENTERLINE.vtp MEASUREMENTS.csv (FlowCenterlineCLI --xml "
                         "describes them)\n");
    return 1;
  }

  ApplyTestFault(outputFolder);

  // extract into a fresh folder (the one asked for, or a temporary one),
  // then hand Slicer the two files it reads back.
  const bool keepFolder = !outputFolder.empty();
  const fs::path folder = keepFolder ? fs::u8path(outputFolder)
                                     : fs::temp_directory_path() / fs::u8path("FlowCenterlineCLI-" + std::to_string(std::hash<std::string>()(positional[1])));
  // argv[0] as ours: flowcenterline-tetgen is looked for beside this program.
  std::vector<std::string> arguments = { argv[0], "extract", positional[0] };
  arguments.insert(arguments.end(), flags.begin(), flags.end());
  // Quiet: Slicer logs anything on standard error as an error.
  arguments.insert(arguments.end(), { "--quiet", "-o", folder.u8string() });
  std::vector<char*> extractArgv;
  for (std::string& argument : arguments)
  {
    extractArgv.push_back(&argument[0]);
  }
  fc::SlicerProgressOutput = true;
  std::printf("<filter-start>\n<filter-name>FlowCenterline</filter-name>\n"
              "<filter-comment>centerline from steady flow</filter-comment>\n</filter-start>\n");
  std::fflush(stdout);
  const int status = fc::RunExtractCommand(static_cast<int>(extractArgv.size()), extractArgv.data());
  if (status == 0)
  {
    CopyInto(folder / "centerline.vtp", positional[1]);
    CopyInto(folder / "measurements.csv", positional[2]);
  }
  if (!keepFolder)
  {
    std::error_code ignored;
    fs::remove_all(folder, ignored);
  }
  std::printf("<filter-end>\n<filter-name>FlowCenterline</filter-name>\n</filter-end>\n");
  std::fflush(stdout);
  return status;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc >= 2 && !std::strcmp(argv[1], "--xml"))
  {
    std::fputs(ModuleDescription().c_str(), stdout);
    return 0;
  }
  std::signal(SIGINT, RequestInterrupt);
  std::signal(SIGTERM, RequestInterrupt);
  return fc::RunReportingErrors("FlowCenterlineCLI", [&]() { return Run(argc, argv); });
}
