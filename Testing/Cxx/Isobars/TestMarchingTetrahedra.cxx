// Marching tetrahedra: single-tetrahedron cases, levels exactly at sample
// values, planar cross-sections of a tube, pieces, closed bubbles, VTK output.
#include "IsobarLevels.h"
#include "IsobarPolyData.h"
#include "MarchingTetrahedra.h"
#include "TestingMacros.h"

#include <algorithm>
#include "Errors.h"
#include "Isobars/SyntheticVesselMesh.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>

#include <map>

namespace {

fc::TetMesh UnitTetrahedron()
{
  fc::TetMesh mesh;
  mesh.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  mesh.Tetrahedra = { { 0, 1, 2, 3 } };
  return mesh;
}

// Every isobar edge is used by one or two triangles of its piece.
bool IsManifold(const fc::IsobarSet& isobars)
{
  std::map<std::pair<int, int>, int> use;
  for (const auto& t : isobars.Triangles)
    for (int k = 0; k < 3; ++k)
      ++use[{ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) }];
  for (const auto& entry : use)
    if (entry.second > 2) return false;
  return true;
}

} // namespace

int TestMarchingTetrahedra(int, char*[])
{
  // Eq. 7.
  const std::vector<double> levels = fc::UniformPressureLevels(0, 10, 4);
  FC_CHECK(levels.size() == 4);
  FC_CHECK_NEAR(levels[0], 2, 1e-12);
  FC_CHECK_NEAR(levels[3], 8, 1e-12);
  FC_CHECK_THROWS(fc::UniformPressureLevels(0, 10, 1), fc::InputError);
  FC_CHECK_THROWS(fc::UniformPressureLevels(3, 3, 5), fc::InputError);

  // One corner above: one triangle; two above: a quad (two triangles).
  fc::TetMesh tet = UnitTetrahedron();
  {
    const fc::IsobarSet one = fc::ExtractIsobars(tet, { 1, 0, 0, 0 }, { 0.5 });
    FC_CHECK(one.Triangles.size() == 1 && one.Pieces.size() == 1);
    FC_CHECK_NEAR(one.Pieces[0].Area, std::sqrt(3.0) / 8, 1e-12);
    // downstream = towards the low-pressure corners, away from corner 0
    FC_CHECK(one.Pieces[0].Normal.dot(Eigen::Vector3d(1, 1, 1)) > 0);
    const fc::IsobarSet two = fc::ExtractIsobars(tet, { 1, 1, 0, 0 }, { 0.5 });
    FC_CHECK(two.Triangles.size() == 2 && two.Pieces.size() == 1);
    FC_CHECK(!two.Pieces[0].Closed);
    // Outside the range: nothing.
    FC_CHECK(fc::ExtractIsobars(tet, { 1, 1, 0, 0 }, { 2.0 }).Triangles.empty());
    // A level equal to a corner's pressure counts that corner as above.
    const fc::IsobarSet equal = fc::ExtractIsobars(tet, { 1, 0.5, 0, 0 }, { 0.5 });
    FC_CHECK(equal.Triangles.size() == 2);
  }
  FC_CHECK_THROWS(fc::ExtractIsobars(tet, { 1, 0, 0 }, { 0.5 }), fc::InputError);
  FC_CHECK_THROWS(fc::ExtractIsobars(tet, { 1, 0, 0, 0 }, { 0.6, 0.5 }), fc::InputError);
  FC_CHECK_THROWS(fc::ExtractIsobars(tet, { 1, std::nan(""), 0, 0 }, { 0.5 }), fc::InputError);

  // Straight tube, p = -z: each level is one planar disk at z = -level.
  const double radius = 2, length = 20;
  fctest::SyntheticVessel tube = fctest::StraightTube(radius, length, 8, 40);
  const std::vector<double> tubeLevels = fc::UniformPressureLevels(-length, 0, 19);
  // p = -z in a tube of constant section: levels even in volume are even in
  // pressure too (within the mesh's layer spacing, 0.5).
  const std::vector<double> byVolume = fc::EqualVolumePressureLevels(tube.Mesh, tube.Pressure, -length, 0, 19);
  FC_CHECK(byVolume.size() == tubeLevels.size());
  for (size_t m = 0; m < byVolume.size(); ++m)
  {
    FC_CHECK_NEAR(byVolume[m], tubeLevels[m], 0.5);
  }
  // Half the pressure drop in the first quarter of the length: half the
  // levels even in pressure fall there, a quarter of those even in volume.
  std::vector<double> bent = tube.Pressure;
  for (double& p : bent)
  {
    p = p > -5 ? 2 * p : -10 + (p + 5) * 10.0 / 15.0;
  }
  const std::vector<double> bentLevels = fc::EqualVolumePressureLevels(tube.Mesh, bent, -length, 0, 19);
  const long firstQuarter = std::count_if(bentLevels.begin(), bentLevels.end(), [](double p) { return p > -10; });
  std::printf("levels even in volume: %zu, %ld of them in the first quarter\n", bentLevels.size(), firstQuarter);
  FC_CHECK(firstQuarter >= 4 && firstQuarter <= 6);
  const fc::IsobarSet isobars = fc::ExtractIsobars(tube.Mesh, tube.Pressure, tubeLevels);
  FC_CHECK(isobars.Pieces.size() == tubeLevels.size());
  FC_CHECK(IsManifold(isobars));
  // Area of the mapped-square polygon inscribed in the circle.
  const double polygonArea = fc::ExtractIsobars(tube.Mesh, tube.Pressure, { -10.25 }).Pieces[0].Area;
  for (const fc::IsobarPiece& piece : isobars.Pieces)
  {
    FC_CHECK(!piece.Closed);
    FC_CHECK_NEAR(piece.AreaCentroid.z(), -piece.Pressure, 1e-9);
    FC_CHECK_NEAR(piece.AreaCentroid.head<2>().norm(), 0, 1e-9);
    FC_CHECK_NEAR(piece.Area, polygonArea, 1e-9);
    FC_CHECK_NEAR(piece.Normal.z(), 1, 1e-9);
    FC_CHECK_NEAR(piece.EquivalentRadius, std::sqrt(piece.Area / M_PI), 1e-12);
    FC_CHECK(piece.NumberOfTriangles > 0);
  }
  FC_CHECK(polygonArea < M_PI * radius * radius && polygonArea > 0.95 * M_PI * radius * radius);

  // Next to a rough wall the isobars fold axially over each bump. Folds on
  // one side only (x > 0, as a wall bump gives them) add area there and pull
  // the area centroid toward it; projected across the piece's normal they
  // cancel, and the projected centroid stays on the axis.
  {
    fctest::SyntheticVessel rough = fctest::StraightTube(radius, length, 16, 40);
    for (int i = 0; i < rough.Mesh.NumberOfPoints(); ++i)
    {
      const Eigen::Vector3d& q = rough.Mesh.Points[i];
      const double r = q.head<2>().norm(), theta = std::atan2(q.y(), q.x());
      const double nearWall = std::max(0.0, (r - 0.5 * radius) / (0.5 * radius));
      const double fold = q.x() > 0 ? 1.0 * nearWall * nearWall * std::cos(6 * theta) : 0.0;
      rough.Pressure[i] = -(q.z() - fold);
    }
    const fc::IsobarSet folded = fc::ExtractIsobars(rough.Mesh, rough.Pressure, { -12.5, -10.25, -8.0 });
    FC_CHECK(folded.Pieces.size() == 3);
    for (const fc::IsobarPiece& piece : folded.Pieces)
    {
      const double projectedOff = piece.ProjectedCentroid.head<2>().norm() / radius;
      const double areaOff = piece.AreaCentroid.head<2>().norm() / radius;
      std::printf("folded isobar at %.2f: flatness %.3f, off the axis: projected centroid %.4f R, area centroid %.4f R\n",
        piece.Pressure, piece.Flatness, projectedOff, areaOff);
      FC_CHECK(piece.Flatness < 0.95);
      FC_CHECK(projectedOff < 0.01);
      FC_CHECK(areaOff > 0.03);
      FC_CHECK(&folded.Center(static_cast<int>(&piece - folded.Pieces.data()), fc::IsobarCenter::ProjectedCentroid) ==
        &piece.ProjectedCentroid);
    }
  }

  // Levels exactly on the slice pressures (every point of a slice on the level).
  std::vector<double> onSlices;
  for (int k = 1; k < 40; k += 3) onSlices.push_back(-length * (40 - k) / 40.0);
  const fc::IsobarSet exact = fc::ExtractIsobars(tube.Mesh, tube.Pressure, onSlices);
  FC_CHECK(exact.Pieces.size() == onSlices.size());
  FC_CHECK(IsManifold(exact));
  for (const fc::IsobarPiece& piece : exact.Pieces)
  {
    FC_CHECK_NEAR(piece.Area, polygonArea, 1e-9);
  }

  // A pressure bump inside the tube makes a closed bubble next to the cross-section.
  fctest::SyntheticVessel bumped = tube;
  int center = -1;
  for (int i = 0; i < bumped.Mesh.NumberOfPoints(); ++i)
    if ((bumped.Mesh.Points[i] - Eigen::Vector3d(0, 0, 5)).norm() < 1e-9) center = i;
  FC_CHECK(center >= 0);
  bumped.Pressure[center] = 0;
  const fc::IsobarSet bubble = fc::ExtractIsobars(bumped.Mesh, bumped.Pressure, { -4.0 });
  int closed = 0;
  for (const fc::IsobarPiece& piece : bubble.Pieces) closed += piece.Closed;
  FC_CHECK(bubble.Pieces.size() == 2 && closed == 1);
  // The mesh faces found for it serve another extraction on the same mesh:
  // the same pieces, and the faces are not found again.
  FC_CHECK(bubble.MeshFaces && !bubble.MeshFaces->Boundary.empty());
  const fc::IsobarSet again = fc::ExtractIsobars(bumped.Mesh, bumped.Pressure, { -4.0 }, fc::Progress(), bubble.MeshFaces);
  FC_CHECK(again.MeshFaces == bubble.MeshFaces && again.Pieces.size() == 2);
  for (size_t k = 0; k < again.Pieces.size(); ++k)
  {
    FC_CHECK(again.Pieces[k].Closed == bubble.Pieces[k].Closed && again.Pieces[k].Area == bubble.Pieces[k].Area);
  }

  // VTK output.
  vtkSmartPointer<vtkPolyData> polyData = fc::IsobarsToPolyData(isobars);
  FC_CHECK(polyData->GetNumberOfCells() == static_cast<vtkIdType>(isobars.Triangles.size()));
  FC_CHECK(polyData->GetCellData()->GetArray("Level") && polyData->GetCellData()->GetArray("Piece") &&
    polyData->GetCellData()->GetArray("Pressure"));
  FC_CHECK_NEAR(polyData->GetCellData()->GetArray("Pressure")->GetTuple1(0), isobars.Pieces[0].Pressure, 0);

  // Default number of levels: about one per half radius of length.
  const int n = fc::DefaultNumberOfLevels(tube.Mesh);
  std::printf("default levels for a %.0f x %.0f tube: %d\n", length, radius, n);
  FC_CHECK(n >= 18 && n <= 22);
  return EXIT_SUCCESS;
}

int main(int argc, char* argv[])
{
  return fctest::RunReportingExceptions([&] {
    return TestMarchingTetrahedra(argc, argv);
  });
}
