#pragma once
// Where the flowcenterline-tetgen helper is (TetGenRunner.h runs TetGen in
// it): beside the program that meshes, so the tool, the viewer and the Slicer
// module each find the one installed with them.
#include <string>
#include <vector>

namespace fc {

// The file name of the helper on this platform ("flowcenterline-tetgen" or
// "flowcenterline-tetgen.exe").
std::string TetGenExecutableName();

// The helper in the first of these folders that holds one; empty when none
// does (TetGen then runs in process).
std::string FindTetGenExecutable(const std::vector<std::string>& folders);

// The helper beside a program (its argv[0], resolved through PATH when it
// has no folder), else where this build tree put it; empty when neither.
std::string FindTetGenExecutableBeside(const std::string& program);

} // namespace fc
