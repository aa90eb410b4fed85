// The strict JSON parser: valid documents read back exactly, every malformed
// input in the list is an InputError with line and column, and random
// mutations never crash it. The writer escapes strings and round-trips numbers.
#include "Errors.h"
#include "Json.h"
#include "TestingMacros.h"

#include <cstring>
#include <limits>
#include <random>

namespace {
bool Throws(const std::string& text, std::string* message = nullptr, int depth = fc::DefaultJsonMaximumDepth)
{
  try
  {
    fc::ParseJson(text, "test.json", depth);
  }
  catch (const fc::InputError& error)
  {
    if (message) { *message = error.what(); }
    return true;
  }
  return false;
}
} // namespace

int main()
{
  // Valid documents.
  {
    const fc::JsonValue v = fc::ParseJson(
      " {\"a\": [1, -2.5e3, 0, -0, 0.125, 1E+2, true, false, null], \"b\": {\"c\": \"x\\\"\\\\\\/\\b\\f\\n\\r\\t\\u00e9\\uD83D\\uDE00\"},"
      " \"\": [], \"e\": {}} \r\n\t");
    FC_CHECK(v.IsObject() && v.Size() == 4);
    const fc::JsonValue& a = *v.Find("a");
    FC_CHECK(a.IsArray() && a.Size() == 9);
    FC_CHECK(a.AsArray()[0].IsInteger() && a.AsArray()[0].AsNumber() == 1);
    FC_CHECK(a.AsArray()[1].AsNumber() == -2500 && !a.AsArray()[1].IsInteger());
    FC_CHECK(a.AsArray()[4].AsNumber() == 0.125 && a.AsArray()[5].AsNumber() == 100);
    FC_CHECK(a.AsArray()[6].AsBool() && !a.AsArray()[7].AsBool() && a.AsArray()[8].IsNull());
    FC_CHECK(v.Find("b")->Find("c")->AsString() == "x\"\\/\b\f\n\r\t\xC3\xA9\xF0\x9F\x98\x80");
    FC_CHECK(v.Find("")->IsArray() && v.Find("e")->IsObject() && v.Find("zz") == nullptr);
    FC_CHECK(fc::ParseJson("\xEF\xBB\xBF[1]").Size() == 1); // byte order mark ignored
    FC_CHECK(fc::ParseJson("\"\\u0000\"").AsString() == std::string(1, '\0'));
    FC_CHECK(fc::ParseJson("\"\xE2\x82\xAC \xF4\x8F\xBF\xBF\"").AsString().size() == 8);
    FC_CHECK(fc::ParseJson("1e-400").AsNumber() == 0.0); // underflow reads as zero
    FC_CHECK(fc::ParseJson("12345678901234567890").AsNumber() == 12345678901234567890.0);
    // Accessors of the wrong type are errors, not crashes.
    FC_CHECK_THROWS(fc::ParseJson("[1]").AsString(), fc::InputError);
    FC_CHECK_THROWS(fc::ParseJson("{}").AsArray(), fc::InputError);
  }

  // Malformed inputs: each must be an InputError "test.json:line:column: ...".
  const char* malformed[] = {
    "", "   ", "\n\n", "{", "}", "[", "]", "[1,]", "[,1]", "[1 2]", "{\"a\":1,}", "{,}", "{\"a\"}", "{\"a\" 1}",
    "{\"a\":}", "{a:1}", "{'a':1}", "{\"a\":1 \"b\":2}", "{\"a\":1,\"a\":2}", "[1]]", "[1] x", "{} {}",
    "tru", "True", "nul", "NULL", "falsey", "NaN", "Infinity", "-Infinity", "+1", "01", "-01", "1.", ".5", "1.e3",
    "1e", "1e+", "--1", "-", "0x10", "1e400", "-1e400", "\"abc", "\"\\x\"", "\"\\u12\"", "\"\\u12G4\"",
    "\"\\uD800\"", "\"\\uDC00\"", "\"\\uD800\\u0041\"", "\"a\tb\"", "\"a\nb\"",
    "\"\x80\"", "\"\xC0\xAF\"", "\"\xE0\x80\xAF\"", "\"\xED\xA0\x80\"", "\"\xF5\x80\x80\x80\"", "\"\xF4\x90\x80\x80\"",
    "\"\xC3\"", "\xFF", "/* c */ 1", "// c\n1", "[1,2,3", "{\"a\":[}", "[\"a\":1]", "'x'", "\\u0041",
  };
  int index = 0;
  for (const char* text : malformed)
  {
    std::string message;
    const std::string input(text);
    if (!Throws(input, &message))
    {
      std::fprintf(stderr, "malformed input %d was accepted: %s\n", index, input.c_str());
      return EXIT_FAILURE;
    }
    FC_CHECK(message.rfind("test.json:", 0) == 0);
    ++index;
  }
  FC_CHECK(Throws(std::string("\"a\0b\"", 5)));  // raw NUL inside a string
  FC_CHECK(Throws(std::string("[1]\0", 4)));      // NUL after the value
  index += 2;
  std::printf("%d malformed inputs rejected\n", index);
  {
    std::string message;
    FC_CHECK(Throws("{\n  \"a\": 1,\n  \"b\": tru\n}", &message));
    std::printf("example: %s\n", message.c_str());
    FC_CHECK(message.find("test.json:3:8:") == 0);
  }
  // Depth limit: 256 levels parse, 257 do not; 100000 levels fail cleanly.
  FC_CHECK(!Throws(std::string(256, '[') + std::string(256, ']')));
  FC_CHECK(Throws(std::string(257, '[') + std::string(257, ']')));
  FC_CHECK(Throws(std::string(100000, '[')));
  FC_CHECK(Throws(std::string(100000, '{')));
  FC_CHECK(Throws("[[[1]]]", nullptr, 2));

  // Writer: numbers round-trip exactly, doubles keep a fraction, integers do not.
  {
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> uniform(-1e6, 1e6);
    for (int i = 0; i < 2000; ++i)
    {
      double x = uniform(random) * std::pow(10.0, static_cast<int>(random() % 40) - 20);
      FC_CHECK(fc::ParseJson(fc::FormatJsonNumber(x)).AsNumber() == x);
    }
    FC_CHECK(fc::FormatJsonNumber(3.0) == "3.0" && fc::FormatJsonNumber(3.0, true) == "3");
    FC_CHECK(fc::FormatJsonNumber(0.1) == "0.1");
    FC_CHECK(fc::FormatJsonNumber(std::numeric_limits<double>::quiet_NaN()) == "null");
    // What Slicer writes, when asked for: NaN, Infinity, -Infinity as numbers.
    const fc::JsonValue slicer = fc::ParseJson("[NaN, Infinity, -Infinity, -1]", "slicer", fc::DefaultJsonMaximumDepth,
      fc::JsonNonFinite::Accept);
    FC_CHECK(std::isnan(slicer.AsArray()[0].AsNumber()));
    FC_CHECK(slicer.AsArray()[1].AsNumber() == std::numeric_limits<double>::infinity());
    FC_CHECK(slicer.AsArray()[2].AsNumber() == -std::numeric_limits<double>::infinity());
    FC_CHECK(slicer.AsArray()[3].AsNumber() == -1);
    FC_CHECK_THROWS(fc::ParseJson("[NaN]", "strict"), fc::InputError);
    FC_CHECK_THROWS(fc::ParseJson("[-Inf]", "slicer", fc::DefaultJsonMaximumDepth, fc::JsonNonFinite::Accept), fc::InputError);
    FC_CHECK(fc::FormatJsonNumber(std::numeric_limits<double>::infinity()) == "null");
    FC_CHECK(fc::ParseJson(fc::FormatJsonNumber(1e300)).AsNumber() == 1e300);
    FC_CHECK(fc::ParseJson(fc::FormatJsonNumber(5e-324)).AsNumber() == 5e-324);
  }
  // Writer: strings with every control character and UTF-8 round-trip.
  {
    std::string text;
    for (int c = 1; c < 128; ++c) { text += static_cast<char>(c); }
    text += "\xC3\xA9\xF0\x9F\x98\x80";
    text += std::string(1, '\0');
    const std::string quoted = fc::QuoteJsonString(text);
    FC_CHECK(fc::ParseJson(quoted).AsString() == text);
    FC_CHECK(fc::QuoteJsonString("a\"b\\c\n") == "\"a\\\"b\\\\c\\n\"");
  }
  // A built document formats and parses back to the same text (pretty and compact).
  {
    fc::JsonValue doc = fc::JsonValue::MakeObject();
    doc.Set("name", "branch \"0\"");
    doc.Set("values", fc::JsonValue::MakeArray({ 1.5, -0.25, 1e-12 }));
    doc.Set("count", 3);
    fc::JsonValue& nested = doc.Set("nested", fc::JsonValue::MakeArray());
    nested.Append(fc::JsonValue::MakeObject()).Set("ok", true);
    nested.Append(fc::JsonValue());
    doc.Set("count", 4); // replaces
    for (int indent : { -1, 0, 2, 4 })
    {
      const std::string text = fc::FormatJson(doc, indent);
      const fc::JsonValue back = fc::ParseJson(text);
      FC_CHECK(fc::FormatJson(back, indent) == text);
      FC_CHECK(back.Find("count")->IsInteger() && back.Find("count")->AsNumber() == 4);
      FC_CHECK(back.Size() == 4);
    }
    FC_CHECK(fc::FormatJson(doc, -1).find('\n') == std::string::npos);
  }
  // Fuzz: random mutations of a valid document and random bytes. Any outcome
  // but a crash or a non-InputError exception passes.
  {
    const std::string seed = fc::FormatJson(fc::ParseJson(
      "{\"@schema\": \"x\", \"markups\": [{\"type\": \"Fiducial\", \"controlPoints\": [{\"id\": \"1\", "
      "\"position\": [1.5, -2, 3e2], \"selected\": false, \"label\": \"\\u00e9\"}]}]}"));
    std::mt19937 random(5);
    const char alphabet[] = "{}[],:\"\\0123456789.eE+-truefalsn \t\n\x80\xC3\xE0\xED\xF0\xFF u";
    int accepted = 0;
    for (int iteration = 0; iteration < 20000; ++iteration)
    {
      std::string text = seed;
      const int edits = 1 + random() % 4;
      for (int e = 0; e < edits; ++e)
      {
        const size_t at = random() % (text.size() + 1);
        switch (random() % 3)
        {
          case 0: text.insert(at, 1, alphabet[random() % (sizeof(alphabet) - 1)]); break;
          case 1: if (at < text.size()) { text.erase(at, 1 + random() % 3); } break;
          default: if (at < text.size()) { text[at] = alphabet[random() % (sizeof(alphabet) - 1)]; }
        }
      }
      if (iteration % 10 == 0)
      {
        text.assign(random() % 64, '\0');
        for (char& c : text) { c = static_cast<char>(random() % 256); }
      }
      try
      {
        fc::ParseJson(text);
        ++accepted;
      }
      catch (const fc::InputError&)
      {
      }
    }
    std::printf("fuzz: 20000 inputs, %d parsed, the rest rejected with InputError\n", accepted);
  }
  return EXIT_SUCCESS;
}
