#include "PhantomModifiers.h"

#include "Errors.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBBTree.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

namespace fc {

void AddSurfaceNoise(Phantom& phantom, double sigma, unsigned int seed)
{
  if (!(sigma >= 0) || !std::isfinite(sigma))
  {
    throw InputError("AddSurfaceNoise: sigma must be a non-negative number");
  }
  vtkPolyData* surface = phantom.Capped.Surface;
  vtkDataArray* tags = surface ? surface->GetCellData()->GetArray(BoundaryIdArrayName) : nullptr;
  if (!tags)
  {
    throw InputError("AddSurfaceNoise: the phantom has no tagged surface");
  }
  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  std::vector<Eigen::Vector3d> normals(numberOfPoints, Eigen::Vector3d::Zero());
  std::vector<char> onCap(numberOfPoints, 0);
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    surface->GetCellPoints(c, npts, pts);
    if (tags->GetTuple1(c) != WallId)
    {
      for (vtkIdType i = 0; i < npts; ++i)
      {
        onCap[pts[i]] = 1;
      }
      continue;
    }
    Eigen::Vector3d p[3];
    for (int i = 0; i < 3; ++i)
    {
      surface->GetPoint(pts[i], p[i].data());
    }
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    for (int i = 0; i < 3; ++i)
    {
      normals[pts[i]] += n;
    }
  }
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  vtkNew<vtkPoints> moved;
  moved->SetDataTypeToDouble();
  moved->DeepCopy(surface->GetPoints());
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    // Draw for every vertex so the noise of a vertex depends only on the seed.
    const double amount = sigma * std::max(-3.0, std::min(3.0, gauss(random)));
    if (onCap[v] || normals[v].norm() == 0)
    {
      continue;
    }
    Eigen::Vector3d p;
    surface->GetPoint(v, p.data());
    p += amount * normals[v].normalized();
    moved->SetPoint(v, p.data());
  }
  surface->SetPoints(moved);
  vtkNew<vtkPoints> closedPoints;
  closedPoints->SetDataTypeToDouble();
  closedPoints->DeepCopy(moved);
  phantom.ClosedSurface->SetPoints(closedPoints);
  phantom.Name += " (noisy)";
}

vtkSmartPointer<vtkImageData> Voxelize(const Phantom& phantom, double spacing)
{
  if (!(spacing > 0))
  {
    throw InputError("Voxelize: spacing must be positive");
  }
  vtkPolyData* surface = phantom.ClosedSurface;
  if (!surface || surface->GetNumberOfCells() == 0)
  {
    throw InputError("Voxelize: the phantom has no surface");
  }
  double bounds[6];
  surface->GetBounds(bounds);
  int dims[3];
  double origin[3];
  for (int k = 0; k < 3; ++k)
  {
    origin[k] = bounds[2 * k] - 2 * spacing;
    dims[k] = static_cast<int>(std::ceil((bounds[2 * k + 1] - bounds[2 * k]) / spacing)) + 5;
  }
  const double voxels = static_cast<double>(dims[0]) * dims[1] * dims[2];
  if (voxels > 2e9)
  {
    throw InputError("Voxelize: spacing " + std::to_string(spacing) + " gives too many voxels");
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetOrigin(origin);
  image->SetSpacing(spacing, spacing, spacing);
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName("labels");
  labels->SetNumberOfValues(static_cast<vtkIdType>(voxels));
  labels->FillValue(0);

  vtkNew<vtkOBBTree> tree;
  tree->SetDataSet(surface);
  tree->BuildLocator();
  vtkNew<vtkPoints> hits;
  // A tiny irrational offset keeps the rays off mesh edges and vertices, where
  // a crossing would be counted twice or not at all.
  const double jitter = 1e-6 * spacing * std::sqrt(2.0);
  std::vector<double> crossings;
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      const double x = origin[0] + i * spacing + jitter;
      const double y = origin[1] + j * spacing + 0.7 * jitter;
      const double start[3] = {x, y, origin[2] - spacing};
      const double end[3] = {x, y, origin[2] + dims[2] * spacing};
      tree->IntersectWithLine(start, end, hits, nullptr);
      crossings.clear();
      for (vtkIdType h = 0; h < hits->GetNumberOfPoints(); ++h)
      {
        crossings.push_back(hits->GetPoint(h)[2]);
      }
      std::sort(crossings.begin(), crossings.end());
      crossings.erase(std::unique(crossings.begin(), crossings.end(),
                        [spacing](double a, double b) { return std::fabs(a - b) < 1e-9 * spacing; }),
        crossings.end());
      for (size_t c = 0; c + 1 < crossings.size(); c += 2)
      {
        const int k0 = std::max(0, static_cast<int>(std::ceil((crossings[c] - origin[2]) / spacing)));
        const int k1 = std::min(dims[2] - 1, static_cast<int>(std::floor((crossings[c + 1] - origin[2]) / spacing)));
        for (int k = k0; k <= k1; ++k)
        {
          labels->SetValue((static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i, 1);
        }
      }
    }
  }
  image->GetPointData()->SetScalars(labels);
  return image;
}

} // namespace fc
