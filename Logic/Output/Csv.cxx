#include "Csv.h"
#include "Errors.h"

#include <fstream>
#include <sstream>

namespace fc {

namespace {

std::string TrimBlanks(const std::string& text)
{
  const size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos)
  {
    return std::string();
  }
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

} // namespace

CsvText ParseCsv(const std::string& text, const std::string& what)
{
  CsvText result;
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false, fieldWasQuoted = false, lineStart = true;
  int line = 1, recordLine = 1;
  auto endField = [&]() {
    fields.push_back(fieldWasQuoted ? field : TrimBlanks(field));
    field.clear();
    fieldWasQuoted = false;
  };
  auto endRecord = [&]() {
    const bool wasQuoted = fieldWasQuoted;
    endField();
    const bool blank = fields.size() == 1 && fields[0].empty() && !wasQuoted;
    if (!blank)
    {
      result.Records.push_back({ recordLine, fields });
    }
    fields.clear();
  };
  for (size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (lineStart && c == '#')
    {
      const size_t end = text.find('\n', i);
      std::string comment = text.substr(i + 1, end == std::string::npos ? std::string::npos : end - i - 1);
      if (!comment.empty() && comment.back() == '\r') comment.pop_back();
      result.Comments.push_back({ line, { comment } });
      i = end == std::string::npos ? text.size() : end;
      recordLine = ++line;
      continue;
    }
    lineStart = false;
    if (quoted)
    {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
      {
        field += '"';
        ++i;
      }
      else if (c == '"')
      {
        quoted = false;
      }
      else
      {
        line += c == '\n' ? 1 : 0;
        field += c;
      }
    }
    else if (c == '"' && TrimBlanks(field).empty() && !fieldWasQuoted)
    {
      field.clear();
      quoted = true;
      fieldWasQuoted = true;
    }
    else if (c == ',')
    {
      endField();
    }
    else if (c == '\n')
    {
      endRecord();
      recordLine = ++line;
      lineStart = true;
    }
    else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')
    {
      continue;
    }
    else if (fieldWasQuoted)
    {
      if (c != ' ' && c != '\t')
      {
        throw InputError(what + ":" + std::to_string(line) + ": text after a closing quote");
      }
    }
    else
    {
      field += c;
    }
  }
  if (quoted)
  {
    throw InputError(what + ":" + std::to_string(recordLine) + ": a quoted field is not closed");
  }
  if (!field.empty() || !fields.empty() || fieldWasQuoted)
  {
    endRecord();
  }
  return result;
}

CsvText ReadCsvFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw InputError(path + ": the file cannot be read (does it exist?)");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseCsv(buffer.str(), path);
}

std::string CsvField(const std::string& text)
{
  const bool blankEnds = !text.empty() && (text.front() == ' ' || text.front() == '\t' || text.back() == ' ' || text.back() == '\t');
  if (text.find_first_of(",\"\r\n") == std::string::npos && !blankEnds && (text.empty() || text.front() != '#'))
  {
    return text;
  }
  std::string quoted = "\"";
  for (char c : text)
  {
    quoted += c;
    if (c == '"') quoted += '"';
  }
  return quoted + "\"";
}

std::string CsvRow(const std::vector<std::string>& fields)
{
  if (fields.size() == 1 && fields[0].empty())
  {
    return "\"\"\n"; // not a blank line, which a reader skips
  }
  std::string row;
  for (size_t k = 0; k < fields.size(); ++k)
  {
    row += (k ? "," : "") + CsvField(fields[k]);
  }
  return row + "\n";
}

} // namespace fc
