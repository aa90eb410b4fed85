#include "MarchingCubesPhantoms.h"

#include "Errors.h"

#include <Eigen/Geometry>

#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace fc {

namespace {

// A piece of the lumen: a capsule-like segment whose radius runs linearly.
struct TaperedSegment {
  Eigen::Vector3d A, B;
  double RadiusA = 1, RadiusB = 1;
};

// The crop at one vessel end: the half-space beyond the plane is removed
// within Reach of the end point (a local cut, so no other vessel is touched).
struct EndCrop {
  Eigen::Vector3d Point, Normal;
  double Reach = 0;
};

// Sum of random plane waves with unit variance: a rough wall, bumps a third
// to half a radius wide (not a bent vessel: the lumen's centre stays near the
// analytic axis; not finer, or bumps come loose as specks on the grid).
class SmoothNoise {
public:
  SmoothNoise(double radius, unsigned int seed)
  {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::normal_distribution<double> gaussian(0.0, 1.0);
    for (int k = 0; k < 48; ++k)
    {
      Eigen::Vector3d direction(gaussian(random), gaussian(random), gaussian(random));
      direction.normalize();
      const double wavelength = radius * (0.35 + 0.25 * uniform(random));
      this->Waves.push_back(direction * (2 * M_PI / wavelength));
      this->Phases.push_back(2 * M_PI * uniform(random));
    }
  }
  double operator()(const Eigen::Vector3d& p) const
  {
    double sum = 0;
    for (size_t k = 0; k < this->Waves.size(); ++k)
    {
      sum += std::cos(this->Waves[k].dot(p) + this->Phases[k]);
    }
    return sum * std::sqrt(2.0 / this->Waves.size());
  }

private:
  std::vector<Eigen::Vector3d> Waves;
  std::vector<double> Phases;
};

// Negative inside the lumen.
double LumenField(const Eigen::Vector3d& p, const std::vector<TaperedSegment>& segments)
{
  double f = std::numeric_limits<double>::infinity();
  for (const TaperedSegment& s : segments)
  {
    const Eigen::Vector3d ab = s.B - s.A;
    const double t = std::clamp((p - s.A).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    f = std::min(f, (p - s.A - t * ab).norm() - (s.RadiusA + t * (s.RadiusB - s.RadiusA)));
  }
  return f;
}

// The grid axis closest to direction, signed along it.
Eigen::Vector3d NearestGridAxis(const Eigen::Vector3d& direction)
{
  int axis = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::fabs(direction[k]) > std::fabs(direction[axis]))
    {
      axis = k;
    }
  }
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  normal[axis] = direction[axis] > 0 ? 1 : -1;
  return normal;
}

} // namespace

