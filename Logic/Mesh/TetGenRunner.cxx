#include "TetGenRunner.h"

#include "Errors.h"
#include "SelfIntersections.h"
#include "TetGenExchange.h"

#include <vtksys/Process.h>

#include <array>
#include <csignal>
#include <filesystem>
#include <new>
#include <random>
#include <sstream>
#include <system_error>

namespace fc {

namespace {

const char* const OutOfMemoryMessage =
  "Tetrahedral meshing failed: out of memory (the mesh is too fine; lower CellsAcrossDiameter)";

[[noreturn]] void ThrowTetGenError(int code)
{
  if (code == 1)
  {
    throw ComputeError(OutOfMemoryMessage);
  }
  throw TetGenFailed("Tetrahedral meshing failed (TetGen error " + std::to_string(code) + "): " +
    TetGenErrorMeaning(code) + ". Check the surface for self-intersections and very small triangles.");
}

void RunInProcess(const std::string& switches, tetgenio& in, tetgenio& out)
{
  std::vector<char> buffer(switches.begin(), switches.end());
  buffer.push_back('\0');
  try
  {
    tetrahedralize(buffer.data(), &in, &out);
  }
  catch (int code)
  {
    ThrowTetGenError(code);
  }
  catch (const std::bad_alloc&)
  {
    throw ComputeError(OutOfMemoryMessage);
  }
}

// A fresh folder under the system's temporary folder, removed with all it
// holds when this goes out of scope (also on an exception or a cancel).
class TemporaryFolder {
public:
  TemporaryFolder()
  {
    std::error_code error;
    const std::filesystem::path base = std::filesystem::temp_directory_path(error);
    if (error)
    {
      throw ComputeError("Tetrahedral meshing failed: no temporary folder for TetGen's files (" + error.message() + ")");
    }
    std::random_device random;
    for (int attempt = 0; attempt < 100; ++attempt)
    {
      std::ostringstream name;
      name << "flowcenterline-tetgen-" << std::hex << random() << random();
      const std::filesystem::path candidate = base / name.str();
      if (std::filesystem::create_directory(candidate, error) && !error)
      {
        this->Path = candidate;
        return;
      }
    }
    throw ComputeError("Tetrahedral meshing failed: cannot create a folder for TetGen's files in " + base.string() +
      (error ? " (" + error.message() + ")" : std::string()));
  }
  ~TemporaryFolder()
  {
    std::error_code ignored;
    std::filesystem::remove_all(this->Path, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  std::string File(const char* name) const { return (this->Path / name).string(); }

private:
  std::filesystem::path Path;
};

// The child process; a running child is killed when this goes out of scope
// (vtksysProcess_Delete alone would wait for it).
class ChildProcess {
public:
  ChildProcess() : Process(vtksysProcess_New())
  {
    if (!this->Process)
    {
      throw std::bad_alloc();
    }
  }
  ~ChildProcess()
  {
    if (vtksysProcess_GetState(this->Process) == vtksysProcess_State_Executing)
    {
      vtksysProcess_Kill(this->Process);
      vtksysProcess_WaitForExit(this->Process, nullptr);
    }
    vtksysProcess_Delete(this->Process);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  vtksysProcess* Get() const { return this->Process; }

private:
  vtksysProcess* Process;
};

// vtksys on UNIX replaces this process's SIGINT and SIGTERM handlers while a
// child runs (with one that waits for every child and then dies of the
// signal) and restores them wrongly afterwards (SIGTERM to the default).
// This keeps the program's own: the tool's Ctrl-C stays a cancel, Slicer's
// handlers stay as they were. It must outlive the ChildProcess.
class KeepSignalHandlers {
public:
  KeepSignalHandlers() : Interrupt(Query(SIGINT)), Terminate(Query(SIGTERM)) {}
  ~KeepSignalHandlers() { this->Restore(); }
  KeepSignalHandlers(const KeepSignalHandlers&) = delete;
  KeepSignalHandlers& operator=(const KeepSignalHandlers&) = delete;
  void Restore() const
  {
    if (this->Interrupt != SIG_ERR)
    {
      std::signal(SIGINT, this->Interrupt);
    }
    if (this->Terminate != SIG_ERR)
    {
      std::signal(SIGTERM, this->Terminate);
    }
  }

private:
  using Handler = void (*)(int);
  static Handler Query(int signal)
  {
    const Handler current = std::signal(signal, SIG_IGN);
    if (current != SIG_ERR)
    {
      std::signal(signal, current);
    }
    return current;
  }
  Handler Interrupt;
  Handler Terminate;
};

// The last line the child printed, for messages.
std::string LastLine(const std::string& log)
{
  const size_t end = log.find_last_not_of(" \r\n\t");
  if (end == std::string::npos)
  {
    return std::string();
  }
  const size_t begin = log.find_last_of('\n', end);
  return log.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

// After a crash: the cheap self-intersection search on TetGen's input, to say
// where the surface crosses itself (TetGen 1.5 crashes on such surfaces
// rather than reporting them).
std::string DiagnoseCrash(const tetgenio& in, const std::string& how, const Progress& progress)
{
  const std::string crashed = "Tetrahedral meshing failed: TetGen crashed on this surface (" + how + ")";
  if (in.numberoffacets <= 0 || !in.facetlist || !in.pointlist)
  {
    return crashed + ".";
  }
  std::vector<Eigen::Vector3d> points(in.numberofpoints);
  for (int i = 0; i < in.numberofpoints; ++i)
  {
    points[i] = Eigen::Vector3d(in.pointlist[3 * i], in.pointlist[3 * i + 1], in.pointlist[3 * i + 2]);
  }
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(in.numberoffacets);
  for (int f = 0; f < in.numberoffacets; ++f)
  {
    const tetgenio::facet& facet = in.facetlist[f];
    if (facet.numberofpolygons != 1 || facet.polygonlist[0].numberofvertices != 3)
    {
      return crashed + ".";
    }
    const int* v = facet.polygonlist[0].vertexlist;
    triangles.push_back({v[0], v[1], v[2]});
  }
  const std::vector<TriangleIntersection> intersections = FindSelfIntersections(points, triangles, 1000, progress);
  if (intersections.empty())
  {
    return crashed + ", although no self-intersection was found: look for parts of the surface that nearly touch "
                     "and for very small or needle-shaped triangles, or repair the surface.";
  }
  const std::string count = intersections.size() >= 1000 ? "1000 or more" : std::to_string(intersections.size());
  return crashed + ": " + TetGenErrorMeaning(3) + " (" + count + " pairs of intersecting triangles, one near " +
    FormatPoint(intersections.front().Point.data()) +
    "). Repair the surface or move the cut planes away from the defect; the intersection check (on by default) "
    "reports this before meshing.";
}

void RunInHelper(const std::string& switches, tetgenio& in, tetgenio& out, const TetGenProcess& helper,
  const Progress& progress)
{
  const TemporaryFolder folder;
  const std::string inputFile = folder.File("input.fctg");
  const std::string outputFile = folder.File("output.fctg");
  WriteTetGenInput(inputFile, switches, in);
  progress.Check();

  const KeepSignalHandlers signalHandlers;
  ChildProcess child;
  vtksysProcess* process = child.Get();
  const char* command[] = { helper.Executable.c_str(), inputFile.c_str(), outputFile.c_str(), nullptr };
  vtksysProcess_SetCommand(process, command);
  vtksysProcess_SetOption(process, vtksysProcess_Option_HideWindow, 1);
  if (helper.TimeoutSeconds > 0)
  {
    vtksysProcess_SetTimeout(process, helper.TimeoutSeconds);
  }
  vtksysProcess_Execute(process);
  signalHandlers.Restore();

  // Whatever the helper prints (TetGen's complaints), the last few kB.
  std::string log;
  for (;;)
  {
    char* data = nullptr;
    int length = 0;
    double wait = 0.1;
    const int pipe = vtksysProcess_WaitForData(process, &data, &length, &wait);
    if (pipe == vtksysProcess_Pipe_None)
    {
      break;
    }
    if ((pipe == vtksysProcess_Pipe_STDOUT || pipe == vtksysProcess_Pipe_STDERR) && length > 0)
    {
      log.append(data, static_cast<size_t>(length));
      if (log.size() > 8192)
      {
        log.erase(0, log.size() - 4096);
      }
    }
    progress.Check(); // a cancel kills the helper (~ChildProcess)
  }
  vtksysProcess_WaitForExit(process, nullptr);
  signalHandlers.Restore();

  const std::string said = LastLine(log);
  switch (vtksysProcess_GetState(process))
  {
    case vtksysProcess_State_Exited:
    {
      const int exitValue = vtksysProcess_GetExitValue(process);
      if (exitValue == 0)
      {
        const int status = ReadTetGenOutput(outputFile, out);
        if (status != 0)
        {
          ThrowTetGenError(status);
        }
        return;
      }
      progress.Check();
      if (exitValue == 3)
      {
        throw ComputeError(OutOfMemoryMessage);
      }
      if (exitValue == 2) // it could not read or write its files
      {
        throw ComputeError("Tetrahedral meshing failed: " + helper.Executable + " exited with status " +
          std::to_string(exitValue) + (said.empty() ? std::string() : ": " + said));
      }
      // A crash caught by a handler in the helper (a sanitizer's exits 1).
      throw TetGenFailed(DiagnoseCrash(in, "exit status " + std::to_string(exitValue), progress));
    }
    case vtksysProcess_State_Exception:
    {
      progress.Check();
      if (vtksysProcess_GetExitException(process) == vtksysProcess_Exception_Interrupt)
      {
        throw Cancelled(); // Ctrl-C in a terminal reaches the helper too
      }
      // vtksys says "Segmentation fault", "Subprocess aborted", "Subprocess killed"...
      const std::string how = vtksysProcess_GetExceptionString(process);
      if (how.find("terminated") != std::string::npos)
      {
        throw ComputeError("Tetrahedral meshing failed: TetGen was stopped from outside (" + how + ")");
      }
      if (how.find("killed") != std::string::npos)
      {
        throw ComputeError("Tetrahedral meshing failed: TetGen was killed (" + how +
          "), most likely by the system for want of memory (the mesh is too fine; lower CellsAcrossDiameter)");
      }
      throw TetGenFailed(DiagnoseCrash(in, how, progress));
    }
    case vtksysProcess_State_Expired:
    {
      std::ostringstream limit;
      limit << helper.TimeoutSeconds;
      throw ComputeError("Tetrahedral meshing failed: TetGen did not finish within the time limit of " + limit.str() +
        " s (the mesh may be too fine; lower CellsAcrossDiameter)");
    }
    case vtksysProcess_State_Error:
      throw ComputeError("Tetrahedral meshing failed: cannot run " + helper.Executable + " (" +
        vtksysProcess_GetErrorString(process) + ")");
    default:
      progress.Check();
      throw ComputeError("Tetrahedral meshing failed: " + helper.Executable + " was stopped" +
        (said.empty() ? std::string() : " (" + said + ")"));
  }
}

} // namespace

std::string TetGenErrorMeaning(int code)
{
  switch (code)
  {
    case 1: return "out of memory";
    case 2: return "internal error in TetGen";
    case 3: return "input surface self-intersects";
    case 4: return "input surface has a feature too small for the mesh size (very short edge or nearly touching parts)";
    case 5: return "input surface has two facets too close to each other (nearly self-intersecting)";
    case 10: return "input surface is invalid (degenerate or duplicated triangles)";
    default: return "unknown TetGen error";
  }
}

void RunTetGen(const std::string& switches, tetgenio& in, tetgenio& out, const TetGenProcess& process,
  const Progress& progress)
{
  if (process.Executable.empty())
  {
    RunInProcess(switches, in, out);
  }
  else
  {
    RunInHelper(switches, in, out, process, progress);
  }
}

} // namespace fc
