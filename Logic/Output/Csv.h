#pragma once
// Comma-separated text (RFC 4180), read and written one way everywhere: the
// batch case list and summary, Slicer's .fcsv point lists, measurements.csv
// and the path export. Small enough to keep here; vtkDelimitedTextReader
// gives no line numbers for errors and no comment lines, which the case list
// and .fcsv need.
#include <string>
#include <vector>

namespace fc {

struct CsvRecord {
  int Line = 0; // the record's first line, from 1
  std::vector<std::string> Fields;
};

struct CsvText {
  std::vector<CsvRecord> Records;
  std::vector<CsvRecord> Comments; // lines starting with '#' (one field: the line without its '#')
};

// Fields separated by commas, each optionally in double quotes (a quoted
// field may hold commas, line breaks and "" for a quote). Unquoted fields
// lose their leading and trailing spaces and tabs; \r before \n is dropped.
// Blank lines are skipped, and lines starting with '#' go to Comments.
// Throws fc::InputError "what:line: ..." for text after a closing quote or a
// quoted field left open.
CsvText ParseCsv(const std::string& text, const std::string& what);

// The file at path, read whole, through ParseCsv (errors name the path).
CsvText ReadCsvFile(const std::string& path);

// A field as RFC 4180 writes it: in double quotes, with "" for a quote, when
// it holds a comma, a quote or a line break, has blanks at either end, or
// starts with '#' (which would start a comment line).
std::string CsvField(const std::string& text);

// The fields through CsvField, joined by commas, and a newline; ParseCsv
// reads them back as they were (a single empty field as "").
std::string CsvRow(const std::vector<std::string>& fields);

} // namespace fc
