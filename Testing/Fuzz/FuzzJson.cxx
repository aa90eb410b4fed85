// libFuzzer target: fc::ParseJson on arbitrary bytes. Any input either
// parses or throws fc::InputError; a parsed value formats and reads back to
// the same text (the writer and the parser agree).
#include "Errors.h"
#include "Json.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  fc::JsonValue value;
  try
  {
    value = fc::ParseJson(text, "fuzz input", 64);
  }
  catch (const fc::InputError&)
  {
    return 0;
  }
  const std::string compact = fc::FormatJson(value, -1);
  // Written text is valid JSON again, and stable.
  const fc::JsonValue again = fc::ParseJson(compact, "formatted fuzz input", 64);
  if (fc::FormatJson(again, -1) != compact)
  {
    std::abort();
  }
  (void)fc::FormatJson(value, 2);
  return 0;
}
