// Write-then-rename: a failed write leaves neither a half file nor a half
// folder, and never touches an earlier good result.
#include "AtomicFile.h"
#include "Errors.h"
#include "TestingMacros.h"

#include <dirent.h>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

std::string ReadAll(const std::string& path)
{
  std::ifstream stream(path);
  return std::string(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

void WriteText(const std::string& path, const std::string& text)
{
  fc::AtomicFile file(path);
  std::ofstream(file.TemporaryPath()) << text;
  file.Commit();
}

// Names in folder that contain ".tmp-" (leftover temporaries).
int CountTemporaries(const std::string& folder)
{
  int count = 0;
  if (DIR* dir = opendir(folder.c_str()))
  {
    while (dirent* entry = readdir(dir))
    {
      count += std::string(entry->d_name).find(".tmp-") != std::string::npos ? 1 : 0;
    }
    closedir(dir);
  }
  return count;
}

} // namespace

int main()
{
  const std::string root = fctest::OutputFile("AtomicFileTest");
  fc::RemoveTree(root);
  fc::MakeDirectories(root);

  // A committed file is in place; an uncommitted one leaves nothing.
  WriteText(root + "/a.txt", "first");
  FC_CHECK(ReadAll(root + "/a.txt") == "first");
  {
    fc::AtomicFile abandoned(root + "/a.txt");
    std::ofstream(abandoned.TemporaryPath()) << "half";
  }
  FC_CHECK(ReadAll(root + "/a.txt") == "first");
  FC_CHECK(CountTemporaries(root) == 0);

  // A new output folder appears only complete.
  const std::string fresh = root + "/fresh";
  fc::WriteOutputFolder(fresh, [](const std::string& folder) { WriteText(folder + "/x.txt", "x"); });
  FC_CHECK(ReadAll(fresh + "/x.txt") == "x");
  FC_CHECK(CountTemporaries(root) == 0);

  // A failing write into a new folder leaves no folder and no temporary.
  const std::string failed = root + "/failed";
  FC_CHECK_THROWS(fc::WriteOutputFolder(failed,
                    [](const std::string& folder) {
                      WriteText(folder + "/x.txt", "x");
                      throw fc::InputError("disk full");
                    }),
    fc::InputError);
  FC_CHECK(!fctest::FileExists(failed));
  FC_CHECK(CountTemporaries(root) == 0);

  // A failing write into an existing folder keeps the earlier files as they were.
  FC_CHECK_THROWS(fc::WriteOutputFolder(fresh,
                    [](const std::string& folder) {
                      fc::AtomicFile file(folder + "/x.txt");
                      std::ofstream(file.TemporaryPath()) << "half";
                      throw fc::InputError("interrupted");
                    }),
    fc::InputError);
  FC_CHECK(ReadAll(fresh + "/x.txt") == "x");
  FC_CHECK(CountTemporaries(fresh) == 0);

  // An output path that is a file is refused with its name.
  FC_CHECK_THROWS(fc::WriteOutputFolder(root + "/a.txt", [](const std::string&) {}), fc::InputError);
  // Committing an empty or missing temporary is an error naming the file.
  fc::AtomicFile empty(root + "/empty.txt");
  FC_CHECK_THROWS(empty.Commit(), fc::InputError);
  return EXIT_SUCCESS;
}
