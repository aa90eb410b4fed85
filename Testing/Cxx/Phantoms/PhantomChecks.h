#pragma once
// Checks every phantom must pass: a closed, manifold, single-component,
// outward surface whose caps and centerline match the analytic description.
#include "Errors.h"
#include "Phantom.h"
#include "SurfaceChecks.h"
#include "TestingMacros.h"

#include <vtkMassProperties.h>
#include <vtkNew.h>

namespace fctest {

// Returns EXIT_SUCCESS or EXIT_FAILURE (with the reason printed).
inline int CheckPhantom(const fc::Phantom& phantom, double expectedVolume, double volumeTolerance,
  const std::vector<double>& capRadii, double expectedCenterlineLength, double minAngleDegrees = 20)
{
  vtkPolyData* surface = phantom.Capped.Surface;
  const SurfaceReport report = CheckSurface(surface);
  std::printf("%s: %lld points, %lld triangles, min angle %.1f deg, volume %.4f (expected %.4f)\n",
    phantom.Name.c_str(), static_cast<long long>(surface->GetNumberOfPoints()),
    static_cast<long long>(surface->GetNumberOfCells()), report.MinAngleDegrees, report.SignedVolume, expectedVolume);
  FC_CHECK(report.Closed);
  FC_CHECK(report.Consistent);
  FC_CHECK(report.VertexManifold);
  FC_CHECK(report.Components == 1);
  FC_CHECK(report.SignedVolume > 0);
  FC_CHECK(report.MinAngleDegrees >= minAngleDegrees);
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(phantom.ClosedSurface);
  mass->Update();
  FC_CHECK_NEAR(mass->GetVolume(), expectedVolume, volumeTolerance * expectedVolume);
  FC_CHECK_NEAR(report.SignedVolume, expectedVolume, volumeTolerance * expectedVolume);
  FC_CHECK(phantom.ClosedSurface->GetCellData()->GetArray("BoundaryId") == nullptr);
  FC_CHECK(phantom.ClosedSurface->GetNumberOfCells() == surface->GetNumberOfCells());

  FC_CHECK(phantom.Capped.Boundaries.size() == capRadii.size());
  FC_CHECK(phantom.Endpoints.size() == capRadii.size());
  for (size_t k = 0; k < capRadii.size(); ++k)
  {
    const fc::Boundary& b = phantom.Capped.Boundaries[k];
    const double area = M_PI * capRadii[k] * capRadii[k];
    FC_CHECK(b.Id == static_cast<int>(fc::InletId + k));
    FC_CHECK_NEAR(b.Area, area, 0.03 * area);
    FC_CHECK_NEAR(TaggedArea(surface, b.Id), b.Area, 1e-9 * area);
    FC_CHECK_NEAR(b.Normal.norm(), 1, 1e-9);
    FC_CHECK_NEAR(phantom.DistanceToTrueCenterline(b.Center), 0, 0.01 * capRadii[k]);
    FC_CHECK_NEAR(phantom.DistanceToTrueCenterline(phantom.Endpoints[k]), 0, 1e-6 * capRadii[k]);
    FC_CHECK_NEAR((b.Center - phantom.Endpoints[k]).norm(), 0, 0.01 * capRadii[k]);
    FC_CHECK_NEAR(phantom.TrueRadiusAt(b.Center), capRadii[k], 1e-6 * capRadii[k]);
    // The outward normal points away from the lumen: a step inward stays
    // close to the centerline, a step outward leaves the vessel end.
    const Eigen::Vector3d inside = b.Center - 0.1 * capRadii[k] * b.Normal;
    const Eigen::Vector3d outside = b.Center + 0.1 * capRadii[k] * b.Normal;
    FC_CHECK(phantom.DistanceToTrueCenterline(inside) < 0.01 * capRadii[k]);
    FC_CHECK(phantom.DistanceToTrueCenterline(outside) > 0.09 * capRadii[k]);
  }
  FC_CHECK_NEAR(phantom.TrueCenterlineLength(), expectedCenterlineLength, 1e-3 * expectedCenterlineLength);
  for (const auto& line : phantom.TrueCenterline)
  {
    for (size_t i = 1; i < line.size(); ++i)
    {
      FC_CHECK((line[i] - line[i - 1]).norm() <= 0.01 * phantom.NominalRadius + 1e-12);
    }
  }
  return EXIT_SUCCESS;
}

} // namespace fctest
