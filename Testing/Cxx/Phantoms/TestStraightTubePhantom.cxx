// The straight tube: an exact closed cylinder with tagged flat caps.
#include "Errors.h"
#include "SurfaceChecks.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <vtkMassProperties.h>
#include <vtkNew.h>

int main()
{
  const double radius = 1.0, length = 10.0;
  const fc::Phantom phantom = fc::MakeStraightTube(radius, length);
  vtkPolyData* surface = phantom.Capped.Surface;
  const fctest::SurfaceReport report = fctest::CheckSurface(surface);
  std::printf("straight tube: %lld points, %lld triangles, min angle %.1f deg\n",
    static_cast<long long>(surface->GetNumberOfPoints()), static_cast<long long>(surface->GetNumberOfCells()),
    report.MinAngleDegrees);
  FC_CHECK(report.Closed);
  FC_CHECK(report.Consistent);
  FC_CHECK(report.VertexManifold);
  FC_CHECK(report.Components == 1);
  FC_CHECK(report.SignedVolume > 0);
  FC_CHECK(report.MinAngleDegrees > 25);

  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(phantom.ClosedSurface);
  mass->Update();
  const double volume = M_PI * radius * radius * length;
  FC_CHECK_NEAR(mass->GetVolume(), volume, 0.01 * volume);
  FC_CHECK_NEAR(report.SignedVolume, volume, 0.01 * volume);

  FC_CHECK(phantom.Capped.Boundaries.size() == 2);
  FC_CHECK(phantom.Endpoints.size() == 2);
  FC_CHECK(phantom.ClosedSurface->GetCellData()->GetArray("BoundaryId") == nullptr);
  const double capArea = M_PI * radius * radius;
  for (const fc::Boundary& b : phantom.Capped.Boundaries)
  {
    FC_CHECK_NEAR(b.Area, capArea, 0.01 * capArea);
    FC_CHECK_NEAR(fctest::TaggedArea(surface, b.Id), b.Area, 1e-9);
    FC_CHECK_NEAR(b.Radius, radius, 0.01);
    FC_CHECK_NEAR(phantom.DistanceToTrueCenterline(b.Center), 0, 1e-9);
  }
  const fc::Boundary& inlet = phantom.Capped.Boundaries[0];
  const fc::Boundary& outlet = phantom.Capped.Boundaries[1];
  FC_CHECK(inlet.Id == fc::InletId && outlet.Id == fc::FirstOutletId);
  FC_CHECK_NEAR(inlet.Center.z(), 0, 1e-9);
  FC_CHECK_NEAR(outlet.Center.z(), length, 1e-9);
  FC_CHECK_NEAR(inlet.Normal.z(), -1, 1e-12);
  FC_CHECK_NEAR(outlet.Normal.z(), 1, 1e-12);
  FC_CHECK_NEAR(fctest::TaggedArea(surface, fc::WallId), 2 * M_PI * radius * length, 0.01 * 2 * M_PI * radius * length);

  FC_CHECK(phantom.TrueCenterline.size() == 1);
  FC_CHECK_NEAR(phantom.TrueCenterlineLength(), length, 1e-9);
  for (size_t i = 1; i < phantom.TrueCenterline[0].size(); ++i)
  {
    FC_CHECK((phantom.TrueCenterline[0][i] - phantom.TrueCenterline[0][i - 1]).norm() <= 0.01 * radius);
  }
  FC_CHECK_NEAR(phantom.DistanceToTrueCenterline(Eigen::Vector3d(0.5, 0, 3)), 0.5, 1e-9);
  FC_CHECK_NEAR(phantom.TrueRadiusAt(Eigen::Vector3d(0.5, 0, 3)), radius, 1e-12);
  FC_CHECK_THROWS(fc::MakeStraightTube(-1, 10), fc::InputError);
  FC_CHECK_THROWS(fc::MakeStraightTube(1, 10, 3), fc::InputError);
  return EXIT_SUCCESS;
}
