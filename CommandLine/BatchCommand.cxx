// flowcenterline batch LIST.csv -o DIR: many extract runs, unattended.
//
// Each case runs as its own `flowcenterline extract` process, so a case that
// fails, runs out of memory or even crashes cannot take the batch down, and
// its memory is returned before the next one. A case is done when its folder
// holds the "completed" marker, written last, after extract exited 0; a
// second batch run over the same DIR skips done cases and retries the rest.
#include "AtomicFile.h"
#include "Commands.h"
#include "Csv.h"
#include "Errors.h"
#include "TextFile.h"

#include <vtksys/Process.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fc {

namespace {

const char* const CompletedMarker = "completed";
const char* const LogName = "log.txt";

struct BatchCase {
  int Row = 0;              // line of the list, for messages
  std::string Name;         // folder under DIR
  std::string Input;
  std::string Inlet;        // "X,Y,Z" or empty
  std::vector<std::string> Outlets;
  std::vector<std::string> Options;
};

struct CaseOutcome {
  std::string Status;       // ok, done-earlier, failed, crashed, timeout, interrupted, not-run
  int ExitCode = 0;
  std::string Error;
  double Seconds = 0;
};

std::string Trim(const std::string& text)
{
  const size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos)
  {
    return std::string();
  }
  return text.substr(begin, text.find_last_not_of(" \t\r\n") - begin + 1);
}

std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::vector<std::string> Split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator))
  {
    part = Trim(part);
    if (!part.empty())
    {
      parts.push_back(part);
    }
  }
  return parts;
}

std::vector<std::string> SplitWhitespace(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (stream >> part)
  {
    parts.push_back(part);
  }
  return parts;
}

// A folder name from a case name or an input path: its stem, with anything
// but letters, digits, '-', '_' and '.' replaced by '_'.
std::string FolderName(const std::string& text)
{
  std::string name = text;
  const size_t slash = name.find_last_of('/');
  if (slash != std::string::npos)
  {
    name = name.substr(slash + 1);
  }
  for (const char* extension : { ".seg.nrrd", ".nii.gz", ".vtp", ".stl", ".obj", ".ply", ".nrrd", ".nhdr", ".nii", ".mha", ".mhd" })
  {
    const size_t length = std::strlen(extension);
    if (name.size() > length && Lower(name.substr(name.size() - length)) == extension)
    {
      name = name.substr(0, name.size() - length);
      break;
    }
  }
  for (char& c : name)
  {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
    {
      c = '_';
    }
  }
  if (name.empty() || name == "." || name == "..")
  {
    name = "case";
  }
  return name;
}

std::vector<BatchCase> ReadCaseList(const std::string& path)
{
  const std::vector<CsvRecord> records = ReadCsvFile(path).Records;
  std::vector<std::string> columns = { "input", "inlet", "outlets", "options" };
  size_t first = 0;
  if (!records.empty() && !records[0].Fields.empty() &&
    (Lower(records[0].Fields[0]) == "input" || Lower(records[0].Fields[0]) == "case"))
  {
    columns.clear();
    for (const std::string& column : records[0].Fields)
    {
      const std::string name = Lower(column);
      if (name != "case" && name != "input" && name != "inlet" && name != "outlets" && name != "options")
      {
        throw InputError(path + ":" + std::to_string(records[0].Line) + ": unknown column '" + column +
          "' (columns: case, input, inlet, outlets, options)");
      }
      columns.push_back(name);
    }
    first = 1;
  }
  const std::string folder = path.find('/') == std::string::npos ? std::string() : path.substr(0, path.rfind('/') + 1);
  std::vector<BatchCase> cases;
  std::set<std::string> names;
  for (size_t r = first; r < records.size(); ++r)
  {
    const CsvRecord& record = records[r];
    const std::string where = path + ":" + std::to_string(record.Line);
    if (record.Fields.size() > columns.size())
    {
      throw InputError(where + ": " + std::to_string(record.Fields.size()) + " fields, but the list has " +
        std::to_string(columns.size()) + " columns (quote fields holding commas: \"X,Y,Z\")");
    }
    std::map<std::string, std::string> values;
    for (size_t c = 0; c < record.Fields.size(); ++c)
    {
      values[columns[c]] = record.Fields[c];
    }
    BatchCase item;
    item.Row = record.Line;
    item.Input = values["input"];
    if (item.Input.empty())
    {
      throw InputError(where + ": no input file");
    }
    if (item.Input[0] != '/' && !folder.empty())
    {
      item.Input = folder + item.Input; // relative to the list
    }
    item.Inlet = values["inlet"];
    item.Outlets = Split(values["outlets"], ';');
    item.Options = SplitWhitespace(values["options"]);
    for (const std::string& option : item.Options)
    {
      if (option == "-o" || option == "--output")
      {
        throw InputError(where + ": options must not name the output (the batch gives each case its folder)");
      }
    }
    std::string name = FolderName(values.count("case") && !values["case"].empty() ? values["case"] : values["input"]);
    const std::string base = name;
    for (int k = 2; names.count(name); ++k)
    {
      name = base + "-" + std::to_string(k);
    }
    names.insert(name);
    item.Name = name;
    cases.push_back(item);
  }
  if (cases.empty())
  {
    throw InputError(path + ": the case list holds no cases");
  }
  return cases;
}

