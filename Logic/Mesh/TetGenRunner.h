#pragma once
// Runs TetGen's tetrahedralize() in this process or, safer, in the
// flowcenterline-tetgen helper process: TetGen 1.5 dereferences bad pointers
// on some inputs it cannot mesh (a self-intersecting surface above all), and
// in 3D Slicer a crash in this process ends the user's whole session. In the
// helper a crash is only a failed run: it becomes a ComputeError.
#include "Errors.h"
#include "Progress.h"

#include <tetgen.h>

#include <string>
#include <vector>

namespace fc {

struct TetGenProcess {
  // The flowcenterline-tetgen executable; empty: run TetGen in this process.
  std::string Executable;
  // Give up (and stop the helper) after this many seconds; 0: no limit.
  double TimeoutSeconds = 0;
};

// TetGen itself gave up on this surface or crashed on it (not memory, time
// or a helper that could not run): another way of meshing the same lumen,
// with TetGen free to split the wall, may still succeed.
class TetGenFailed : public ComputeError {
public:
  using ComputeError::ComputeError;
};

// What TetGen's thrown int means, for messages.
std::string TetGenErrorMeaning(int code);

// tetrahedralize(switches, in, out). TetGen's errors become ComputeErrors
// (out of memory too); an error code of TetGen's other than memory, and a
// crash, are TetGenFailed. Through the helper, a helper that is killed or
// exits without a result is a ComputeError saying so; when the surface
// self-intersects it names a point near the crossing (a cheap check that runs
// only after a crash). progress.Check() runs while the helper works: a
// cancel stops it and throws Cancelled. Files go to a temporary folder that
// is removed afterwards. (TetGenExecutable.h finds the helper.)
void RunTetGen(const std::string& switches, tetgenio& in, tetgenio& out, const TetGenProcess& process,
  const Progress& progress = Progress());

} // namespace fc
