#pragma once
// Slicer's .seg.nrrd keeps one entry per segment in the NRRD header:
//   Segment0_ID:=aorta   Segment0_Name:=Aorta   Segment0_LabelValue:=1   Segment0_Layer:=0
// This parser reads only the header text and accepts any bytes without
// crashing: malformed lines are skipped, malformed segment entries are errors.
#include <map>
#include <string>
#include <vector>

namespace fc {

struct SegmentInfo {
  int Index = 0;          // N in Segment{N}_...
  std::string Id;
  std::string Name;
  int LabelValue = 1;
  int Layer = 0;
};

// The header of a NRRD file: the text before the first empty line (or the
// whole text when there is none), at most maxBytes. Throws InputError naming
// path when the file cannot be opened or does not start with "NRRD".
std::string ReadNrrdHeaderText(const std::string& path, size_t maxBytes = 1 << 20);

// "key:=value" pairs of a NRRD header (keys as written; values trimmed).
std::map<std::string, std::string> ParseNrrdKeyValues(const std::string& headerText);

// The segments a .seg.nrrd header describes, by increasing N. Empty when the
// header has no Segment{N}_ keys (a plain labelmap). Throws InputError naming
// sourceName on a non-integer label value or layer, or a label value outside
// 1..2^24 or a layer outside 0..1000.
std::vector<SegmentInfo> ParseSegments(const std::string& headerText, const std::string& sourceName);

} // namespace fc
