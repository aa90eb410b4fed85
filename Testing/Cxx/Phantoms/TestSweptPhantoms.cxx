// Torus, helix and stenosis tubes: exact sweeps with known volume and centerline.
#include "PhantomChecks.h"
#include "TubePhantoms.h"

#include <vtkDataArray.h>

namespace {
// Wall vertices lie at the analytic radius from the centerline.
int CheckWallRadius(const fc::Phantom& phantom, double tolerance)
{
  vtkPolyData* surface = phantom.Capped.Surface;
  vtkDataArray* tags = surface->GetCellData()->GetArray("BoundaryId");
  double worst = 0;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); c += 7)
  {
    if (tags->GetTuple1(c) != fc::WallId)
    {
      continue;
    }
    Eigen::Vector3d p;
    surface->GetPoint(surface->GetCell(c)->GetPointId(0), p.data());
    worst = std::max(worst, std::fabs(phantom.DistanceToTrueCenterline(p) - phantom.TrueRadiusAt(p)));
  }
  std::printf("%s: wall vertices within %.2e of the analytic radius\n", phantom.Name.c_str(), worst);
  FC_CHECK(worst <= tolerance);
  return EXIT_SUCCESS;
}
} // namespace

int main()
{
  {
    const double r = 1.0, bend = 4.0;
    const fc::Phantom torus = fc::MakeTorusTube(r, bend);
    const double length = M_PI * bend;
    if (fctest::CheckPhantom(torus, M_PI * r * r * length, 0.01, {r, r}, length) != EXIT_SUCCESS ||
      CheckWallRadius(torus, 0.01 * r) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
    FC_CHECK_NEAR(torus.Capped.Boundaries[1].Center.x(), 2 * bend, 1e-9);
    FC_CHECK_NEAR(torus.Capped.Boundaries[1].Normal.z(), -1, 1e-9);
    FC_CHECK_THROWS(fc::MakeTorusTube(1.0, 0.5), fc::InputError);
  }
  {
    const double r = 0.8, helixRadius = 3.0, pitch = 4.0, turns = 1.5;
    const fc::Phantom helix = fc::MakeHelixTube(r, helixRadius, pitch, turns);
    const double length = 2 * M_PI * turns * std::sqrt(helixRadius * helixRadius + std::pow(pitch / (2 * M_PI), 2));
    if (fctest::CheckPhantom(helix, M_PI * r * r * length, 0.01, {r, r}, length) != EXIT_SUCCESS ||
      CheckWallRadius(helix, 0.01 * r) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
    FC_CHECK_THROWS(fc::MakeHelixTube(1.0, 3.0, 1.0, 2.0), fc::InputError);
  }
  {
    const double r = 1.0, length = 12.0, severity = 0.7, stenosisLength = 4.0;
    const fc::Phantom stenosis = fc::MakeStenosisTube(r, length, severity, stenosisLength);
    // Volume by Simpson's rule on the analytic radius.
    const int n = 2000;
    double volume = 0;
    for (int i = 0; i <= n; ++i)
    {
      const double z = length * i / n;
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      volume += w * M_PI * std::pow(fc::StenosisRadius(r, length, severity, stenosisLength, z), 2);
    }
    volume *= length / n / 3;
    if (fctest::CheckPhantom(stenosis, volume, 0.01, {r, r}, length) != EXIT_SUCCESS ||
      CheckWallRadius(stenosis, 0.03 * r) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
    FC_CHECK_NEAR(stenosis.TrueRadiusAt(Eigen::Vector3d(0, 0, 0.5 * length)), r * (1 - severity), 1e-6);
    FC_CHECK_THROWS(fc::MakeStenosisTube(1.0, 10.0, 1.2), fc::InputError);
  }
  return EXIT_SUCCESS;
}
