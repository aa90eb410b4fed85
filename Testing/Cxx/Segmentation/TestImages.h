#pragma once
// Writes small test volumes through ITK (kept apart from Eigen: ITK 5.2's
// bundled Eigen cannot share a translation unit with Eigen 3.4).
#include <string>
#include <vector>

namespace fctest {

// values: x fastest. dims of size 2 for a 2-D image. direction row-major.
void WriteFloatVolume(const std::string& path, const std::vector<int>& dims, const std::vector<float>& values,
  const double spacing[3], const double origin[3], const double direction[9]);

} // namespace fctest
