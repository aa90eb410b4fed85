#include "Errors.h"

#include <cstdio>

namespace fc {

std::string FormatPoint(const double p[3])
{
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "(%.2f, %.2f, %.2f)", p[0], p[1], p[2]);
  return buffer;
}

} // namespace fc
