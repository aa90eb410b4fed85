#include "PeerComparison.h"

#include "AtomicFile.h"
#include "CenterlinePolyData.h"

#include <vtksys/Process.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fcbench {

namespace {

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0;
  }
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string PointArgument(const Eigen::Vector3d& p)
{
  char text[96];
  std::snprintf(text, sizeof(text), "%.6g,%.6g,%.6g", p.x(), p.y(), p.z());
  return text;
}

// Runs a command with its output to files; false when it did not exit (timeout, crash).
bool RunProcess(const std::vector<std::string>& command, double timeoutSeconds, const std::string& stdoutPath,
  const std::string& stderrPath, int& exitCode)
{
  std::vector<const char*> argv;
  for (const std::string& arg : command)
  {
    argv.push_back(arg.c_str());
  }
  argv.push_back(nullptr);
  vtksysProcess* process = vtksysProcess_New();
  vtksysProcess_SetCommand(process, argv.data());
  vtksysProcess_SetPipeFile(process, vtksysProcess_Pipe_STDOUT, stdoutPath.c_str());
  vtksysProcess_SetPipeFile(process, vtksysProcess_Pipe_STDERR, stderrPath.c_str());
  if (timeoutSeconds > 0)
  {
    vtksysProcess_SetTimeout(process, timeoutSeconds);
  }
  vtksysProcess_Execute(process);
  vtksysProcess_WaitForExit(process, nullptr);
  const bool exited = vtksysProcess_GetState(process) == vtksysProcess_State_Exited;
  exitCode = exited ? vtksysProcess_GetExitValue(process) : -1;
  vtksysProcess_Delete(process);
  return exited;
}

std::string& MeasuringProgram()
{
  static std::string program;
  return program;
}

} // namespace

int MeasureChildMain(int argc, char** argv, int first)
{
  if (argc < first + 4 || std::string(argv[first + 2]) != "--")
  {
    std::fprintf(stderr, "usage: --measure-child LOG TIMEOUT -- COMMAND...\n");
    return 2;
  }
  const std::string log = argv[first];
  const double timeout = std::atof(argv[first + 1]);
  std::vector<std::string> command(argv + first + 3, argv + argc);
  const auto start = std::chrono::steady_clock::now();
  int exitCode = -1;
  RunProcess(command, timeout, log, log + ".err", exitCode);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // This process has had one child only: its ru_maxrss is that child's peak.
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  std::printf("FC-MEASURE %.4f %.2f %d\n", seconds, usage.ru_maxrss / 1024.0, exitCode);
  return 0;
}

ChildFigures MeasureChild(const std::vector<std::string>& command, const std::string& logPath, double timeoutSeconds)
{
  // This benchmark again, as a process whose only child is the command.
  std::vector<std::string> wrapper = { MeasuringProgram(), "--measure-child", logPath, std::to_string(timeoutSeconds), "--" };
  wrapper.insert(wrapper.end(), command.begin(), command.end());
  ChildFigures figures;
  const std::string figuresPath = logPath + ".measure";
  int exitCode = -1;
  if (!RunProcess(wrapper, 0, figuresPath, figuresPath + ".err", exitCode) || exitCode != 0)
  {
    return figures;
  }
  std::ifstream text(figuresPath);
  std::string tag;
  text >> tag >> figures.Seconds >> figures.PeakMegabytes >> figures.ExitCode;
  if (tag != "FC-MEASURE")
  {
    figures = ChildFigures();
  }
  return figures;
}

