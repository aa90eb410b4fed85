// Cross-section test of isobar pieces: on a straight tube with p = -z plus a
// pressure bump on the wall (what the stagnation point at a flow divider
// looks like), the caps around the bump separate no inlet from an outlet and
// are flagged; the cross-sections are not, except those cut by a cap.
#include "IsobarLevels.h"
#include "MarchingTetrahedra.h"
#include "SyntheticVesselMesh.h"
#include "TestingMacros.h"

#include <cmath>

int TestIsobarTopology()
{
  fctest::SyntheticVessel tube = fctest::StraightTube(2.0, 40.0, 8, 80);
  const Eigen::Vector3d bump(2.0, 0.0, 20.0);
  for (size_t i = 0; i < tube.Pressure.size(); ++i)
  {
    tube.Pressure[i] += 3.0 * std::exp(-(tube.Mesh.Points[i] - bump).squaredNorm());
  }
  const auto range = std::minmax_element(tube.Pressure.begin(), tube.Pressure.end());
  const fc::IsobarSet isobars = fc::ExtractIsobars(tube.Mesh, tube.Pressure, fc::UniformPressureLevels(*range.first, *range.second, 40));
  int bumpCaps = 0, sections = 0, flaggedSections = 0;
  for (const fc::IsobarPiece& piece : isobars.Pieces)
  {
    const bool nearBump = (piece.AreaCentroid - bump).norm() < 1.5 && piece.EquivalentRadius < 1.0;
    if (nearBump)
    {
      ++bumpCaps;
      FC_CHECK(!piece.CrossSection);
    }
    else if (piece.EquivalentRadius > 1.5)
    {
      ++sections;
      const double z = piece.AreaCentroid.z();
      if (!piece.CrossSection)
      {
        ++flaggedSections;
        // only next to a cap (one slice is 0.5 long)
        FC_CHECK(z < 1.0 || z > 39.0);
      }
    }
  }
  std::printf("%zu pieces: %d caps around the bump (all flagged), %d cross-sections (%d cut by a cap)\n",
    isobars.Pieces.size(), bumpCaps, sections, flaggedSections);
  FC_CHECK(bumpCaps >= 1);
  FC_CHECK(sections >= 30);
  return EXIT_SUCCESS;
}

int main()
{
  return fctest::RunReportingExceptions(TestIsobarTopology);
}
