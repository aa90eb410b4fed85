#pragma once
// A binary mask of the lumen on a voxel grid, with the grid's placement in
// physical space (ITK's convention, LPS millimetres for medical images):
//   physical = Origin + Direction * (Spacing .* index).
#include <Eigen/Core>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fc {

struct BinaryLabelmap {
  // Unsigned char, 1 inside, 0 outside; origin 0 and spacing 1 (index space).
  vtkSmartPointer<vtkImageData> Mask;
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d Spacing = Eigen::Vector3d::Ones();
  Eigen::Matrix3d Direction = Eigen::Matrix3d::Identity();

  Eigen::Vector3d IndexToPhysical(const Eigen::Vector3d& index) const;
  Eigen::Vector3d PhysicalToIndex(const Eigen::Vector3d& point) const;
  // Smallest spacing, the voxel size quoted in messages and tolerances.
  double VoxelSize() const { return this->Spacing.minCoeff(); }
};

// Which voxels of a label or grey-level image are the lumen.
struct LabelSelection {
  std::optional<int> Label;                          // --label N
  std::optional<std::pair<double, double>> Threshold; // --threshold LOW[,HIGH]: LOW <= v <= HIGH
};

// Builds the mask from the first component of image's scalars (any type);
// the image's own origin and spacing are used unless placement is given.
// Without a label or threshold the image must hold 0 and one other value.
// Throws InputError naming what: an image with no scalars or not 3-D (a
// dimension of size 1), a grey-level or multi-label image without --threshold
// or --label, an empty selection.
BinaryLabelmap SelectLumen(vtkImageData* image, const LabelSelection& selection, const std::string& what,
  const BinaryLabelmap* placement = nullptr);

// A labelmap from fc::Voxelize or any vtkImageData (axis-aligned).
BinaryLabelmap LabelmapFromImageData(vtkImageData* image, const std::string& what);

} // namespace fc
