#include "Json.h"
#include "Errors.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace fc {

// ---------------------------------------------------------------- value

namespace {
const char* TypeName(JsonValue::Type type)
{
  switch (type)
  {
    case JsonValue::Type::Null: return "null";
    case JsonValue::Type::Bool: return "a boolean";
    case JsonValue::Type::Number: return "a number";
    case JsonValue::Type::String: return "a string";
    case JsonValue::Type::Array: return "an array";
    case JsonValue::Type::Object: return "an object";
  }
  return "unknown";
}

[[noreturn]] void WrongType(JsonValue::Type actual, const char* wanted)
{
  throw InputError(std::string("JSON value is ") + TypeName(actual) + ", expected " + wanted);
}
} // namespace

JsonValue JsonValue::MakeArray(const std::vector<double>& numbers)
{
  JsonValue array = MakeArray();
  array.Elements.reserve(numbers.size());
  for (double number : numbers)
  {
    array.Elements.emplace_back(number);
  }
  return array;
}

bool JsonValue::AsBool() const
{
  if (!this->IsBool()) { WrongType(this->ValueType, "a boolean"); }
  return this->BoolValue;
}

double JsonValue::AsNumber() const
{
  if (!this->IsNumber()) { WrongType(this->ValueType, "a number"); }
  return this->NumberValue;
}

const std::string& JsonValue::AsString() const
{
  if (!this->IsString()) { WrongType(this->ValueType, "a string"); }
  return this->StringValue;
}

const std::vector<JsonValue>& JsonValue::AsArray() const
{
  if (!this->IsArray()) { WrongType(this->ValueType, "an array"); }
  return this->Elements;
}

const std::vector<JsonValue::Member>& JsonValue::AsObject() const
{
  if (!this->IsObject()) { WrongType(this->ValueType, "an object"); }
  return this->Members;
}

size_t JsonValue::Size() const
{
  return this->IsArray() ? this->Elements.size() : this->IsObject() ? this->Members.size() : 0;
}

const JsonValue* JsonValue::Find(const std::string& key) const
{
  if (!this->IsObject())
  {
    return nullptr;
  }
  for (const Member& member : this->Members)
  {
    if (member.first == key)
    {
      return &member.second;
    }
  }
  return nullptr;
}

JsonValue& JsonValue::Append(JsonValue value)
{
  if (this->IsNull()) { this->ValueType = Type::Array; }
  if (!this->IsArray()) { WrongType(this->ValueType, "an array"); }
  this->Elements.push_back(std::move(value));
  return this->Elements.back();
}

JsonValue& JsonValue::Set(const std::string& key, JsonValue value)
{
  if (this->IsNull()) { this->ValueType = Type::Object; }
  if (!this->IsObject()) { WrongType(this->ValueType, "an object"); }
  for (Member& member : this->Members)
  {
    if (member.first == key)
    {
      member.second = std::move(value);
      return member.second;
    }
  }
  this->Members.emplace_back(key, std::move(value));
  return this->Members.back().second;
}

// ---------------------------------------------------------------- parser

class JsonParser {
public:
  JsonParser(const std::string& text, const std::string& sourceName, int maximumDepth, JsonNonFinite nonFinite)
    : Text(text), Source(sourceName), MaximumDepth(maximumDepth), NonFinite(nonFinite) {}

  JsonValue ParseDocument()
  {
    // RFC 8259 lets a parser ignore a leading UTF-8 byte order mark.
    if (this->Text.compare(0, 3, "\xEF\xBB\xBF") == 0)
    {
      this->Position = 3;
    }
    this->SkipWhitespace();
    if (this->AtEnd())
    {
      this->Fail("the text is empty (no JSON value)");
    }
    JsonValue value = this->ParseValue(0);
    this->SkipWhitespace();
    if (!this->AtEnd())
    {
      this->Fail("unexpected " + this->Describe() + " after the end of the JSON value");
    }
    return value;
  }

private:
  const std::string& Text;
  const std::string& Source;
  const int MaximumDepth;
  const JsonNonFinite NonFinite;
  size_t Position = 0;

  bool AtEnd() const { return this->Position >= this->Text.size(); }
  unsigned char Peek() const { return static_cast<unsigned char>(this->Text[this->Position]); }

