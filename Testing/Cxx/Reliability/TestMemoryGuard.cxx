// MemoryGuard: the tetrahedron estimate follows the real mesh, a run over the
// limit is refused with advice, and sizes parse as documented.
#include "BoundaryCutter.h"
#include "BranchingPhantoms.h"
#include "Errors.h"
#include "LumenMesher.h"
#include "MemoryGuard.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <cstdio>
#include <string>

namespace {

int CheckEstimate(const fc::CappedSurface& capped, double cellsAcross, const char* what)
{
  fc::MeshParameters parameters;
  parameters.CellsAcrossDiameter = cellsAcross;
  parameters.CheckSelfIntersections = false;
  const fc::MemoryEstimate estimate = fc::MemoryGuard::Estimate(capped, parameters);
  const fc::TetMesh mesh = fc::MeshLumen(capped, parameters);
  const double ratio = estimate.Tetrahedra / mesh.NumberOfTetrahedra();
  std::printf("%s, %g cells across: estimated %.0f tetrahedra, meshed %d (ratio %.2f), lumen %.1f mm^3\n", what,
    cellsAcross, estimate.Tetrahedra, mesh.NumberOfTetrahedra(), ratio, estimate.LumenVolume);
  // An estimate for refusing runs: within a factor of two either way.
  FC_CHECK(ratio > 0.5 && ratio < 2.0);
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  using fc::MemoryGuard;
  const fc::Phantom tube = fc::MakeStraightTube(2.0, 20.0);
  FC_CHECK(CheckEstimate(tube.Capped, 10, "straight tube") == EXIT_SUCCESS);
  const fc::Phantom y = fc::MakeYBifurcation(2.0, 1.6, M_PI / 3, 12.0, 12.0);
  FC_CHECK(CheckEstimate(y.Capped, 10, "Y bifurcation") == EXIT_SUCCESS);

  // The lumen volume is the cylinder's.
  fc::MeshParameters base;
  base.CellsAcrossDiameter = 10;
  const fc::MemoryEstimate estimate = MemoryGuard::Estimate(tube.Capped, base);
  FC_CHECK_NEAR(estimate.LumenVolume, M_PI * 4 * 20, 0.02 * M_PI * 4 * 20);
  // Twice the cells across: about eight times the tetrahedra.
  fc::MeshParameters fine;
  fine.CellsAcrossDiameter = 20;
  FC_CHECK_NEAR(MemoryGuard::Estimate(tube.Capped, fine).Tetrahedra / estimate.Tetrahedra, 8.0, 0.5);

  // Over the limit: refused, saying what to change; under it: accepted.
  MemoryGuard::CheckOrThrow(tube.Capped, base, estimate.Bytes * 1.01);
  bool refused = false;
  try
  {
    MemoryGuard::CheckOrThrow(tube.Capped, fine, estimate.Bytes * 1.01);
  }
  catch (const fc::InputError& error)
  {
    refused = true;
    const std::string message = error.what();
    std::printf("refused: %s\n", message.c_str());
    FC_CHECK(message.find("--cells-across") != std::string::npos);
    FC_CHECK(message.find("--max-memory") != std::string::npos);
    // With the budget of 10 cells across, the advice is 9.9-10, not 20.
    FC_CHECK(message.find("now 20; 9.") != std::string::npos || message.find("now 20; 10 ") != std::string::npos);
  }
  FC_CHECK(refused);
  FC_CHECK_THROWS(MemoryGuard::CheckOrThrow(tube.Capped, fc::MeshParameters(), 1000.0), fc::InputError);

  // A stray point far away makes the estimate enormous, never a crash or NaN pass.
  {
    fc::CappedSurface stray = tube.Capped;
    stray.Surface = vtkSmartPointer<vtkPolyData>::New();
    stray.Surface->DeepCopy(tube.Capped.Surface);
    stray.Surface->GetPoints()->SetPoint(5, 1e30, 0, 0);
    FC_CHECK_THROWS(MemoryGuard::CheckOrThrow(stray, fc::MeshParameters(), 1e12), fc::InputError);
  }

  // Limits.
  FC_CHECK(MemoryGuard::DefaultLimitBytes() > 64.0 * 1024 * 1024);
  FC_CHECK_NEAR(MemoryGuard::LimitBytes(), MemoryGuard::DefaultLimitBytes(), 1);
  MemoryGuard::SetLimitBytes(1e9);
  FC_CHECK_NEAR(MemoryGuard::LimitBytes(), 1e9, 1e-3);
  MemoryGuard::SetLimitBytes(0);
  FC_CHECK_NEAR(MemoryGuard::LimitBytes(), MemoryGuard::DefaultLimitBytes(), 1);

  // Sizes.
  FC_CHECK_NEAR(MemoryGuard::ParseSize("--max-memory", "8G"), 8.0 * 1024 * 1024 * 1024, 1);
  FC_CHECK_NEAR(MemoryGuard::ParseSize("--max-memory", "512M"), 512.0 * 1024 * 1024, 1);
  FC_CHECK_NEAR(MemoryGuard::ParseSize("--max-memory", "1.5GiB"), 1.5 * 1024 * 1024 * 1024, 1);
  FC_CHECK_NEAR(MemoryGuard::ParseSize("--max-memory", "2000000"), 2e6, 1e-6);
  for (const char* bad : { "", "G", "-1G", "0", "8X", "nan", "inf", "1e400" })
  {
    FC_CHECK_THROWS(MemoryGuard::ParseSize("--max-memory", bad), fc::InputError);
  }
  FC_CHECK(MemoryGuard::FormatSize(1.5 * 1024 * 1024 * 1024) == "1.5 GiB");

  // The aorta, when present: the figure the constants were fitted to.
  const std::string aorta = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  if (fctest::FileExists(aorta))
  {
    const fc::CappedSurface capped = fc::CutAndCapBoundaries(fc::ReadSurface(aorta),
      { { 221.48, 181.08, 22.50 }, { 235.55, 98.44, 30.27 }, { 209.18, 100.82, 33.00 } });
    const fc::MemoryEstimate a = MemoryGuard::Estimate(capped, fc::MeshParameters());
    // Meshed at the default 8 cells across: 96,751 tetrahedra.
    std::printf("aorta, %g cells across: estimated %.0f tetrahedra (meshed: 96.8k), %s\n",
      fc::MeshParameters().CellsAcrossDiameter, a.Tetrahedra, MemoryGuard::FormatSize(a.Bytes).c_str());
    FC_CHECK(a.Tetrahedra > 96751 / 2.0 && a.Tetrahedra < 96751 * 2.0);
  }
  return EXIT_SUCCESS;
}
