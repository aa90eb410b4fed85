#include "AtomicFile.h"
#include "Errors.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fc {

namespace {
std::atomic<int> TemporaryCounter{ 0 };

std::string Extension(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  return (dot == std::string::npos || (slash != std::string::npos && dot < slash)) ? std::string() : path.substr(dot);
}
} // namespace

AtomicFile::AtomicFile(std::string path)
  : Final(std::move(path))
{
  const size_t slash = this->Final.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : this->Final.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? this->Final : this->Final.substr(slash + 1);
  this->Temporary = folder + "." + name + ".tmp-" + std::to_string(getpid()) + "-" +
    std::to_string(TemporaryCounter++) + Extension(this->Final);
}

AtomicFile::~AtomicFile()
{
  if (!this->Committed)
  {
    std::remove(this->Temporary.c_str());
  }
}

void AtomicFile::Commit()
{
  struct stat info;
  if (stat(this->Temporary.c_str(), &info) != 0 || info.st_size == 0)
  {
    throw InputError(this->Final + ": could not be written (is the folder writable and the disk not full?)");
  }
  if (std::rename(this->Temporary.c_str(), this->Final.c_str()) != 0)
  {
    throw InputError(this->Final + ": could not be put in place: " + std::strerror(errno));
  }
  this->Committed = true;
}

void MakeDirectories(const std::string& path)
{
  if (path.empty())
  {
    return;
  }
  std::string partial;
  size_t start = 0;
  while (start <= path.size())
  {
    const size_t slash = path.find('/', start);
    const size_t end = slash == std::string::npos ? path.size() : slash;
    partial = path.substr(0, end);
    if (!partial.empty())
    {
      struct stat info;
      if (stat(partial.c_str(), &info) != 0)
      {
        if (mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST)
        {
          throw InputError(partial + ": the folder could not be created: " + std::strerror(errno));
        }
      }
      else if (!S_ISDIR(info.st_mode))
      {
        throw InputError(partial + ": exists and is not a folder");
      }
    }
    if (slash == std::string::npos)
    {
      break;
    }
    start = slash + 1;
  }
}

void RemoveTree(const std::string& path)
{
  struct stat info;
  if (lstat(path.c_str(), &info) != 0)
  {
    return;
  }
  if (S_ISDIR(info.st_mode))
  {
    if (DIR* folder = opendir(path.c_str()))
    {
      while (dirent* entry = readdir(folder))
      {
        const std::string name = entry->d_name;
        if (name != "." && name != "..")
        {
          RemoveTree(path + "/" + name);
        }
      }
      closedir(folder);
    }
    rmdir(path.c_str());
  }
  else
  {
    unlink(path.c_str());
  }
}

void WriteOutputFolder(const std::string& folder, const std::function<void(const std::string&)>& write)
{
  struct stat info;
  if (stat(folder.c_str(), &info) == 0)
  {
    if (!S_ISDIR(info.st_mode))
    {
      throw InputError(folder + ": exists and is not a folder");
    }
    write(folder);
    return;
  }
  std::string trimmed = folder;
  while (trimmed.size() > 1 && trimmed.back() == '/')
  {
    trimmed.pop_back();
  }
  const size_t slash = trimmed.find_last_of('/');
  if (slash != std::string::npos && slash > 0)
  {
    MakeDirectories(trimmed.substr(0, slash));
  }
  const std::string temporary = trimmed + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(TemporaryCounter++);
  try
  {
    MakeDirectories(temporary);
    write(temporary);
    if (std::rename(temporary.c_str(), trimmed.c_str()) != 0)
    {
      throw InputError(folder + ": could not be put in place: " + std::strerror(errno));
    }
  }
  catch (...)
  {
    RemoveTree(temporary);
    throw;
  }
}

} // namespace fc
