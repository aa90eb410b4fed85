#pragma once
// Write-then-rename, so a failed or cancelled run never leaves half a file and
// never replaces an earlier good result.
//
//   AtomicFile file("out/flow.vtu");
//   writer->SetFileName(file.TemporaryPath().c_str()); writer->Write();
//   file.Commit();   // renames into place; the destructor removes the temporary otherwise
#include <functional>
#include <string>

namespace fc {

class AtomicFile {
public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Same folder and extension as the final file (writers pick formats by
  // extension): "out/.flow.vtu.tmp-3f9a0c1d2e4b-0.vtu".
  const std::string& TemporaryPath() const { return this->Temporary; }
  const std::string& FinalPath() const { return this->Final; }
  // Throws InputError naming the final path when the rename fails or the
  // temporary file is missing or empty.
  void Commit();

private:
  std::string Final;
  std::string Temporary;
  bool Committed = false;
};

// Creates a folder and its parents; throws InputError naming it on failure.
void MakeDirectories(const std::string& path);

// Runs write(folder) so that a failure leaves no trace: when `folder` does not
// exist yet, write() fills a temporary sibling folder that is renamed to
// `folder` only on success (and removed on failure); when it exists, write()
// works in it directly and must replace files atomically (AtomicFile).
void WriteOutputFolder(const std::string& folder, const std::function<void(const std::string&)>& write);

// Removes a folder and everything below it (no error when it is absent).
void RemoveTree(const std::string& path);

} // namespace fc
