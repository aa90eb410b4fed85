// Labelmaps and volumes through ITK: NRRD, NIfTI, MetaImage and .seg.nrrd,
// with direction cosines and origin honoured, and a clear error for each
// unusable input.
#include "Errors.h"
#include "LabelmapReader.h"
#include "LabelmapSurface.h"
#include "TestImages.h"
#include "TestingMacros.h"

#include <fstream>
#include <vtkPolyData.h>

namespace {

const double Spacing[3] = { 0.5, 0.5, 1.0 };
const double Origin[3] = { 10, 20, -5 };
const double Flip[9] = { -1, 0, 0, 0, -1, 0, 0, 0, 1 };

// A 12 x 12 x 10 volume: a block of value `inside` at i, j in [3, 8], k in [2, 7].
std::vector<float> Block(float inside, float outside = 0)
{
  std::vector<float> values(12 * 12 * 10, outside);
  for (int k = 2; k <= 7; ++k)
    for (int j = 3; j <= 8; ++j)
      for (int i = 3; i <= 8; ++i)
        values[(k * 12 + j) * 12 + i] = inside;
  return values;
}

void WriteSegNrrd(const std::string& path, const std::string& segmentKeys, const std::vector<unsigned char>& voxels)
{
  std::ofstream file(path, std::ios::binary);
  file << "NRRD0004\ntype: unsigned char\ndimension: 3\nspace: left-posterior-superior\nsizes: 12 12 10\n"
          "space directions: (-0.5,0,0) (0,-0.5,0) (0,0,1)\nkinds: domain domain domain\nendian: little\n"
          "encoding: raw\nspace origin: (10,20,-5)\n"
       << segmentKeys << "\n";
  file.write(reinterpret_cast<const char*>(voxels.data()), static_cast<std::streamsize>(voxels.size()));
}

} // namespace

