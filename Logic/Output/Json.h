#pragma once
// A small JSON value with a strict RFC 8259 parser and a writer, for the
// Markups files and tree.json. The parser accepts exactly JSON: no comments,
// no trailing commas, no NaN (unless asked: Slicer writes it), no leading
// zeros, valid UTF-8 and escapes, unique object keys, and a nesting depth
// limit; every error is an fc::InputError "source:line:column: what is
// wrong". It never crashes on any input (it is fuzzed).
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace fc {

class JsonValue {
public:
  enum class Type { Null, Bool, Number, String, Array, Object };
  using Member = std::pair<std::string, JsonValue>;

  JsonValue() = default;                       // null
  JsonValue(std::nullptr_t) {}
  JsonValue(bool value) : ValueType(Type::Bool), BoolValue(value) {}
  JsonValue(double value) : ValueType(Type::Number), NumberValue(value) {}
  // Integers are written without a fraction ("3"), doubles always with one ("3.0").
  JsonValue(int value) : ValueType(Type::Number), NumberValue(value), Integer(true) {}
  JsonValue(long long value) : ValueType(Type::Number), NumberValue(static_cast<double>(value)), Integer(true) {}
  JsonValue(const char* value) : ValueType(Type::String), StringValue(value) {}
  JsonValue(std::string value) : ValueType(Type::String), StringValue(std::move(value)) {}
  static JsonValue MakeArray() { JsonValue v; v.ValueType = Type::Array; return v; }
  static JsonValue MakeObject() { JsonValue v; v.ValueType = Type::Object; return v; }
  static JsonValue MakeArray(const std::vector<double>& numbers);

  Type GetType() const { return this->ValueType; }
  bool IsNull() const { return this->ValueType == Type::Null; }
  bool IsBool() const { return this->ValueType == Type::Bool; }
  bool IsNumber() const { return this->ValueType == Type::Number; }
  bool IsInteger() const { return this->ValueType == Type::Number && this->Integer; }
  bool IsString() const { return this->ValueType == Type::String; }
  bool IsArray() const { return this->ValueType == Type::Array; }
  bool IsObject() const { return this->ValueType == Type::Object; }

  // Accessors throw fc::InputError when the value has another type.
  bool AsBool() const;
  double AsNumber() const;
  const std::string& AsString() const;
  const std::vector<JsonValue>& AsArray() const;
  const std::vector<Member>& AsObject() const;

  // Array or object size; 0 otherwise.
  size_t Size() const;
  // Object member, or nullptr when absent (or when this is not an object).
  const JsonValue* Find(const std::string& key) const;

  // Building: Append on an array (a null value becomes an array), Set on an
  // object (a null value becomes an object; an existing key is replaced).
  JsonValue& Append(JsonValue value);
  JsonValue& Set(const std::string& key, JsonValue value);

private:
  Type ValueType = Type::Null;
  bool BoolValue = false;
  double NumberValue = 0;
  bool Integer = false;
  std::string StringValue;
  std::vector<JsonValue> Elements;
  std::vector<Member> Members;

  friend class JsonParser;
};

// Default nesting limit: deep enough for any real file, shallow enough that
// the recursive parser and writer cannot exhaust the stack.
constexpr int DefaultJsonMaximumDepth = 256;

// Whether NaN, Infinity and -Infinity are read as numbers. JSON has none,
// but Slicer writes them in .mrk.json (RapidJSON's NaN/Inf flags: a
// measurement without a value is "value": NaN), and a file Slicer wrote must
// load: its readers accept them, and the values are checked where they are
// used (an endpoint must be finite).
enum class JsonNonFinite { Reject, Accept };

// sourceName names the text in error messages (a file name).
JsonValue ParseJson(const std::string& text, const std::string& sourceName = "JSON text",
  int maximumDepth = DefaultJsonMaximumDepth, JsonNonFinite nonFinite = JsonNonFinite::Reject);
// Reads and parses a file; InputError names the file when it cannot be read.
JsonValue ReadJsonFile(const std::string& path, int maximumDepth = DefaultJsonMaximumDepth,
  JsonNonFinite nonFinite = JsonNonFinite::Reject);

// indent < 0: one line, no spaces. Otherwise pretty-printed with that many
// spaces per level; arrays holding only numbers, booleans or null stay on one line.
// Non-finite numbers are written as null (JSON has no NaN or infinity).
std::string FormatJson(const JsonValue& value, int indent = 4);
// Shortest text that reads back to the same double; integers get no fraction
// only when integer is true ("3" vs "3.0"); non-finite -> "null".
std::string FormatJsonNumber(double value, bool integer = false);
// Quoted and escaped: \" \\ \b \f \n \r \t, other control characters as \u00XX.
std::string QuoteJsonString(const std::string& text);

} // namespace fc
