#pragma once
// Slicer's .seg.nrrd keeps one entry per segment in the NRRD header:
//   Segment0_ID:=aorta   Segment0_Name:=Aorta   Segment0_LabelValue:=1   Segment0_Layer:=0
// ITK's NRRD reader gives these pairs (ReadImageHeaderFields, escapes
// undone); this reads the segments from them. Malformed segment entries are
// errors, other keys are ignored.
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

// The segments the header fields of a .seg.nrrd describe, by increasing N
// (values trimmed). Empty when there are no Segment{N}_ keys (a plain
// labelmap). Throws InputError naming sourceName on a non-integer label value
// or layer, or a label value outside 1..2^24 or a layer outside 0..1000.
std::vector<SegmentInfo> ParseSegments(const std::map<std::string, std::string>& headerFields, const std::string& sourceName);

} // namespace fc
