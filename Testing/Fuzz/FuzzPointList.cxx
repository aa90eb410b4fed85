// libFuzzer target: Slicer point-list files (.mrk.json) as the endpoints
// reader takes them: ParseJson then ParsePointListMarkups. Either succeeds
// with finite positions or throws fc::InputError.
#include "Errors.h"
#include "Json.h"
#include "Markups.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  try
  {
    const fc::JsonValue document =
      fc::ParseJson(text, "fuzz.mrk.json", fc::DefaultJsonMaximumDepth, fc::JsonNonFinite::Accept); // as the reader does
    for (const fc::MarkupsControlPoint& point : fc::ParsePointListMarkups(document, "fuzz.mrk.json"))
    {
      if (!point.Position.allFinite())
      {
        std::abort(); // a NaN endpoint must be an InputError, not a point
      }
    }
  }
  catch (const fc::InputError&)
  {
  }
  return 0;
}
