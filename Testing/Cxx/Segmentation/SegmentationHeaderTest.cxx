// The segments of a .seg.nrrd header's fields: by name, label value and
// layer; malformed entries are errors, and no fields make it crash. (The
// fields themselves come from ITK's NRRD reader: LabelmapReaderTest.)
#include "Errors.h"
#include "SegmentationHeader.h"
#include "TestingMacros.h"

#include <random>

namespace {

// The "key:=value" lines of a header text, as the NRRD reader gives them.
std::map<std::string, std::string> Fields(const std::string& header)
{
  std::map<std::string, std::string> fields;
  size_t start = 0;
  while (start < header.size())
  {
    size_t end = header.find('\n', start);
    if (end == std::string::npos) end = header.size();
    const std::string line = header.substr(start, end - start);
    start = end + 1;
    const size_t separator = line.find(":=");
    if (separator != std::string::npos) fields[line.substr(0, separator)] = line.substr(separator + 2);
  }
  return fields;
}

std::vector<fc::SegmentInfo> ParseSegments(const std::string& header, const std::string& source)
{
  return fc::ParseSegments(Fields(header), source);
}

} // namespace

int main()
{
  const std::string header = "NRRD0004\n# Complete NRRD file format specification at:\n"
                             "type: unsigned char\ndimension: 3\nsizes: 4 4 4\n"
                             "Segment0_ID:=Segment_1\nSegment0_Name:=aorta\nSegment0_LabelValue:=1\nSegment0_Layer:=0\n"
                             "Segment1_ID:=Segment_2\nSegment1_Name:=left kidney \nSegment1_LabelValue:= 3\nSegment1_Layer:=1\n"
                             "Segmentation_MasterRepresentation:=Binary labelmap\n";
  const std::vector<fc::SegmentInfo> segments = ParseSegments(header, "test.seg.nrrd");
  FC_CHECK(segments.size() == 2);
  FC_CHECK(segments[0].Name == "aorta" && segments[0].LabelValue == 1 && segments[0].Layer == 0);
  FC_CHECK(segments[1].Name == "left kidney" && segments[1].LabelValue == 3 && segments[1].Layer == 1);
  FC_CHECK(segments[1].Id == "Segment_2");
  FC_CHECK(ParseSegments("NRRD0004\ntype: float\n", "plain.nrrd").empty());
  // A segment without a name is named by its ID.
  FC_CHECK(ParseSegments("NRRD0004\nSegment7_ID:=vessel\n", "x").front().Name == "vessel");

  FC_CHECK_THROWS(ParseSegments("NRRD0004\nSegment0_LabelValue:=one\n", "bad.seg.nrrd"), fc::InputError);
  FC_CHECK_THROWS(ParseSegments("NRRD0004\nSegment0_LabelValue:=0\n", "bad.seg.nrrd"), fc::InputError);
  FC_CHECK_THROWS(ParseSegments("NRRD0004\nSegment0_LabelValue:=99999999999999999999999\n", "bad.seg.nrrd"), fc::InputError);
  FC_CHECK_THROWS(ParseSegments("NRRD0004\nSegment0_Layer:=-1\n", "bad.seg.nrrd"), fc::InputError);

  // Fuzz: random bytes, and the valid header with bytes flipped, cut or
  // repeated. Only InputError may come out.
  std::mt19937 random(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  const std::string alphabet = "Segment0123456789_:=NameLabelValueLayerID\n -+.e";
  int errors = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    std::string text = header;
    const int kind = trial % 4;
    if (kind == 0)
    {
      text.assign(static_cast<size_t>(byte(random)) * 4, '\0');
      for (char& c : text)
      {
        c = static_cast<char>(byte(random));
      }
    }
    else if (kind == 1)
    {
      for (int k = 0; k < 1 + trial % 7; ++k)
      {
        text[static_cast<size_t>(random() % text.size())] = alphabet[random() % alphabet.size()];
      }
    }
    else if (kind == 2)
    {
      text = text.substr(random() % text.size(), random() % text.size());
    }
    else
    {
      for (int k = 0; k < 5; ++k)
      {
        text.insert(random() % (text.size() + 1), 1, static_cast<char>(byte(random)));
      }
    }
    try
    {
      for (const fc::SegmentInfo& segment : ParseSegments(text, "fuzz"))
      {
        FC_CHECK(segment.LabelValue >= 1 && segment.Layer >= 0 && !segment.Name.empty());
      }
    }
    catch (const fc::InputError&)
    {
      ++errors;
    }
  }
  std::printf("fuzz: %d of 20000 inputs rejected with InputError, none crashed\n", errors);
  return EXIT_SUCCESS;
}
