#include "AtomicFile.h"
#include "Errors.h"

#include <atomic>
#include <filesystem>
#include <random>
#include <system_error>

namespace fc {

namespace fs = std::filesystem;

namespace {
std::atomic<int> TemporaryCounter{ 0 };

// Unique to this process (two runs writing into one folder do not share
// temporaries), without a POSIX process id.
const std::string& ProcessToken()
{
  static const std::string token = [] {
    std::random_device device;
    std::mt19937_64 generator((static_cast<unsigned long long>(device()) << 32) ^ device());
    const char* digits = "0123456789abcdef";
    std::string text;
    for (unsigned long long bits = generator(), k = 0; k < 12; ++k, bits >>= 4)
    {
      text += digits[bits & 15];
    }
    return text;
  }();
  return token;
}

std::string TemporarySuffix()
{
  return ".tmp-" + ProcessToken() + "-" + std::to_string(TemporaryCounter++);
}
} // namespace

AtomicFile::AtomicFile(std::string path)
  : Final(std::move(path))
{
  const fs::path final = fs::u8path(this->Final);
  // Same folder and the same extension: writers choose their format by it.
  const fs::path temporary = final.parent_path() /
    fs::u8path("." + final.filename().u8string() + TemporarySuffix() + final.extension().u8string());
  this->Temporary = temporary.u8string();
}

AtomicFile::~AtomicFile()
{
  if (!this->Committed)
  {
    std::error_code ignored;
    fs::remove(fs::u8path(this->Temporary), ignored);
  }
}

void AtomicFile::Commit()
{
  std::error_code error;
  const auto size = fs::file_size(fs::u8path(this->Temporary), error);
  if (error || size == 0)
  {
    throw InputError(this->Final + ": could not be written (is the folder writable and the disk not full?)");
  }
  // Replaces an existing file in one step, on Windows too (MoveFileEx semantics).
  fs::rename(fs::u8path(this->Temporary), fs::u8path(this->Final), error);
  if (error)
  {
    throw InputError(this->Final + ": could not be put in place: " + error.message());
  }
  this->Committed = true;
}

void MakeDirectories(const std::string& path)
{
  if (path.empty())
  {
    return;
  }
  // The first part of the path that exists and is not a folder is named.
  fs::path partial;
  for (const fs::path& part : fs::u8path(path))
  {
    partial /= part;
    std::error_code error;
    const fs::file_status status = fs::status(partial, error);
    if (fs::exists(status) && !fs::is_directory(status))
    {
      throw InputError(partial.u8string() + ": exists and is not a folder");
    }
  }
  std::error_code error;
  fs::create_directories(fs::u8path(path), error);
  if (error && !fs::is_directory(fs::u8path(path)))
  {
    throw InputError(path + ": the folder could not be created: " + error.message());
  }
}

void RemoveTree(const std::string& path)
{
  std::error_code ignored;
  fs::remove_all(fs::u8path(path), ignored);
}

void WriteOutputFolder(const std::string& folder, const std::function<void(const std::string&)>& write)
{
  std::error_code error;
  const fs::file_status status = fs::status(fs::u8path(folder), error);
  if (fs::exists(status))
  {
    if (!fs::is_directory(status))
    {
      throw InputError(folder + ": exists and is not a folder");
    }
    write(folder);
    return;
  }
  std::string trimmed = folder;
  while (trimmed.size() > 1 && (trimmed.back() == '/' || trimmed.back() == '\\'))
  {
    trimmed.pop_back();
  }
  const fs::path parent = fs::u8path(trimmed).parent_path();
  if (!parent.empty())
  {
    MakeDirectories(parent.u8string());
  }
  const std::string temporary = trimmed + TemporarySuffix();
  try
  {
    MakeDirectories(temporary);
    write(temporary);
    fs::rename(fs::u8path(temporary), fs::u8path(trimmed), error);
    if (error)
    {
      throw InputError(folder + ": could not be put in place: " + error.message());
    }
  }
  catch (...)
  {
    RemoveTree(temporary);
    throw;
  }
}

} // namespace fc
