// libFuzzer target: the .seg.nrrd header handling (key:=value pairs and the
// Segment{N}_ entries). Either succeeds or throws fc::InputError.
#include "Errors.h"
#include "SegmentationHeader.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)fc::ParseNrrdKeyValues(text);
  try
  {
    (void)fc::ParseSegments(text, "fuzz.seg.nrrd");
  }
  catch (const fc::InputError&)
  {
  }
  return 0;
}
