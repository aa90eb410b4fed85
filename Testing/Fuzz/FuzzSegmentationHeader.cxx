// libFuzzer target: the Segment{N}_ entries of a .seg.nrrd header, from the
// fields ITK's NRRD reader gives (each "key:=value" line of the input is
// one). Either succeeds or throws fc::InputError.
#include "Errors.h"
#include "SegmentationHeader.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::map<std::string, std::string> fields;
  size_t start = 0;
  while (start < text.size())
  {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    const size_t separator = line.find(":=");
    if (separator != std::string::npos) fields[line.substr(0, separator)] = line.substr(separator + 2);
  }
  try
  {
    (void)fc::ParseSegments(fields, "fuzz.seg.nrrd");
  }
  catch (const fc::InputError&)
  {
  }
  return 0;
}
