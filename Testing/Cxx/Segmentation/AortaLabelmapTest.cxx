// The real aorta labelmap (0.88 x 0.88 x 1.5 mm, direction (-1, -1, 1)) and
// its level set. ITK places the lumen in physical LPS space; VMTK's
// aorta-surface.vtp of the same aorta is in RAS (x and y negated, the image's
// directions ignored), so the LPS surface must match it with x, y negated.
#include "LabelmapReader.h"
#include "LabelmapSurface.h"
#include "TestingMacros.h"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>

namespace {
size_t Count(const fc::BinaryLabelmap& labelmap)
{
  auto* mask = vtkUnsignedCharArray::SafeDownCast(labelmap.Mask->GetPointData()->GetScalars());
  size_t count = 0;
  for (vtkIdType v = 0; v < mask->GetNumberOfValues(); ++v)
  {
    count += mask->GetValue(v);
  }
  return count;
}
} // namespace

int main()
{
  const std::string nrrd = fctest::SharedDataFile("vmtk/aorta-segmentation.nrrd");
  const std::string levelSet = fctest::SharedDataFile("vmtk/aorta-final-levelset.mha");
  const std::string vmtk = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  FC_REQUIRE_SHARED_DATA(nrrd);
  FC_REQUIRE_SHARED_DATA(levelSet);
  FC_REQUIRE_SHARED_DATA(vmtk);

  const fc::BinaryLabelmap labelmap = fc::ReadBinaryLabelmap(nrrd, {});
  FC_CHECK_NEAR(labelmap.Spacing[0], 0.878906, 1e-5);
  FC_CHECK_NEAR(labelmap.Spacing[2], 1.50009, 1e-5);
  FC_CHECK_NEAR(labelmap.Direction(0, 0), -1, 1e-9);
  FC_CHECK_NEAR(labelmap.Direction(1, 1), -1, 1e-9);
  FC_CHECK_NEAR(labelmap.Origin[0], -156.445, 1e-3);
  FC_CHECK(Count(labelmap) == 11590);

  // The level set thresholded below zero is the same lumen.
  fc::LabelmapReadOptions threshold;
  threshold.Selection.Threshold = std::make_pair(-1e30, -1e-30);
  FC_CHECK(Count(fc::ReadBinaryLabelmap(levelSet, threshold)) == 11590);

  const fc::LabelmapSurface surface = fc::ExtractLabelmapSurface(labelmap, fc::LabelmapSurfaceParameters());
  double b[6];
  surface.Surface->GetBounds(b);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(vmtk.c_str());
  reader->Update();
  double v[6];
  reader->GetOutput()->GetBounds(v);
  std::printf("labelmap surface (LPS): x %.1f..%.1f y %.1f..%.1f z %.1f..%.1f, %lld triangles\n", b[0], b[1], b[2], b[3],
    b[4], b[5], (long long)surface.Surface->GetNumberOfPolys());
  std::printf("VMTK surface:           x %.1f..%.1f y %.1f..%.1f z %.1f..%.1f\n", v[0], v[1], v[2], v[3], v[4], v[5]);
  // Within about a voxel of VMTK's level-set surface.
  FC_CHECK_NEAR(b[0], -v[1], 1.5);
  FC_CHECK_NEAR(b[1], -v[0], 1.5);
  FC_CHECK_NEAR(b[2], -v[3], 1.5);
  FC_CHECK_NEAR(b[3], -v[2], 1.5);
  FC_CHECK_NEAR(b[4], v[4], 2.0);
  FC_CHECK_NEAR(b[5], v[5], 2.0);
  return EXIT_SUCCESS;
}
