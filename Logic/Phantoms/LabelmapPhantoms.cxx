#include "LabelmapPhantoms.h"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace fc {

vtkSmartPointer<vtkImageData> MakeTreeLabelmap()
{
  struct Capsule {
    Eigen::Vector3d A, B;
    double Radius;
  };
  const double voxel = 0.3;
  const Eigen::Vector3d origin(-24, -24, 0);
  const std::vector<Capsule> capsules = { { { 0, 0, 3 }, { 0, 0, 60 }, 4.0 }, { { 0, 0, 20 }, { 18, 0, 20 }, 1.0 },
    { { 0, 0, 35 }, { -12, 10, 50 }, 2.0 }, { { 0, 0, 45 }, { 5, -18, 55 }, 0.9 }, { { 0, 0, 60 }, { 10, 0, 68 }, 3.0 },
    { { 0, 0, 60 }, { -10, 0, 68 }, 2.5 } };
  const int dims[3] = { 160, 160, 240 };
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(voxel, voxel, voxel);
  image->SetOrigin(origin.data());
  vtkNew<vtkUnsignedCharArray> values;
  values->SetNumberOfValues(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  values->FillValue(0);
  for (const Capsule& c : capsules)
  {
    const Eigen::Vector3d ab = c.B - c.A;
    // The voxels of the capsule's bounding box only.
    int low[3], high[3];
    for (int d = 0; d < 3; ++d)
    {
      low[d] = std::max(0, static_cast<int>(std::floor((std::min(c.A[d], c.B[d]) - c.Radius - origin[d]) / voxel)));
      high[d] = std::min(dims[d] - 1, static_cast<int>(std::ceil((std::max(c.A[d], c.B[d]) + c.Radius - origin[d]) / voxel)));
    }
    for (int k = low[2]; k <= high[2]; ++k)
      for (int j = low[1]; j <= high[1]; ++j)
        for (int i = low[0]; i <= high[0]; ++i)
        {
          const Eigen::Vector3d p = origin + voxel * Eigen::Vector3d(i, j, k) - c.A;
          const double t = std::min(1.0, std::max(0.0, p.dot(ab) / ab.squaredNorm()));
          if ((p - t * ab).squaredNorm() <= c.Radius * c.Radius)
          {
            values->SetValue((static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i, 1);
          }
        }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

} // namespace fc
