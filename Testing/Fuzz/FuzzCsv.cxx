// libFuzzer target: comma-separated text as the batch case list and Slicer's
// .fcsv point lists are read (ParseCsv). Either it succeeds or throws
// fc::InputError; and every record it reads, written back with CsvRow, reads
// back as the same fields.
#include "Csv.h"
#include "Errors.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  fc::CsvText csv;
  try
  {
    csv = fc::ParseCsv(text, "fuzz.csv");
  }
  catch (const fc::InputError&)
  {
    return 0;
  }
  for (const fc::CsvRecord& record : csv.Records)
  {
    const fc::CsvText again = fc::ParseCsv(fc::CsvRow(record.Fields), "written");
    if (again.Records.size() != 1 || again.Records[0].Fields != record.Fields || !again.Comments.empty())
    {
      std::abort(); // what CsvRow writes must read back as it was
    }
  }
  return 0;
}