Eigen::Matrix3d RotationDegrees(double degrees, const Eigen::Vector3d& axis)
{
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

MarchingCubesPhantom MakeMarchingCubesPhantom(const Phantom& source, const MarchingCubesOptions& options)
{
  if (!(options.Spacing > 0))
  {
    throw InputError("marching-cubes phantom: the grid spacing must be positive");
  }
  if (source.TrueCenterline.empty() || source.Endpoints.size() < 2)
  {
    throw InputError("marching-cubes phantom: the source phantom has no centerline or fewer than two ends");
  }
  const Eigen::Matrix3d& R = options.Rotation;
  MarchingCubesPhantom result;
  Phantom& vessel = result.Vessel;
  vessel.Name = source.Name + " (marching cubes)";
  vessel.NominalRadius = source.NominalRadius;
  vessel.TrueRadius = source.TrueRadius;
  for (const auto& line : source.TrueCenterline)
  {
    std::vector<Eigen::Vector3d> rotated;
    for (const Eigen::Vector3d& p : line)
    {
      rotated.push_back(R * p);
    }
    vessel.TrueCenterline.push_back(rotated);
  }
  for (const Eigen::Vector3d& p : source.Endpoints)
  {
    vessel.Endpoints.push_back(R * p);
  }

  // The lumen from the centerline, sampled every 0.2 R (the chord error on the
  // tightest phantom bend stays far below a voxel).
  std::vector<TaperedSegment> segments;
  double largest = 0;
  for (size_t b = 0; b < vessel.TrueCenterline.size(); ++b)
  {
    const auto& line = vessel.TrueCenterline[b];
    const auto& radius = vessel.TrueRadius[b];
    size_t i = 0;
    while (i + 1 < line.size())
    {
      size_t j = i + 1;
      while (j + 1 < line.size() && (line[j] - line[i]).norm() < 0.2 * std::min(radius[i], radius[j]))
      {
        ++j;
      }
      segments.push_back({ line[i], line[j], radius[i], radius[j] });
      largest = std::max({ largest, radius[i], radius[j] });
      i = j;
    }
  }
  // Each end: the vessel runs on past it, and a grid-aligned plane through
  // the end point cuts it there.
  std::vector<EndCrop> crops;
  for (const Eigen::Vector3d& end : vessel.Endpoints)
  {
    Eigen::Vector3d outward = Eigen::Vector3d::Zero();
    double endRadius = vessel.NominalRadius;
    for (size_t b = 0; b < vessel.TrueCenterline.size(); ++b)
    {
      const auto& line = vessel.TrueCenterline[b];
      const size_t step = std::min<size_t>(10, line.size() - 1);
      if ((line.front() - end).norm() < 1e-6 * vessel.NominalRadius)
      {
        outward = (line.front() - line[step]).normalized();
        endRadius = vessel.TrueRadius[b].front();
      }
      else if ((line.back() - end).norm() < 1e-6 * vessel.NominalRadius)
      {
        outward = (line.back() - line[line.size() - 1 - step]).normalized();
        endRadius = vessel.TrueRadius[b].back();
      }
    }
    if (!(outward.norm() > 0))
    {
      throw InputError("marching-cubes phantom: an end point of the source is not the end of a centerline");
    }
    segments.push_back({ end, end + 3 * endRadius * outward, endRadius, endRadius });
    const Eigen::Vector3d normal = NearestGridAxis(outward);
    crops.push_back({ end, normal, 5 * endRadius });
    result.EndNormals.push_back(normal);
    result.EndTangents.push_back(outward);
  }

  // The grid covers the vessel up to its end planes, offset from round
  // coordinates so that no sample falls exactly on the surface.
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = -low;
  for (const auto& line : vessel.TrueCenterline)
  {
    for (const Eigen::Vector3d& p : line)
    {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
  }
  const double h = options.Spacing;
  const double margin = 2 * largest * (1 + 3 * options.NoiseSigma / std::max(largest, 1e-300)) + 2 * h;
  low -= Eigen::Vector3d::Constant(margin + 0.37 * h);
  high += Eigen::Vector3d::Constant(margin);
  int dimensions[3];
  for (int k = 0; k < 3; ++k)
  {
    dimensions[k] = static_cast<int>(std::ceil((high[k] - low[k]) / h)) + 1;
  }
  if (static_cast<double>(dimensions[0]) * dimensions[1] * dimensions[2] > 6e7)
  {
    throw InputError("marching-cubes phantom: the grid would have more than 60 million samples; use a larger spacing");
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(dimensions);
  image->SetSpacing(h, h, h);
  image->SetOrigin(low.x(), low.y(), low.z());
  vtkNew<vtkDoubleArray> field;
  field->SetName("lumen");
  field->SetNumberOfTuples(static_cast<vtkIdType>(dimensions[0]) * dimensions[1] * dimensions[2]);
  const SmoothNoise noise(vessel.NominalRadius, options.Seed);
  vtkIdType id = 0;
  for (int z = 0; z < dimensions[2]; ++z)
  {
    for (int y = 0; y < dimensions[1]; ++y)
    {
      for (int x = 0; x < dimensions[0]; ++x, ++id)
      {
        const Eigen::Vector3d p = low + h * Eigen::Vector3d(x, y, z);
        double f = LumenField(p, segments);
        if (options.NoiseSigma > 0 && f < 4 * h + 4 * options.NoiseSigma)
        {
          f -= options.NoiseSigma * noise(p);
        }
        for (const EndCrop& crop : crops)
        {
          if ((p - crop.Point).norm() < crop.Reach)
          {
            f = std::max(f, (p - crop.Point).dot(crop.Normal));
          }
        }
        field->SetValue(id, f);
      }
    }
  }
  image->GetPointData()->SetScalars(field);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vessel.ClosedSurface = vtkSmartPointer<vtkPolyData>::New();
  vessel.ClosedSurface->ShallowCopy(contour->GetOutput());
  return result;
}

} // namespace fc
