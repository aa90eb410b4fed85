#include "LabelmapReader.h"
#include "Errors.h"
#include "SegmentationHeader.h"

#include "ItkVolumeReader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace fc {

namespace {

std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool IsNrrd(const std::string& lower)
{
  return EndsWith(lower, ".nrrd") || EndsWith(lower, ".nhdr");
}

} // namespace

bool IsLabelmapFile(const std::string& path)
{
  const std::string lower = Lower(path);
  for (const char* extension : { ".nrrd", ".nhdr", ".nii", ".nii.gz", ".mha", ".mhd" })
  {
    if (EndsWith(lower, extension))
    {
      return true;
    }
  }
  return false;
}

BinaryLabelmap ReadBinaryLabelmap(const std::string& path, const LabelmapReadOptions& options)
{
  std::error_code error;
  if (!std::filesystem::exists(std::filesystem::u8path(path), error))
  {
    throw InputError(path + ": no such file");
  }
  const std::string lower = Lower(path);

  // Segments first, from the header alone: they tell which layer and label
  // value the lumen is before ITK reads any voxel.
  LabelSelection selection = options.Selection;
  int layer = 0;
  std::string what = path;
  std::vector<SegmentInfo> segments;
  if (IsNrrd(lower))
  {
    segments = ParseSegments(ReadImageHeaderFields(path), path);
  }
  if (!segments.empty() && !selection.Threshold && !selection.Label)
  {
    std::string names;
    for (const SegmentInfo& segment : segments)
    {
      names += (names.empty() ? "'" : ", '") + segment.Name + "'";
    }
    const SegmentInfo* chosen = nullptr;
    if (!options.SegmentName.empty())
    {
      for (const SegmentInfo& segment : segments)
      {
        if (segment.Name == options.SegmentName || (segment.Name != segment.Id && segment.Id == options.SegmentName))
        {
          chosen = &segment;
          break;
        }
      }
      if (!chosen)
      {
        throw InputError(path + ": no segment named '" + options.SegmentName + "' (the file holds " + names + ")");
      }
    }
    else if (segments.size() == 1)
    {
      chosen = &segments.front();
    }
    else
    {
      throw InputError(path + ": the segmentation holds " + std::to_string(segments.size()) + " segments (" + names +
        "): choose one with --segment NAME");
    }
    selection.Label = chosen->LabelValue;
    layer = chosen->Layer;
    what = path + " (segment '" + chosen->Name + "')";
  }
  else if (!options.SegmentName.empty())
  {
    throw InputError(path + ": --segment '" + options.SegmentName + "' given, but the file holds no segments (it is not a Slicer .seg.nrrd)" +
      (selection.Label || selection.Threshold ? " or --label / --threshold was given too" : ""));
  }

  const ItkVolume volume = ReadItkVolume(path, layer);
  BinaryLabelmap placement;
  for (int r = 0; r < 3; ++r)
  {
    placement.Origin[r] = volume.Origin[r];
    placement.Spacing[r] = volume.Spacing[r];
    for (int c = 0; c < 3; ++c)
    {
      placement.Direction(r, c) = volume.Direction[3 * r + c];
    }
  }
  return SelectLumen(volume.Values, selection, what, &placement);
}

} // namespace fc
