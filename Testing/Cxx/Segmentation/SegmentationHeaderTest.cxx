// The .seg.nrrd header parser: segments by name, label value and layer;
// malformed entries are errors, and no input makes it crash.
#include "Errors.h"
#include "SegmentationHeader.h"
#include "TestingMacros.h"

#include <random>

int main()
{
  const std::string header = "NRRD0004\n# Complete NRRD file format specification at:\n"
                             "type: unsigned char\ndimension: 3\nsizes: 4 4 4\n"
                             "Segment0_ID:=Segment_1\nSegment0_Name:=aorta\nSegment0_LabelValue:=1\nSegment0_Layer:=0\n"
                             "Segment1_ID:=Segment_2\nSegment1_Name:=left kidney \nSegment1_LabelValue:= 3\nSegment1_Layer:=1\n"
                             "Segmentation_MasterRepresentation:=Binary labelmap\n";
  const std::vector<fc::SegmentInfo> segments = fc::ParseSegments(header, "test.seg.nrrd");
  FC_CHECK(segments.size() == 2);
  FC_CHECK(segments[0].Name == "aorta" && segments[0].LabelValue == 1 && segments[0].Layer == 0);
  FC_CHECK(segments[1].Name == "left kidney" && segments[1].LabelValue == 3 && segments[1].Layer == 1);
  FC_CHECK(segments[1].Id == "Segment_2");
  FC_CHECK(fc::ParseSegments("NRRD0004\ntype: float\n", "plain.nrrd").empty());
  // A segment without a name is named by its ID.
  FC_CHECK(fc::ParseSegments("NRRD0004\nSegment7_ID:=vessel\n", "x").front().Name == "vessel");

  FC_CHECK_THROWS(fc::ParseSegments("NRRD0004\nSegment0_LabelValue:=one\n", "bad.seg.nrrd"), fc::InputError);
  FC_CHECK_THROWS(fc::ParseSegments("NRRD0004\nSegment0_LabelValue:=0\n", "bad.seg.nrrd"), fc::InputError);
  FC_CHECK_THROWS(fc::ParseSegments("NRRD0004\nSegment0_LabelValue:=99999999999999999999999\n", "bad.seg.nrrd"), fc::InputError);
  FC_CHECK_THROWS(fc::ParseSegments("NRRD0004\nSegment0_Layer:=-1\n", "bad.seg.nrrd"), fc::InputError);
  FC_CHECK_THROWS(fc::ReadNrrdHeaderText(fctest::OutputFile("absent.seg.nrrd")), fc::InputError);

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
      for (const fc::SegmentInfo& segment : fc::ParseSegments(text, "fuzz"))
      {
        FC_CHECK(segment.LabelValue >= 1 && segment.Layer >= 0 && !segment.Name.empty());
      }
      fc::ParseNrrdKeyValues(text);
    }
    catch (const fc::InputError&)
    {
      ++errors;
    }
  }
  std::printf("fuzz: %d of 20000 inputs rejected with InputError, none crashed\n", errors);
  return EXIT_SUCCESS;
}
