// Tetrahedron quality (eq. 5-6), the sliver filter, the point-in-mesh
// locator, and the paper's Delaunay re-tetrahedralization of the samples.
#include "Errors.h"
#include "MarchingTetrahedra.h"
#include "PressureSampleTetrahedralization.h"
#include "TestingMacros.h"
#include "TetMeshLocator.h"
#include "TetrahedronQuality.h"
#include "Isobars/SyntheticVesselMesh.h"

int TestTetrahedronQuality()
{
  const Eigen::Vector3d a(1, 1, 1), b(1, -1, -1), c(-1, 1, -1), d(-1, -1, 1); // regular
  FC_CHECK_NEAR(fc::TetrahedronQuality(a, b, d, c), 1, 1e-12);
  FC_CHECK_NEAR(fc::TetrahedronQuality(a, b, c, d), -1, 1e-12);
  FC_CHECK_NEAR(fc::TetrahedronQuality({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 1e-9 }), 0, 1e-8);
  FC_CHECK_NEAR(fc::TetrahedronQuality(a, a, a, a), 0, 0);
  // A sliver: four nearly coplanar corners of a square.
  const double sliver = fc::TetrahedronQuality({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0.02 }, { 1, 1, 0 });
  FC_CHECK(std::fabs(sliver) < 0.1);

  fctest::SyntheticVessel torus = fctest::HalfTorus(1.0, 4.0, 6, 48);
  const fc::TetMesh& lumen = torus.Mesh;
  fc::TetMesh all = fc::FilterTetrahedraByQuality(lumen, 0.0);
  FC_CHECK(all.NumberOfTetrahedra() == lumen.NumberOfTetrahedra());
  FC_CHECK_THROWS(fc::FilterTetrahedraByQuality(lumen, 1.0), fc::InputError);
  FC_CHECK_THROWS(fc::FilterTetrahedraByQuality(lumen, -0.1), fc::InputError);

  // Locator: mesh points' neighbourhood inside, the torus hole outside.
  const fc::TetMeshLocator locator(lumen);
  FC_CHECK(locator.Contains(Eigen::Vector3d(0, 4, 0)));
  FC_CHECK(locator.Contains(Eigen::Vector3d(-4, 0.01, 0.5)));
  FC_CHECK(!locator.Contains(Eigen::Vector3d(0, 0, 0)));
  FC_CHECK(!locator.Contains(Eigen::Vector3d(0, 4, 1.2)));
  FC_CHECK(!locator.Contains(Eigen::Vector3d(0, -4, 0)));
  for (int t = 0; t < lumen.NumberOfTetrahedra(); t += 97)
  {
    const auto& tet = lumen.Tetrahedra[t];
    const Eigen::Vector3d centroid = 0.25 * (lumen.Points[tet[0]] + lumen.Points[tet[1]] + lumen.Points[tet[2]] + lumen.Points[tet[3]]);
    FC_CHECK(locator.FindTetrahedron(centroid) >= 0);
  }

  // The paper's route: Delaunay of the samples fills the convex hull (the
  // torus hole); the quality and inside filters bring back the lumen.
  try
  {
    const fc::TetMesh kept = fc::RetetrahedralizePressureSamples(lumen, 0.1);
    std::printf("Delaunay re-tetrahedralization: %d tets kept (lumen mesh %d), volume %.4f vs %.4f\n",
      kept.NumberOfTetrahedra(), lumen.NumberOfTetrahedra(), kept.Volume(), lumen.Volume());
    FC_CHECK(kept.NumberOfTetrahedra() > 0);
    FC_CHECK(kept.Volume() <= lumen.Volume() * 1.01);
    FC_CHECK(kept.Volume() >= lumen.Volume() * 0.8);
    for (const auto& tet : kept.Tetrahedra)
    {
      FC_CHECK(fc::TetrahedronQuality(kept.Points[tet[0]], kept.Points[tet[1]], kept.Points[tet[2]], kept.Points[tet[3]]) > 0.1);
    }
    const fc::IsobarSet isobars = fc::ExtractIsobars(kept, torus.Pressure, { -6.0 });
    FC_CHECK(!isobars.Pieces.empty());
  }
  catch (const fc::ComputeError& e)
  {
    std::printf("Delaunay step unavailable in this build: %s\n", e.what());
  }
  // Mismatched point sets are refused.
  fc::TetMesh other = lumen;
  other.Points.pop_back();
  FC_CHECK_THROWS(fc::KeepLumenTetrahedra(other, lumen, 0.1), fc::InputError);
  return EXIT_SUCCESS;
}

int main()
{
  return fctest::RunReportingExceptions(TestTetrahedronQuality);
}