bool ComparePeer(const std::vector<BenchmarkShape>& shapes, const PeerOptions& options)
{
  namespace fs = std::filesystem;
  MeasuringProgram() = options.Self;
  bool allOurs = true;
  struct Row {
    std::string Name, Description;
    long long Triangles = 0;
    size_t Outlets = 0;
    double OurSeconds = 0, OurMegabytes = 0, PeerSeconds = 0, PeerMegabytes = 0;
    int OurFailures = 0, PeerFailures = 0;
  };
  std::vector<Row> rows;
  for (const BenchmarkShape& shape : shapes)
  {
    const std::string folder = options.Folder + "/" + shape.Name;
    fs::create_directories(folder);
    const std::string surfacePath = folder + "/surface.vtp";
    fc::WritePolyDataFile(shape.Surface, surfacePath);
    std::vector<std::string> endpoints;
    for (size_t k = 0; k < shape.Endpoints.size(); ++k)
    {
      endpoints.push_back(k == 0 ? "--inlet" : "--outlet");
      endpoints.push_back(PointArgument(shape.Endpoints[k]));
    }
    std::vector<std::string> ours = { options.Ours, "extract", surfacePath };
    ours.insert(ours.end(), endpoints.begin(), endpoints.end());
    ours.insert(ours.end(), { "-o", folder + "/ours" });
    ours.insert(ours.end(), options.OursExtra.begin(), options.OursExtra.end());
    std::vector<std::string> peer = { options.Peer, surfacePath };
    peer.insert(peer.end(), endpoints.begin(), endpoints.end());
    peer.insert(peer.end(), { "-o", folder + "/peer" });

    Row row;
    row.Name = shape.Name;
    row.Description = shape.Description;
    row.Triangles = shape.Surface->GetNumberOfPolys();
    row.Outlets = shape.Endpoints.size() - 1;
    std::vector<double> ourSeconds, ourMegabytes, peerSeconds, peerMegabytes;
    std::printf("\n%s: %s, %lld triangles, %zu outlets\n", shape.Name.c_str(), shape.Description.c_str(),
      row.Triangles, row.Outlets);
    for (const auto* command : { &ours, &peer })
    {
      std::string line;
      for (const std::string& arg : *command)
      {
        line += (line.empty() ? "" : " ") + arg;
      }
      std::printf("  %s: %s\n", command == &ours ? "ours" : "peer", line.c_str());
    }
    std::fflush(stdout);
    bool peerGaveUp = false;
    for (int run = 0; run < options.Runs; ++run)
    {
      // Alternate which program goes first, so that neither always meets the
      // machine's load of the other's aftermath.
      for (int turn = 0; turn < 2; ++turn)
      {
        const bool oursNow = (run + turn) % 2 == 0;
        if (!oursNow && peerGaveUp)
        {
          continue;
        }
        const ChildFigures figures =
          MeasureChild(oursNow ? ours : peer, folder + (oursNow ? "/ours" : "/peer") + ".log", options.TimeoutSeconds);
        std::printf("  run %d %-5s %8.2f s %8.1f MB  exit %d\n", run + 1, oursNow ? "ours" : "peer", figures.Seconds,
          figures.PeakMegabytes, figures.ExitCode);
        std::fflush(stdout);
        if (figures.ExitCode != 0)
        {
          (oursNow ? row.OurFailures : row.PeerFailures)++;
          // A peer that timed out will time out again: one try is enough.
          peerGaveUp = peerGaveUp || (!oursNow && figures.ExitCode < 0);
          continue;
        }
        (oursNow ? ourSeconds : peerSeconds).push_back(figures.Seconds);
        (oursNow ? ourMegabytes : peerMegabytes).push_back(figures.PeakMegabytes);
      }
    }
    row.OurSeconds = Median(ourSeconds);
    row.OurMegabytes = Median(ourMegabytes);
    row.PeerSeconds = Median(peerSeconds);
    row.PeerMegabytes = Median(peerMegabytes);
    allOurs = allOurs && row.OurFailures == 0;
    rows.push_back(row);
  }

  std::printf("\nmedians of %d alternating runs, whole process (read to write)\n", options.Runs);
  std::printf("| case | triangles | outlets | ours s | ours MB | peer s | peer MB | wall ours/peer | memory ours/peer |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const Row& row : rows)
  {
    auto figure = [](double value, int failures, const char* format) {
      char text[64];
      if (value <= 0 && failures > 0)
      {
        std::snprintf(text, sizeof(text), "failed");
      }
      else
      {
        std::snprintf(text, sizeof(text), format, value);
      }
      return std::string(text);
    };
    auto ratio = [](double a, double b) {
      char text[32];
      if (a > 0 && b > 0)
      {
        std::snprintf(text, sizeof(text), "%.2fx", a / b);
      }
      else
      {
        std::snprintf(text, sizeof(text), "-");
      }
      return std::string(text);
    };
    std::printf("| %s | %lld | %zu | %s | %s | %s | %s | %s | %s |\n", row.Name.c_str(), row.Triangles, row.Outlets,
      figure(row.OurSeconds, row.OurFailures, "%.2f").c_str(), figure(row.OurMegabytes, row.OurFailures, "%.0f").c_str(),
      figure(row.PeerSeconds, row.PeerFailures, "%.2f").c_str(), figure(row.PeerMegabytes, row.PeerFailures, "%.0f").c_str(),
      ratio(row.OurSeconds, row.PeerSeconds).c_str(), ratio(row.OurMegabytes, row.PeerMegabytes).c_str());
  }
  std::fflush(stdout);
  return allOurs;
}

} // namespace fcbench
