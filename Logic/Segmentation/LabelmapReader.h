#pragma once
// Reads a labelmap or grey-level volume through ITK: NRRD (.nrrd, .nhdr),
// NIfTI (.nii, .nii.gz), MetaImage (.mha, .mhd) and Slicer's segmentation
// files (.seg.nrrd). The mask keeps ITK's origin, spacing and direction
// cosines, so surfaces built from it are in the image's physical LPS space.
#include "BinaryLabelmap.h"

#include <string>
#include <vector>

namespace fc {

struct LabelmapReadOptions {
  std::string SegmentName; // --segment NAME (.seg.nrrd); empty: the only segment
  LabelSelection Selection;
};

// True when path names an image format this reader takes (by extension).
bool IsLabelmapFile(const std::string& path);

// Throws InputError naming path: missing or unreadable file, a 2-D image, a
// segment name the file does not hold (the message lists the names), several
// segments and no --segment, a grey-level image without --threshold, an empty
// label or segment.
BinaryLabelmap ReadBinaryLabelmap(const std::string& path, const LabelmapReadOptions& options);

} // namespace fc
