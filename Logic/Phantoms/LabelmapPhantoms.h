#pragma once
// Vessels as labelmaps, for the segmentation path: what a Slicer user's
// segmentation of a vascular tree looks like, voxel staircase included.
#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace fc {

// A trunk of radius 4 mm along z (z = 3 to 60) with five branches of radius
// 0.9 to 3 mm, unioned capsules in a 160 x 160 x 240 mask of 0.3 mm voxels
// (origin (-24, -24, 0) mm; 1 inside, 0 outside): side branches leave the
// trunk at z = 20 (R 1, at 90 degrees), 35 (R 2, oblique) and 45 (R 0.9),
// and the trunk splits at z = 60 into R 3 and R 2.5. Its six ends lie
// within the image, so the surface closes there.
vtkSmartPointer<vtkImageData> MakeTreeLabelmap();

} // namespace fc
