#include "BinaryLabelmap.h"
#include "Errors.h"

#include <Eigen/LU>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <set>
#include <sstream>

namespace fc {

Eigen::Vector3d BinaryLabelmap::IndexToPhysical(const Eigen::Vector3d& index) const
{
  return this->Origin + this->Direction * this->Spacing.cwiseProduct(index);
}

Eigen::Vector3d BinaryLabelmap::PhysicalToIndex(const Eigen::Vector3d& point) const
{
  return (this->Direction.inverse() * (point - this->Origin)).cwiseQuotient(this->Spacing);
}

BinaryLabelmap SelectLumen(vtkImageData* image, const LabelSelection& selection, const std::string& what,
  const BinaryLabelmap* placement)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    throw InputError(what + ": the image has no voxel values");
  }
  int dims[3];
  image->GetDimensions(dims);
  int flat = 0;
  for (int k = 0; k < 3; ++k)
  {
    flat += dims[k] <= 1 ? 1 : 0;
  }
  if (flat > 0)
  {
    throw InputError(what + ": the image is " + std::to_string(3 - flat) + "-D (" + std::to_string(dims[0]) + " x " +
      std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " voxels); a 3-D labelmap or volume is needed");
  }
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (scalars->GetNumberOfTuples() != count)
  {
    throw InputError(what + ": the image holds fewer voxel values than its size says");
  }

  auto mask = vtkSmartPointer<vtkUnsignedCharArray>::New();
  mask->SetName("lumen");
  mask->SetNumberOfValues(count);
  vtkIdType inside = 0;
  if (selection.Threshold)
  {
    const double low = selection.Threshold->first, high = selection.Threshold->second;
    for (vtkIdType v = 0; v < count; ++v)
    {
      const double value = scalars->GetComponent(v, 0);
      const bool in = value >= low && value <= high;
      mask->SetValue(v, in ? 1 : 0);
      inside += in ? 1 : 0;
    }
    if (inside == 0)
    {
      std::ostringstream message;
      double range[2];
      scalars->GetRange(range, 0);
      message << what << ": no voxel has a value in the threshold range [" << low << ", " << high
              << "] (the image values run from " << range[0] << " to " << range[1] << ")";
      throw InputError(message.str());
    }
  }
  else
  {
    std::set<double> values;
    bool integral = true;
    for (vtkIdType v = 0; v < count && values.size() <= 256; ++v)
    {
      const double value = scalars->GetComponent(v, 0);
      if (!std::isfinite(value) || value != std::floor(value))
      {
        integral = false;
      }
      values.insert(value);
    }
    values.erase(0.0);
    double label = 0;
    if (selection.Label)
    {
      label = *selection.Label;
    }
    else if (!integral || values.size() > 255)
    {
      throw InputError(what + ": a grey-level image (not a labelmap): give the lumen's value range with --threshold LOW[,HIGH]");
    }
    else if (values.size() > 1)
    {
      std::ostringstream labels;
      int shown = 0;
      for (double value : values)
      {
        labels << (shown ? ", " : "") << value;
        if (++shown == 10)
        {
          labels << ", ...";
          break;
        }
      }
      throw InputError(what + ": the labelmap holds several labels (" + labels.str() +
        "): choose one with --label N (or --threshold LOW[,HIGH] for a grey-level image)");
    }
    else if (values.empty())
    {
      throw InputError(what + ": the labelmap is empty (every voxel is 0)");
    }
    else
    {
      label = *values.begin();
    }
    for (vtkIdType v = 0; v < count; ++v)
    {
      const bool in = scalars->GetComponent(v, 0) == label;
      mask->SetValue(v, in ? 1 : 0);
      inside += in ? 1 : 0;
    }
    if (inside == 0)
    {
      throw InputError(what + ": label " + std::to_string(static_cast<long long>(label)) + " is empty (no voxel holds it)");
    }
  }

  BinaryLabelmap labelmap;
  if (placement)
  {
    labelmap = *placement;
  }
  else
  {
    double origin[3], spacing[3];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    labelmap.Origin = Eigen::Vector3d(origin[0], origin[1], origin[2]);
    labelmap.Spacing = Eigen::Vector3d(spacing[0], spacing[1], spacing[2]);
  }
  if (!(labelmap.Spacing.minCoeff() > 0) || !std::isfinite(labelmap.Spacing.maxCoeff()) ||
    !(std::fabs(labelmap.Direction.determinant()) > 1e-6) || !labelmap.Origin.allFinite())
  {
    throw InputError(what + ": the image has a zero, negative or non-finite spacing or a degenerate direction matrix");
  }
  labelmap.Mask = vtkSmartPointer<vtkImageData>::New();
  labelmap.Mask->SetDimensions(dims);
  labelmap.Mask->GetPointData()->SetScalars(mask);
  return labelmap;
}

BinaryLabelmap LabelmapFromImageData(vtkImageData* image, const std::string& what)
{
  return SelectLumen(image, LabelSelection(), what);
}

} // namespace fc