bool Exists(const std::string& path)
{
  return vtksys::SystemTools::FileExists(path);
}

std::string ReadSmallFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The last "flowcenterline: ..." line of a case's log: its error.
std::string LastError(const std::string& logPath)
{
  std::ifstream in(logPath);
  std::string line, error;
  while (std::getline(in, line))
  {
    if (line.compare(0, 16, "flowcenterline: ") == 0)
    {
      error = line.substr(16);
    }
  }
  return error;
}

// The running flowcenterline, to start each case with (portable: no /proc).
std::string SelfPath(const char* argv0)
{
  const std::string given = argv0 ? argv0 : "flowcenterline";
  if (given.find_first_of("/\\") != std::string::npos)
  {
    return vtksys::SystemTools::CollapseFullPath(given);
  }
  const std::string found = vtksys::SystemTools::FindProgram(given);
  return found.empty() ? given : found;
}

CaseOutcome RunCase(const std::string& tool, const BatchCase& item, const std::string& folder, double timeoutSeconds)
{
  std::vector<std::string> arguments = { tool, "extract", item.Input };
  if (!item.Inlet.empty())
  {
    arguments.insert(arguments.end(), { "--inlet", item.Inlet });
  }
  for (const std::string& outlet : item.Outlets)
  {
    arguments.insert(arguments.end(), { "--outlet", outlet });
  }
  arguments.insert(arguments.end(), item.Options.begin(), item.Options.end());
  arguments.insert(arguments.end(), { "-o", folder });
  std::vector<const char*> argv;
  for (const std::string& argument : arguments)
  {
    argv.push_back(argument.c_str());
  }
  argv.push_back(nullptr);

  const std::string logPath = folder + "/" + LogName;
  CaseOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  // kwsys runs the child on every platform; what it prints goes to the case log.
  std::ofstream log(logPath, std::ios::binary | std::ios::trunc);
  std::unique_ptr<vtksysProcess, void (*)(vtksysProcess*)> process(vtksysProcess_New(), vtksysProcess_Delete);
  vtksysProcess_SetCommand(process.get(), argv.data());
  vtksysProcess_SetOption(process.get(), vtksysProcess_Option_HideWindow, 1);
  vtksysProcess_Execute(process.get());
  if (vtksysProcess_GetState(process.get()) == vtksysProcess_State_Error)
  {
    throw ComputeError("batch: cannot run " + tool + ": " + vtksysProcess_GetErrorString(process.get()));
  }
  bool timedOut = false, forwarded = false;
  for (;;)
  {
    char* data = nullptr;
    int length = 0;
    double wait = 0.05;
    const int pipe = vtksysProcess_WaitForData(process.get(), &data, &length, &wait);
    if (pipe == vtksysProcess_Pipe_None)
    {
      break; // both pipes closed: the child has ended
    }
    if (pipe == vtksysProcess_Pipe_STDOUT || pipe == vtksysProcess_Pipe_STDERR)
    {
      log.write(data, length);
      log.flush();
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (InterruptRequested && !forwarded)
    {
      // Ctrl-C reaches the whole process group; a kill of the batch alone
      // is passed on, so the case stops at its next check and writes nothing.
      forwarded = true;
      vtksysProcess_Interrupt(process.get());
    }
    if (timeoutSeconds > 0 && elapsed > timeoutSeconds && !timedOut)
    {
      timedOut = true;
      vtksysProcess_Kill(process.get());
    }
  }
  vtksysProcess_WaitForExit(process.get(), nullptr);
  log.close();
  outcome.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int state = vtksysProcess_GetState(process.get());
  if (state == vtksysProcess_State_Exited && !timedOut)
  {
    outcome.ExitCode = vtksysProcess_GetExitValue(process.get());
    outcome.Status = outcome.ExitCode == 0 ? "ok" : outcome.ExitCode == 4 ? "interrupted" : "failed";
    if (outcome.ExitCode != 0)
    {
      outcome.Error = LastError(logPath);
      if (outcome.Error.empty())
      {
        outcome.Error = "exit status " + std::to_string(outcome.ExitCode) + " (see " + logPath + ")";
      }
    }
  }
  else if (timedOut)
  {
    outcome.ExitCode = 128 + 9;
    outcome.Status = "timeout";
    char text[96];
    std::snprintf(text, sizeof(text), "stopped after %.0f s (--case-timeout)", timeoutSeconds);
    outcome.Error = text;
  }
  else
  {
    // An exception (a crash: signal on POSIX, an access violation on Windows).
    outcome.ExitCode = vtksysProcess_GetExitException(process.get()) == vtksysProcess_Exception_Fault ? 128 + 11 : 128 + 6;
    outcome.Status = "crashed";
    outcome.Error = std::string("crashed: ") + vtksysProcess_GetExceptionString(process.get());
  }
  return outcome;
}

// The summary holds one line per case: line breaks in a message become spaces.
std::string OneLine(std::string text)
{
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

void WriteSummary(const std::string& path, const std::vector<BatchCase>& cases, const std::vector<CaseOutcome>& outcomes)
{
  std::string text = "case,status,exit_code,error,seconds\n";
  for (size_t i = 0; i < cases.size(); ++i)
  {
    char seconds[32];
    std::snprintf(seconds, sizeof(seconds), "%.2f", outcomes[i].Seconds);
    text += CsvRow({ cases[i].Name, outcomes[i].Status, std::to_string(outcomes[i].ExitCode), OneLine(outcomes[i].Error), seconds });
  }
  WriteTextFile(text, path);
}

void PrintHelp()
{
  std::printf(
    "usage: flowcenterline batch LIST.csv -o DIR [--case-timeout SECONDS] [--quiet]\n\n"
    "Runs `flowcenterline extract` for every case of LIST.csv, each in DIR/<case>/, continuing past\n"
    "failing cases. LIST.csv columns: input,inlet,outlets,options (or a header line naming them,\n"
    "optionally with a 'case' column for the folder name):\n"
    "  input    surface or labelmap file (relative paths are relative to LIST.csv)\n"
    "  inlet    \"X,Y,Z\" (quoted: it holds commas), or empty when extract finds the ends itself\n"
    "  outlets  \"X,Y,Z;X,Y,Z;...\"\n"
    "  options  further extract options, separated by spaces (e.g. --cells-across 8)\n"
    "Lines starting with # are comments. Each case folder gets extract's outputs, log.txt (its\n"
    "standard error) and, written last on success, the marker 'completed'. Running the same batch\n"
    "again skips completed cases and retries the others. DIR/summary.csv lists case, status (ok,\n"
    "done-earlier, failed, crashed, timeout, interrupted, not-run), exit_code, error and seconds;\n"
    "it is rewritten after every case.\n"
    "Exit status: 0 every case done, 3 some case failed, 4 interrupted, 1/2 bad usage or list.\n"
    "This is the single-machine path. For a cohort table and plots, many cores or a Slurm cluster,\n"
    "the Snakemake workflow in Workflow/ takes the same list (README.md, \"Cohorts\").\n");
}

} // namespace

int RunBatchCommand(int argc, char** argv)
{
  std::string list, output;
  double timeoutSeconds = 0;
  bool quiet = false;
  for (int i = 2; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--help" || argument == "-h")
    {
      PrintHelp();
      return 0;
    }
    if ((argument == "-o" || argument == "--output") && i + 1 < argc)
    {
      output = argv[++i];
    }
    else if (argument == "--case-timeout" && i + 1 < argc)
    {
      char* end = nullptr;
      timeoutSeconds = std::strtod(argv[++i], &end);
      if (*end != '\0' || !std::isfinite(timeoutSeconds) || timeoutSeconds <= 0)
      {
        throw InputError(std::string("--case-timeout: '") + argv[i] + "' is not a number of seconds");
      }
    }
    else if (argument == "--quiet")
    {
      quiet = true;
    }
    else if (!argument.empty() && argument[0] != '-' && list.empty())
    {
      list = argument;
    }
    else
    {
      throw InputError("batch: unknown or incomplete option " + argument + " (see flowcenterline batch --help)");
    }
  }
  if (list.empty() || output.empty())
  {
    throw InputError("batch: give the case list and the output folder: flowcenterline batch LIST.csv -o DIR");
  }
  const std::vector<BatchCase> cases = ReadCaseList(list);
  MakeDirectories(output);
  const std::string tool = SelfPath(argv[0]);
  const std::string summary = output + "/summary.csv";

  std::vector<CaseOutcome> outcomes(cases.size());
  for (CaseOutcome& outcome : outcomes)
  {
    outcome.Status = "not-run";
  }
  int failed = 0;
  bool interrupted = false;
  for (size_t i = 0; i < cases.size(); ++i)
  {
    const BatchCase& item = cases[i];
    const std::string folder = output + "/" + item.Name;
    CaseOutcome& outcome = outcomes[i];
    if (Exists(folder + "/" + CompletedMarker))
    {
      outcome.Status = "done-earlier";
      outcome.Seconds = std::atof(ReadSmallFile(folder + "/" + CompletedMarker).c_str());
    }
    else if (InterruptRequested)
    {
      interrupted = true;
      break;
    }
    else
    {
      MakeDirectories(folder);
      outcome = RunCase(tool, item, folder, timeoutSeconds);
      if (outcome.Status == "ok")
      {
        char seconds[32];
        std::snprintf(seconds, sizeof(seconds), "%.3f\n", outcome.Seconds);
        WriteTextFile(seconds, folder + "/" + CompletedMarker); // last: the case is done
      }
      else if (outcome.Status == "interrupted" || InterruptRequested)
      {
        outcome.Status = "interrupted";
        interrupted = true;
      }
      else
      {
        ++failed;
      }
    }
    if (!quiet)
    {
      std::fprintf(stderr, "[%zu/%zu] %s: %s (%.1f s)%s%s\n", i + 1, cases.size(), item.Name.c_str(),
        outcome.Status.c_str(), outcome.Seconds, outcome.Error.empty() ? "" : ": ", outcome.Error.c_str());
    }
    WriteSummary(summary, cases, outcomes);
    if (interrupted)
    {
      break;
    }
  }
  WriteSummary(summary, cases, outcomes);
  if (interrupted)
  {
    std::fprintf(stderr, "flowcenterline: batch interrupted; run it again to continue (%s)\n", summary.c_str());
    return 4;
  }
  if (failed > 0)
  {
    std::fprintf(stderr, "flowcenterline: %d of %zu cases failed (%s)\n", failed, cases.size(), summary.c_str());
    return 3;
  }
  if (!quiet)
  {
    std::fprintf(stderr, "all %zu cases done (%s)\n", cases.size(), summary.c_str());
  }
  return 0;
}

} // namespace fc
