// main() for the fuzz targets when the compiler has no libFuzzer (GCC):
// replays every file of the given corpus folders (or files) through
// LLVMFuzzerTestOneInput once, so every build checks the committed corpus.
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {
void Replay(const std::string& path, int& count)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const std::string data = bytes.str();
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(data.data()), data.size());
  ++count;
}
} // namespace

int main(int argc, char** argv)
{
  int count = 0;
  for (int i = 1; i < argc; ++i)
  {
    struct stat info;
    if (stat(argv[i], &info) != 0)
    {
      std::fprintf(stderr, "%s: not found\n", argv[i]);
      return 1;
    }
    if (!S_ISDIR(info.st_mode))
    {
      Replay(argv[i], count);
      continue;
    }
    std::vector<std::string> names;
    if (DIR* folder = opendir(argv[i]))
    {
      while (dirent* entry = readdir(folder))
      {
        if (entry->d_name[0] != '.')
        {
          names.push_back(entry->d_name);
        }
      }
      closedir(folder);
    }
    std::sort(names.begin(), names.end());
    for (const std::string& name : names)
    {
      Replay(std::string(argv[i]) + "/" + name, count);
    }
  }
  std::printf("replayed %d inputs\n", count);
  return count > 0 ? 0 : 1;
}