int main()
{
  FC_CHECK(fc::IsLabelmapFile("a.nii.gz") && fc::IsLabelmapFile("A.SEG.NRRD") && fc::IsLabelmapFile("b.mha"));
  FC_CHECK(!fc::IsLabelmapFile("a.vtp") && !fc::IsLabelmapFile("a.stl"));

  // The same block in three formats lands at the same physical place: with
  // direction (-1, -1, 1), x and y run from the origin downward.
  for (const char* name : { "block.nrrd", "block.nii.gz", "block.mha" })
  {
    const std::string path = fctest::OutputFile(name);
    fctest::WriteFloatVolume(path, { 12, 12, 10 }, Block(1), Spacing, Origin, Flip);
    const fc::BinaryLabelmap labelmap = fc::ReadBinaryLabelmap(path, {});
    const fc::LabelmapSurface surface = fc::ExtractLabelmapSurface(labelmap, fc::LabelmapSurfaceParameters());
    double b[6];
    surface.Surface->GetBounds(b);
    std::printf("%s: bounds x %.2f..%.2f y %.2f..%.2f z %.2f..%.2f\n", name, b[0], b[1], b[2], b[3], b[4], b[5]);
    // Voxel centers i = 3..8 -> x = 10 - 0.5 i = 8.5..6.0; the surface lies
    // half a voxel outside the centers, and smoothing moves it by at most
    // another half voxel (0.25 mm in x and y, 0.5 mm in z).
    FC_CHECK_NEAR(b[0], 6.0 - 0.25, 0.26);
    FC_CHECK_NEAR(b[1], 8.5 + 0.25, 0.26);
    FC_CHECK_NEAR(b[2], 16.0 - 0.25, 0.26);
    FC_CHECK_NEAR(b[3], 18.5 + 0.25, 0.26);
    FC_CHECK_NEAR(b[4], -3.0 - 0.5, 0.51);
    FC_CHECK_NEAR(b[5], 2.0 + 0.5, 0.51);
  }

  // Grey-level input with a threshold (a level set, negative inside).
  const std::string levelSet = fctest::OutputFile("levelset.mha");
  fctest::WriteFloatVolume(levelSet, { 12, 12, 10 }, Block(-1.5f, 2.25f), Spacing, Origin, Flip);
  fc::LabelmapReadOptions threshold;
  threshold.Selection.Threshold = std::make_pair(-1e9, 0.0);
  FC_CHECK(fc::ReadBinaryLabelmap(levelSet, threshold).Mask != nullptr);
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(levelSet, {}), fc::InputError); // non-binary, no threshold
  threshold.Selection.Threshold = std::make_pair(10.0, 20.0);
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(levelSet, threshold), fc::InputError); // empty selection

  // Labels.
  const std::string labels = fctest::OutputFile("labels.nrrd");
  std::vector<float> two = Block(2);
  two[0] = 5;
  fctest::WriteFloatVolume(labels, { 12, 12, 10 }, two, Spacing, Origin, Flip);
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(labels, {}), fc::InputError); // several labels, no --label
  fc::LabelmapReadOptions label;
  label.Selection.Label = 2;
  FC_CHECK(fc::ReadBinaryLabelmap(labels, label).Mask != nullptr);
  label.Selection.Label = 7;
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(labels, label), fc::InputError); // empty label
  const std::string empty = fctest::OutputFile("empty.nrrd");
  fctest::WriteFloatVolume(empty, { 12, 12, 10 }, Block(0), Spacing, Origin, Flip);
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(empty, {}), fc::InputError); // all zero

  // A 2-D image, a single slice, a missing file, a file that is no image.
  const std::string flat = fctest::OutputFile("slice.nrrd");
  fctest::WriteFloatVolume(flat, { 12, 12 }, std::vector<float>(144, 1), Spacing, Origin, Flip);
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(flat, {}), fc::InputError);
  const std::string oneSlice = fctest::OutputFile("one-slice.nii");
  fctest::WriteFloatVolume(oneSlice, { 12, 12, 1 }, std::vector<float>(144, 1), Spacing, Origin, Flip);
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(oneSlice, {}), fc::InputError);
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(fctest::OutputFile("absent.nrrd"), {}), fc::InputError);
  const std::string junk = fctest::OutputFile("junk.mha");
  std::ofstream(junk) << "not an image\n";
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(junk, {}), fc::InputError);

  // Slicer segmentation files: segments by name.
  std::vector<unsigned char> voxels(12 * 12 * 10, 0);
  const std::vector<float> block = Block(1);
  for (size_t v = 0; v < voxels.size(); ++v)
  {
    voxels[v] = block[v] > 0 ? 3 : (v % 97 == 0 ? 1 : 0);
  }
  const std::string seg = fctest::OutputFile("vessels.seg.nrrd");
  WriteSegNrrd(seg, "Segment0_ID:=Segment_1\nSegment0_Name:=noise\nSegment0_LabelValue:=1\nSegment0_Layer:=0\n"
                    "Segment1_ID:=Segment_2\nSegment1_Name:=aorta\nSegment1_LabelValue:=3\nSegment1_Layer:=0\n", voxels);
  fc::LabelmapReadOptions segment;
  segment.SegmentName = "aorta";
  const fc::BinaryLabelmap aorta = fc::ReadBinaryLabelmap(seg, segment);
  FC_CHECK_NEAR(aorta.Direction(0, 0), -1, 1e-9);
  FC_CHECK_NEAR(aorta.Origin[1], 20, 1e-9);
  segment.SegmentName = "kidney";
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(seg, segment), fc::InputError); // absent segment name
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(seg, {}), fc::InputError);      // two segments, none chosen
  segment.SegmentName = "aorta";
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(labels, segment), fc::InputError); // --segment on a plain labelmap
  const std::string single = fctest::OutputFile("single.seg.nrrd");
  WriteSegNrrd(single, "Segment0_ID:=Segment_1\nSegment0_Name:=aorta\nSegment0_LabelValue:=3\nSegment0_Layer:=0\n", voxels);
  FC_CHECK(fc::ReadBinaryLabelmap(single, {}).Mask != nullptr); // the only segment by default
  const std::string badLayer = fctest::OutputFile("layer.seg.nrrd");
  WriteSegNrrd(badLayer, "Segment0_Name:=aorta\nSegment0_LabelValue:=3\nSegment0_Layer:=4\n", voxels);
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(badLayer, {}), fc::InputError); // layer absent
  // NRRD escapes a backslash in a header value as two: a segment Slicer
  // named "left\right" is written "left\\right" and chosen by its own name.
  const std::string escaped = fctest::OutputFile("escaped.seg.nrrd");
  WriteSegNrrd(escaped, "Segment0_Name:=noise\nSegment0_LabelValue:=1\n"
                        "Segment1_Name:=left\\\\right\nSegment1_LabelValue:=3\n", voxels);
  segment.SegmentName = "left\\right";
  const fc::BinaryLabelmap unescaped = fc::ReadBinaryLabelmap(escaped, segment);
  FC_CHECK(unescaped.Mask != nullptr);
  FC_CHECK_NEAR(unescaped.Origin[1], 20, 1e-9);
  segment.SegmentName = "left\\\\right";
  FC_CHECK_THROWS(fc::ReadBinaryLabelmap(escaped, segment), fc::InputError); // the name as written is no segment

  // Two layers (overlapping segments): Slicer writes a 4-D NRRD whose first
  // axis is the layer list.
  {
    const std::string layered = fctest::OutputFile("layers.seg.nrrd");
    std::ofstream file(layered, std::ios::binary);
    file << "NRRD0004\ntype: unsigned char\ndimension: 4\nspace: left-posterior-superior\nsizes: 2 12 12 10\n"
            "space directions: none (-0.5,0,0) (0,-0.5,0) (0,0,1)\nkinds: list domain domain domain\nendian: little\n"
            "encoding: raw\nspace origin: (10,20,-5)\n"
            "Segment0_Name:=outer\nSegment0_LabelValue:=1\nSegment0_Layer:=0\n"
            "Segment1_Name:=inner\nSegment1_LabelValue:=1\nSegment1_Layer:=1\n\n";
    for (size_t v = 0; v < block.size(); ++v)
    {
      const unsigned char pair[2] = { 1, static_cast<unsigned char>(block[v] > 0 ? 1 : 0) };
      file.write(reinterpret_cast<const char*>(pair), 2);
    }
    file.close();
    fc::LabelmapReadOptions inner;
    inner.SegmentName = "inner";
    const fc::BinaryLabelmap layer = fc::ReadBinaryLabelmap(layered, inner);
    std::vector<size_t> sizes;
    fc::LabelConnectedPieces(layer, sizes);
    FC_CHECK(sizes.size() == 1 && sizes[0] == 6 * 6 * 6);
    FC_CHECK_NEAR(layer.Origin[0], 10, 1e-9);
  }
  return EXIT_SUCCESS;
}
