#include "TetGenExecutable.h"

#include <vtksys/SystemTools.hxx>

namespace fc {

std::string TetGenExecutableName()
{
#ifdef _WIN32
  return "flowcenterline-tetgen.exe";
#else
  return "flowcenterline-tetgen";
#endif
}

std::string FindTetGenExecutable(const std::vector<std::string>& folders)
{
  for (const std::string& folder : folders)
  {
    if (folder.empty())
    {
      continue;
    }
    const std::string candidate = vtksys::SystemTools::CollapseFullPath(TetGenExecutableName(), folder);
    if (vtksys::SystemTools::FileExists(candidate, true))
    {
      return candidate;
    }
  }
  return std::string();
}

std::string FindTetGenExecutableBeside(const std::string& program)
{
  std::vector<std::string> folders;
  if (!program.empty())
  {
    // A bare name was found through PATH; a name with a folder is as given.
    const bool hasFolder = program.find_first_of("/\\") != std::string::npos;
    const std::string path =
      hasFolder ? vtksys::SystemTools::CollapseFullPath(program) : vtksys::SystemTools::FindProgram(program);
    if (!path.empty())
    {
      folders.push_back(vtksys::SystemTools::GetFilenamePath(path));
      folders.push_back(vtksys::SystemTools::GetFilenamePath(vtksys::SystemTools::GetRealPath(path)));
    }
  }
#ifdef FLOWCENTERLINE_TETGEN_BUILD_FOLDER
  // Programs of the build tree that sit in other folders (the viewer).
  folders.push_back(FLOWCENTERLINE_TETGEN_BUILD_FOLDER);
#endif
  return FindTetGenExecutable(folders);
}

} // namespace fc
