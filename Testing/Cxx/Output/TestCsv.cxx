// The one CSV codec (Logic/Output/Csv.h): what it writes it reads back
// field for field (commas, quotes, line breaks, blanks at the ends, a
// leading '#'); unquoted fields are trimmed; blank lines are skipped and
// '#' lines kept apart with their line numbers; CRLF reads as LF; a record's
// line is its first even when a quoted field spans lines; and malformed
// quoting is an error naming the line.
#include "Csv.h"
#include "Errors.h"
#include "TestingMacros.h"

#include <string>
#include <vector>

namespace {

std::string ErrorOf(const std::string& text)
{
  try
  {
    fc::ParseCsv(text, "list.csv");
  }
  catch (const fc::InputError& e)
  {
    return e.what();
  }
  return std::string();
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions([] {
    const std::vector<std::string> awkward = { "plain", "a,b", "say \"hi\"", "two\nlines", " padded ", "#not a comment", "",
      "CR\r\nLF" };
    const std::string row = fc::CsvRow(awkward);
    FC_CHECK(row.back() == '\n');
    const fc::CsvText back = fc::ParseCsv(row + row, "round trip");
    FC_CHECK(back.Records.size() == 2);
    FC_CHECK(back.Records[0].Fields == awkward);
    FC_CHECK(back.Records[1].Fields == awkward);
    FC_CHECK(back.Records[0].Line == 1);
    FC_CHECK(back.Records[1].Line == 4); // the first record spans lines 1-3
    FC_CHECK(fc::CsvField("plain") == "plain");
    FC_CHECK(fc::CsvField("say \"hi\"") == "\"say \"\"hi\"\"\"");

    const fc::CsvText list = fc::ParseCsv(
      "# CoordinateSystem = LPS\r\ninput, inlet ,outlets\r\n\r\n  a.vtp ,\"1,2,3\" , \"4,5,6;7,8,9\"\r\n# end\n", "list");
    FC_CHECK(list.Comments.size() == 2);
    FC_CHECK(list.Comments[0].Line == 1 && list.Comments[0].Fields[0] == " CoordinateSystem = LPS");
    FC_CHECK(list.Comments[1].Line == 5 && list.Comments[1].Fields[0] == " end");
    FC_CHECK(list.Records.size() == 2);
    FC_CHECK((list.Records[0].Fields == std::vector<std::string>{ "input", "inlet", "outlets" }));
    FC_CHECK(list.Records[1].Line == 4);
    FC_CHECK((list.Records[1].Fields == std::vector<std::string>{ "a.vtp", "1,2,3", "4,5,6;7,8,9" }));
    // A last record without a line break, and an empty quoted field.
    const fc::CsvText last = fc::ParseCsv("x,\"\"", "last");
    FC_CHECK(last.Records.size() == 1 && (last.Records[0].Fields == std::vector<std::string>{ "x", "" }));

    const std::string after = ErrorOf("a,b\n\"c\"d,e\n");
    const std::string open = ErrorOf("a,b\n\nc,\"d\ne\n");
    std::printf("text after a closing quote: %s\nopen quote: %s\n", after.c_str(), open.c_str());
    FC_CHECK(after == "list.csv:2: text after a closing quote");
    FC_CHECK(open == "list.csv:3: a quoted field is not closed");
    return EXIT_SUCCESS;
  });
}
