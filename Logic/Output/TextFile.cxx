#include "TextFile.h"
#include "AtomicFile.h"
#include "Errors.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace fc {

void WriteTextFile(const std::string& text, const std::string& path)
{
  AtomicFile file(path);
  FILE* out = std::fopen(file.TemporaryPath().c_str(), "wb");
  if (!out)
  {
    throw InputError(path + ": cannot be written: " + std::strerror(errno) + " (is its folder there and writable?)");
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  const bool closed = std::fclose(out) == 0;
  if (!written || !closed)
  {
    throw InputError(path + ": could not be written completely (disk full?)");
  }
  file.Commit();
}

} // namespace fc