  [[noreturn]] void Fail(const std::string& message) const { this->FailAt(this->Position, message); }

  [[noreturn]] void FailAt(size_t offset, const std::string& message) const
  {
    size_t line = 1, lineStart = 0;
    for (size_t i = 0; i < offset && i < this->Text.size(); ++i)
    {
      if (this->Text[i] == '\n')
      {
        ++line;
        lineStart = i + 1;
      }
    }
    throw InputError(this->Source + ":" + std::to_string(line) + ":" + std::to_string(offset - lineStart + 1) + ": " +
      message);
  }

  std::string Describe() const
  {
    if (this->AtEnd())
    {
      return "end of text";
    }
    const unsigned char c = this->Peek();
    char buffer[32];
    if (c >= 0x20 && c < 0x7F)
    {
      std::snprintf(buffer, sizeof(buffer), "character '%c'", c);
    }
    else
    {
      std::snprintf(buffer, sizeof(buffer), "byte 0x%02X", c);
    }
    return buffer;
  }

  void SkipWhitespace()
  {
    while (!this->AtEnd())
    {
      const unsigned char c = this->Peek();
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r')
      {
        break;
      }
      ++this->Position;
    }
  }

  void Expect(char c, const char* context)
  {
    if (this->AtEnd() || this->Peek() != static_cast<unsigned char>(c))
    {
      this->Fail(std::string("expected '") + c + "' " + context + ", found " + this->Describe());
    }
    ++this->Position;
  }

  JsonValue ParseValue(int depth)
  {
    if (this->AtEnd())
    {
      this->Fail("unexpected end of text, expected a value");
    }
    switch (this->Peek())
    {
      case '{': return this->ParseObject(depth + 1);
      case '[': return this->ParseArray(depth + 1);
      case '"': return JsonValue(this->ParseString());
      case 't': this->ParseLiteral("true"); return JsonValue(true);
      case 'f': this->ParseLiteral("false"); return JsonValue(false);
      case 'n': this->ParseLiteral("null"); return JsonValue();
      default: break;
    }
    const unsigned char c = this->Peek();
    if (this->NonFinite == JsonNonFinite::Accept)
    {
      if (c == 'N')
      {
        this->ParseLiteral("NaN");
        return JsonValue(std::numeric_limits<double>::quiet_NaN());
      }
      const bool negative = c == '-' && this->Position + 1 < this->Text.size() && this->Text[this->Position + 1] == 'I';
      if (c == 'I' || negative)
      {
        this->Position += negative ? 1 : 0;
        this->ParseLiteral("Infinity");
        return JsonValue(negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity());
      }
    }
    if (c == '-' || (c >= '0' && c <= '9'))
    {
      return this->ParseNumber();
    }
    this->Fail("unexpected " + this->Describe() + ", expected a value");
  }

  void ParseLiteral(const char* literal)
  {
    const size_t start = this->Position;
    for (const char* p = literal; *p; ++p)
    {
      if (this->AtEnd() || this->Peek() != static_cast<unsigned char>(*p))
      {
        this->FailAt(start, std::string("invalid literal, expected '") + literal + "'");
      }
      ++this->Position;
    }
  }

  void CheckDepth(int depth)
  {
    if (depth > this->MaximumDepth)
    {
      this->Fail("nesting deeper than " + std::to_string(this->MaximumDepth) + " levels");
    }
  }

  JsonValue ParseObject(int depth)
  {
    this->CheckDepth(depth);
    ++this->Position; // '{'
    JsonValue object = JsonValue::MakeObject();
    this->SkipWhitespace();
    if (!this->AtEnd() && this->Peek() == '}')
    {
      ++this->Position;
      return object;
    }
    while (true)
    {
      this->SkipWhitespace();
      if (this->AtEnd() || this->Peek() != '"')
      {
        this->Fail("expected a quoted member name, found " + this->Describe());
      }
      const size_t keyStart = this->Position;
      std::string key = this->ParseString();
      for (const JsonValue::Member& member : object.Members)
      {
        if (member.first == key)
        {
          this->FailAt(keyStart, "duplicate member name \"" + key + "\"");
        }
      }
      this->SkipWhitespace();
      this->Expect(':', "after a member name");
      this->SkipWhitespace();
      JsonValue value = this->ParseValue(depth);
      object.Members.emplace_back(std::move(key), std::move(value));
      this->SkipWhitespace();
      if (this->AtEnd())
      {
        this->Fail("unexpected end of text in an object, expected ',' or '}'");
      }
      if (this->Peek() == ',')
      {
        ++this->Position;
        continue;
      }
      if (this->Peek() == '}')
      {
        ++this->Position;
        return object;
      }
      this->Fail("expected ',' or '}' in an object, found " + this->Describe());
    }
  }

