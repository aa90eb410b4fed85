// Surface noise is deterministic and keeps caps flat; voxelization fills the lumen.
#include "PhantomChecks.h"
#include "PhantomModifiers.h"
#include "TubePhantoms.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

int main()
{
  const double radius = 1.0, length = 6.0, sigma = 0.02;
  const fc::Phantom clean = fc::MakeStraightTube(radius, length);
  fc::Phantom a = fc::MakeStraightTube(radius, length);
  fc::Phantom b = fc::MakeStraightTube(radius, length);
  fc::Phantom c = fc::MakeStraightTube(radius, length);
  fc::AddSurfaceNoise(a, sigma, 11);
  fc::AddSurfaceNoise(b, sigma, 11);
  fc::AddSurfaceNoise(c, sigma, 12);
  double sameSeed = 0, otherSeed = 0, rms = 0;
  int moved = 0;
  for (vtkIdType v = 0; v < clean.Capped.Surface->GetNumberOfPoints(); ++v)
  {
    Eigen::Vector3d p0, pa, pb, pc, pClosed;
    clean.Capped.Surface->GetPoint(v, p0.data());
    a.Capped.Surface->GetPoint(v, pa.data());
    b.Capped.Surface->GetPoint(v, pb.data());
    c.Capped.Surface->GetPoint(v, pc.data());
    a.ClosedSurface->GetPoint(v, pClosed.data());
    FC_CHECK((pa - pClosed).norm() == 0);
    sameSeed = std::max(sameSeed, (pa - pb).norm());
    otherSeed = std::max(otherSeed, (pa - pc).norm());
    if ((pa - p0).norm() > 0)
    {
      rms += (pa - p0).squaredNorm();
      ++moved;
    }
  }
  rms = std::sqrt(rms / moved);
  std::printf("noise: %d wall vertices moved, rms %.4f (sigma %.4f)\n", moved, rms, sigma);
  FC_CHECK(sameSeed == 0);
  FC_CHECK(otherSeed > 0);
  FC_CHECK_NEAR(rms, sigma, 0.2 * sigma);
  const double volume = fctest::CheckSurface(clean.Capped.Surface).SignedVolume;
  if (fctest::CheckPhantom(a, volume, 0.01, {radius, radius}, length) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  for (size_t k = 0; k < 2; ++k)
  {
    FC_CHECK_NEAR(fctest::TaggedArea(a.Capped.Surface, a.Capped.Boundaries[k].Id), clean.Capped.Boundaries[k].Area, 1e-12);
  }

  const double spacing = 0.1;
  vtkSmartPointer<vtkImageData> labels = fc::Voxelize(clean, spacing);
  vtkDataArray* values = labels->GetPointData()->GetScalars();
  FC_CHECK(values->GetDataType() == VTK_UNSIGNED_CHAR);
  double inside = 0;
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    inside += values->GetTuple1(i);
  }
  const double labelVolume = inside * spacing * spacing * spacing;
  std::printf("voxelized volume %.3f, surface volume %.3f\n", labelVolume, volume);
  FC_CHECK_NEAR(labelVolume, volume, 0.03 * volume);
  // The voxel at the tube centre is inside, one beyond the wall is outside.
  int ijk[3];
  double pcoords[3];
  double centre[3] = {0, 0, 3}, outside[3] = {1.3, 0, 3};
  labels->ComputeStructuredCoordinates(centre, ijk, pcoords);
  FC_CHECK(labels->GetScalarComponentAsDouble(ijk[0], ijk[1], ijk[2], 0) == 1);
  labels->ComputeStructuredCoordinates(outside, ijk, pcoords);
  FC_CHECK(labels->GetScalarComponentAsDouble(ijk[0], ijk[1], ijk[2], 0) == 0);
  FC_CHECK_THROWS(fc::Voxelize(clean, 0), fc::InputError);
  return EXIT_SUCCESS;
}
