#include "SegmentationHeader.h"
#include "Errors.h"

#include <cerrno>
#include <cstdlib>

namespace fc {

namespace {

std::string Trim(const std::string& text)
{
  const char* blanks = " \t\r\n";
  const size_t first = text.find_first_not_of(blanks);
  if (first == std::string::npos)
  {
    return std::string();
  }
  const size_t last = text.find_last_not_of(blanks);
  return text.substr(first, last - first + 1);
}

bool ParseWholeInteger(const std::string& text, long long minimum, long long maximum, long long& value)
{
  const std::string trimmed = Trim(text);
  if (trimmed.empty() || trimmed.size() > 20)
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long long parsed = std::strtoll(trimmed.c_str(), &end, 10);
  if (errno != 0 || end == nullptr || *end != '\0' || parsed < minimum || parsed > maximum)
  {
    return false;
  }
  value = parsed;
  return true;
}

} // namespace

std::vector<SegmentInfo> ParseSegments(const std::map<std::string, std::string>& headerFields, const std::string& sourceName)
{
  std::map<long long, SegmentInfo> segments;
  for (const auto& headerField : headerFields)
  {
    const std::pair<std::string, std::string> entry(Trim(headerField.first), Trim(headerField.second));
    const std::string& key = entry.first;
    if (key.compare(0, 7, "Segment") != 0)
    {
      continue;
    }
    const size_t underscore = key.find('_', 7);
    if (underscore == std::string::npos || underscore == 7)
    {
      continue; // "Segmentation_MasterRepresentation" and the like
    }
    long long index = 0;
    if (!ParseWholeInteger(key.substr(7, underscore - 7), 0, 1000000, index))
    {
      continue;
    }
    const std::string field = key.substr(underscore + 1);
    SegmentInfo& segment = segments[index];
    segment.Index = static_cast<int>(index);
    const std::string where = sourceName + ": header key " + key;
    if (field == "ID")
    {
      segment.Id = entry.second;
    }
    else if (field == "Name")
    {
      segment.Name = entry.second;
    }
    else if (field == "LabelValue")
    {
      long long label = 0;
      if (!ParseWholeInteger(entry.second, 1, 1 << 24, label))
      {
        throw InputError(where + ": '" + entry.second.substr(0, 40) + "' is not a label value (a whole number from 1 to 16777216)");
      }
      segment.LabelValue = static_cast<int>(label);
    }
    else if (field == "Layer")
    {
      long long layer = 0;
      if (!ParseWholeInteger(entry.second, 0, 1000, layer))
      {
        throw InputError(where + ": '" + entry.second.substr(0, 40) + "' is not a layer number (0 to 1000)");
      }
      segment.Layer = static_cast<int>(layer);
    }
  }
  std::vector<SegmentInfo> list;
  for (auto& entry : segments)
  {
    if (entry.second.Name.empty())
    {
      entry.second.Name = entry.second.Id.empty() ? "Segment_" + std::to_string(entry.first) : entry.second.Id;
    }
    list.push_back(entry.second);
  }
  return list;
}

} // namespace fc