  JsonValue ParseArray(int depth)
  {
    this->CheckDepth(depth);
    ++this->Position; // '['
    JsonValue array = JsonValue::MakeArray();
    this->SkipWhitespace();
    if (!this->AtEnd() && this->Peek() == ']')
    {
      ++this->Position;
      return array;
    }
    while (true)
    {
      this->SkipWhitespace();
      if (!this->AtEnd() && this->Peek() == ']')
      {
        this->Fail("trailing ',' before ']' in an array");
      }
      array.Elements.push_back(this->ParseValue(depth));
      this->SkipWhitespace();
      if (this->AtEnd())
      {
        this->Fail("unexpected end of text in an array, expected ',' or ']'");
      }
      if (this->Peek() == ',')
      {
        ++this->Position;
        continue;
      }
      if (this->Peek() == ']')
      {
        ++this->Position;
        return array;
      }
      this->Fail("expected ',' or ']' in an array, found " + this->Describe());
    }
  }

  unsigned ParseHex4()
  {
    unsigned value = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (this->AtEnd())
      {
        this->Fail("unexpected end of text in a \\u escape");
      }
      const unsigned char c = this->Peek();
      unsigned digit;
      if (c >= '0' && c <= '9') { digit = c - '0'; }
      else if (c >= 'a' && c <= 'f') { digit = c - 'a' + 10; }
      else if (c >= 'A' && c <= 'F') { digit = c - 'A' + 10; }
      else { this->Fail("invalid hexadecimal digit in a \\u escape: " + this->Describe()); }
      value = value * 16 + digit;
      ++this->Position;
    }
    return value;
  }

  static void AppendUtf8(std::string& out, unsigned codePoint)
  {
    if (codePoint < 0x80)
    {
      out += static_cast<char>(codePoint);
    }
    else if (codePoint < 0x800)
    {
      out += static_cast<char>(0xC0 | (codePoint >> 6));
      out += static_cast<char>(0x80 | (codePoint & 0x3F));
    }
    else if (codePoint < 0x10000)
    {
      out += static_cast<char>(0xE0 | (codePoint >> 12));
      out += static_cast<char>(0x80 | ((codePoint >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (codePoint & 0x3F));
    }
    else
    {
      out += static_cast<char>(0xF0 | (codePoint >> 18));
      out += static_cast<char>(0x80 | ((codePoint >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((codePoint >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (codePoint & 0x3F));
    }
  }

  // Length of the valid UTF-8 sequence starting at Position, or 0.
  size_t Utf8SequenceLength() const
  {
    const std::string& t = this->Text;
    const size_t p = this->Position;
    const auto byte = [&](size_t k) { return p + k < t.size() ? static_cast<unsigned char>(t[p + k]) : 0u; };
    const auto continuation = [&](size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) {
      const unsigned b = byte(k);
      return p + k < t.size() && b >= lo && b <= hi;
    };
    const unsigned c = byte(0);
    if (c >= 0xC2 && c <= 0xDF) { return continuation(1) ? 2 : 0; }
    if (c == 0xE0) { return continuation(1, 0xA0, 0xBF) && continuation(2) ? 3 : 0; }
    if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) { return continuation(1) && continuation(2) ? 3 : 0; }
    if (c == 0xED) { return continuation(1, 0x80, 0x9F) && continuation(2) ? 3 : 0; } // no UTF-16 surrogates
    if (c == 0xF0) { return continuation(1, 0x90, 0xBF) && continuation(2) && continuation(3) ? 4 : 0; }
    if (c >= 0xF1 && c <= 0xF3) { return continuation(1) && continuation(2) && continuation(3) ? 4 : 0; }
    if (c == 0xF4) { return continuation(1, 0x80, 0x8F) && continuation(2) && continuation(3) ? 4 : 0; }
    return 0;
  }

  std::string ParseString()
  {
    const size_t start = this->Position;
    ++this->Position; // opening quote
    std::string out;
    while (true)
    {
      if (this->AtEnd())
      {
        this->FailAt(start, "unterminated string");
      }
      const unsigned char c = this->Peek();
      if (c == '"')
      {
        ++this->Position;
        return out;
      }
      if (c < 0x20)
      {
        this->Fail("control character (byte 0x" + std::string(1, "0123456789ABCDEF"[c >> 4]) +
          std::string(1, "0123456789ABCDEF"[c & 15]) + ") inside a string; write it as an escape");
      }
      if (c == '\\')
      {
        ++this->Position;
        if (this->AtEnd())
        {
          this->FailAt(start, "unterminated string");
        }
        const unsigned char e = this->Peek();
        ++this->Position;
        switch (e)
        {
          case '"': out += '"'; break;
          case '\\': out += '\\'; break;
          case '/': out += '/'; break;
          case 'b': out += '\b'; break;
          case 'f': out += '\f'; break;
          case 'n': out += '\n'; break;
          case 'r': out += '\r'; break;
          case 't': out += '\t'; break;
          case 'u':
          {
            const size_t escapeStart = this->Position - 2;
            unsigned codePoint = this->ParseHex4();
            if (codePoint >= 0xDC00 && codePoint <= 0xDFFF)
            {
              this->FailAt(escapeStart, "lone low surrogate in a \\u escape");
            }
            if (codePoint >= 0xD800 && codePoint <= 0xDBFF)
            {
              if (this->Text.compare(this->Position, 2, "\\u") != 0)
              {
                this->FailAt(escapeStart, "high surrogate in a \\u escape not followed by a low surrogate");
              }
              this->Position += 2;
              const unsigned low = this->ParseHex4();
              if (low < 0xDC00 || low > 0xDFFF)
              {
                this->FailAt(escapeStart, "high surrogate in a \\u escape not followed by a low surrogate");
              }
              codePoint = 0x10000 + ((codePoint - 0xD800) << 10) + (low - 0xDC00);
            }
            AppendUtf8(out, codePoint);
            break;
          }
          default:
            this->FailAt(this->Position - 2, "invalid escape \\" + (e >= 0x20 && e < 0x7F ? std::string(1, e) : "?") +
              " in a string");
        }
        continue;
      }
      if (c < 0x80)
      {
        out += static_cast<char>(c);
        ++this->Position;
        continue;
      }
      const size_t length = this->Utf8SequenceLength();
      if (length == 0)
      {
        this->Fail("invalid UTF-8 in a string");
      }
      out.append(this->Text, this->Position, length);
      this->Position += length;
    }
  }

  JsonValue ParseNumber()
  {
    const size_t start = this->Position;
    const auto digit = [this]() { return !this->AtEnd() && this->Peek() >= '0' && this->Peek() <= '9'; };
    bool integer = true, negativeExponent = false;
    if (this->Peek() == '-')
    {
      ++this->Position;
    }
    if (!digit())
    {
      this->Fail("expected a digit in a number, found " + this->Describe());
    }
    if (this->Peek() == '0')
    {
      ++this->Position;
      if (digit())
      {
        this->FailAt(start, "number with a leading zero");
      }
    }
    else
    {
      while (digit()) { ++this->Position; }
    }
    if (!this->AtEnd() && this->Peek() == '.')
    {
      integer = false;
      ++this->Position;
      if (!digit())
      {
        this->Fail("expected a digit after the decimal point, found " + this->Describe());
      }
      while (digit()) { ++this->Position; }
    }
    if (!this->AtEnd() && (this->Peek() == 'e' || this->Peek() == 'E'))
    {
      integer = false;
      ++this->Position;
      if (!this->AtEnd() && (this->Peek() == '+' || this->Peek() == '-'))
      {
        negativeExponent = this->Peek() == '-';
        ++this->Position;
      }
      if (!digit())
      {
        this->Fail("expected a digit in the exponent, found " + this->Describe());
      }
      while (digit()) { ++this->Position; }
    }
    double value = 0;
    const char* first = this->Text.data() + start;
    const char* last = this->Text.data() + this->Position;
    const std::from_chars_result parsed = std::from_chars(first, last, value);
    if (parsed.ec == std::errc::result_out_of_range)
    {
      if (!negativeExponent)
      {
        this->FailAt(start, "number out of the range of a double");
      }
      value = *first == '-' ? -0.0 : 0.0; // underflow: as close to zero as it gets
    }
    else if (parsed.ec != std::errc() || parsed.ptr != last)
    {
      this->FailAt(start, "invalid number");
    }
    JsonValue number(value);
    number.Integer = integer;
    return number;
  }
};

JsonValue ParseJson(const std::string& text, const std::string& sourceName, int maximumDepth, JsonNonFinite nonFinite)
{
  JsonParser parser(text, sourceName, maximumDepth, nonFinite);
  return parser.ParseDocument();
}

JsonValue ReadJsonFile(const std::string& path, int maximumDepth, JsonNonFinite nonFinite)
{
  std::ifstream file(path, std::ios::binary);
  if (!file)
  {
    throw InputError(path + ": cannot be opened for reading");
  }
  std::ostringstream content;
  content << file.rdbuf();
  if (file.bad())
  {
    throw InputError(path + ": could not be read");
  }
  return ParseJson(content.str(), path, maximumDepth, nonFinite);
}

// ---------------------------------------------------------------- writer

std::string FormatJsonNumber(double value, bool integer)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  char buffer[64];
  const std::to_chars_result written = std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string text(buffer, written.ptr);
  if (!integer && text.find_first_of(".e") == std::string::npos)
  {
    text += ".0"; // keep doubles recognisable as such (Slicer's rapidjson writes 3.0)
  }
  return text;
}

std::string QuoteJsonString(const std::string& text)
{
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (const char ch : text)
  {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (c)
    {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20 || c == 0x7F)
        {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04X", c);
          out += buffer;
        }
        else
        {
          out += ch;
        }
    }
  }
  out += '"';
  return out;
}

namespace {
bool IsScalar(const JsonValue& value)
{
  return !value.IsArray() && !value.IsObject();
}

void Format(const JsonValue& value, int indent, int level, std::string& out)
{
  const bool pretty = indent >= 0;
  const auto newline = [&](int atLevel) {
    if (pretty)
    {
      out += '\n';
      out.append(static_cast<size_t>(indent) * atLevel, ' ');
    }
  };
  switch (value.GetType())
  {
    case JsonValue::Type::Null: out += "null"; return;
    case JsonValue::Type::Bool: out += value.AsBool() ? "true" : "false"; return;
    case JsonValue::Type::Number: out += FormatJsonNumber(value.AsNumber(), value.IsInteger()); return;
    case JsonValue::Type::String: out += QuoteJsonString(value.AsString()); return;
    case JsonValue::Type::Array:
    {
      const std::vector<JsonValue>& elements = value.AsArray();
      bool flat = true;
      for (const JsonValue& element : elements)
      {
        flat = flat && IsScalar(element) && !element.IsString();
      }
      out += '[';
      for (size_t i = 0; i < elements.size(); ++i)
      {
        if (i > 0) { out += pretty && flat ? ", " : ","; }
        if (!flat) { newline(level + 1); }
        Format(elements[i], indent, level + 1, out);
      }
      if (!flat && !elements.empty()) { newline(level); }
      out += ']';
      return;
    }
    case JsonValue::Type::Object:
    {
      const std::vector<JsonValue::Member>& members = value.AsObject();
      out += '{';
      for (size_t i = 0; i < members.size(); ++i)
      {
        if (i > 0) { out += ','; }
        newline(level + 1);
        out += QuoteJsonString(members[i].first);
        out += pretty ? ": " : ":";
        Format(members[i].second, indent, level + 1, out);
      }
      if (!members.empty()) { newline(level); }
      out += '}';
      return;
    }
  }
}
} // namespace

std::string FormatJson(const JsonValue& value, int indent)
{
  std::string out;
  Format(value, indent, 0, out);
  if (indent >= 0)
  {
    out += '\n';
  }
  return out;
}

} // namespace fc
