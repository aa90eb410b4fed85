#pragma once
// Whole-process comparison: `flowcenterline extract` and a peer centerline
// program (same arguments: SURFACE --inlet X,Y,Z --outlet X,Y,Z ... -o OUT)
// run on the same surface file, alternating, several times; medians of wall
// time and peak resident memory, and the ratios ours / peer.
#include "BenchmarkShapes.h"

#include <string>
#include <vector>

namespace fcbench {

struct PeerOptions {
  std::string Ours;                     // the flowcenterline program
  std::vector<std::string> OursExtra;   // further extract options (e.g. --cells-across 4)
  std::string Peer;                     // the peer program
  std::string Self;                     // this benchmark, which measures one child per call
  std::string Folder;                   // where surfaces and outputs go
  int Runs = 3;
  double TimeoutSeconds = 300;          // per run; a peer past it counts as "no result"
};

// One child's figures, as the measuring call prints them.
struct ChildFigures {
  double Seconds = 0;
  double PeakMegabytes = 0;
  int ExitCode = -1; // -1: did not finish (timeout, crash)
};

// Runs command (argv[0] the program) with its output to logPath, and returns
// its wall time and peak resident memory (getrusage of the only child).
ChildFigures MeasureChild(const std::vector<std::string>& command, const std::string& logPath, double timeoutSeconds);

// The measuring call's entry: `SELF --measure-child LOG TIMEOUT -- COMMAND...`;
// prints "FC-MEASURE seconds peakMB exitcode".
int MeasureChildMain(int argc, char** argv, int first);

// Writes each shape, runs both programs, prints a table; returns false when
// one of our runs failed.
bool ComparePeer(const std::vector<BenchmarkShape>& shapes, const PeerOptions& options);

} // namespace fcbench
