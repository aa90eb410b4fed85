// The self-intersection search that guards TetGen: crossing, piercing, folded
// and duplicated triangles are found near where they are; clean phantoms (and
// the VMTK aorta, when the shared data is there) give no false positive.
#include "SelfIntersections.h"
#include "BranchingPhantoms.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"
#ifdef FC_TEST_AORTA
#include "BoundaryCutter.h"
#include "SurfaceReader.h"
#endif

#include <vtkCellArray.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cmath>

namespace {

struct Surface {
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;
};

Surface FromPolyData(vtkPolyData* polyData)
{
  Surface surface;
  surface.Points.resize(polyData->GetNumberOfPoints());
  for (vtkIdType i = 0; i < polyData->GetNumberOfPoints(); ++i)
  {
    polyData->GetPoint(i, surface.Points[i].data());
  }
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = polyData->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    surface.Triangles.push_back({ int(pts[0]), int(pts[1]), int(pts[2]) });
  }
  return surface;
}

int Add(Surface& s, const Eigen::Vector3d& p)
{
  s.Points.push_back(p);
  return int(s.Points.size()) - 1;
}

size_t CountIntersections(const Surface& s)
{
  return fc::FindSelfIntersections(s.Points, s.Triangles).size();
}

} // namespace

int main()
{
  // Clean phantoms, flat caps included: no intersections.
  for (const fc::Phantom& phantom : { fc::MakeStraightTube(1.0, 10.0), fc::MakeYBifurcation(),
         fc::MakeTrifurcation(), fc::MakeHelixTube(1.0, 3.0, 6.0, 2.0), fc::MakeTorusTube(1.0, 5.0),
         fc::MakeStenosisTube(1.0, 20.0) })
  {
    const Surface s = FromPolyData(phantom.Capped.Surface);
    const size_t found = CountIntersections(s);
    std::printf("%s: %zu triangles, %zu intersecting pairs\n", phantom.Name.c_str(), s.Triangles.size(), found);
    FC_CHECK(found == 0);
  }

  // Two tubes crossing each other: found, near where the walls cross.
  {
    Surface s = FromPolyData(fc::MakeStraightTube(1.0, 10.0).Capped.Surface);
    const Surface other = FromPolyData(fc::MakeStraightTube(1.0, 10.0).Capped.Surface);
    const int offset = int(s.Points.size());
    for (const auto& p : other.Points)
    {
      // Rotated 90 degrees about y and moved to cross the first at z = 5.
      s.Points.emplace_back(p.z() - 5.0, p.y(), 5.0 - p.x());
    }
    for (const auto& t : other.Triangles)
    {
      s.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
    }
    const auto hits = fc::FindSelfIntersections(s.Points, s.Triangles, 100000);
    std::printf("crossing tubes: %zu intersecting pairs, first near (%.2f, %.2f, %.2f)\n", hits.size(),
      hits.front().Point.x(), hits.front().Point.y(), hits.front().Point.z());
    FC_CHECK(!hits.empty());
    for (const auto& hit : hits)
    {
      // The walls cross on the two unit circles' intersection, |x|, |y| <= 1, |z - 5| <= 1.
      FC_CHECK(std::fabs(hit.Point.x()) < 1.3 && std::fabs(hit.Point.y()) < 1.3 && std::fabs(hit.Point.z() - 5) < 1.3);
      FC_CHECK(hit.TriangleA < int(other.Triangles.size()) && hit.TriangleB >= int(other.Triangles.size()));
    }
    FC_CHECK(fc::FindSelfIntersections(s.Points, s.Triangles, 3).size() == 3);
  }

  // Small cases: two unit triangles in z = 0 and a second triangle around it.
  const Eigen::Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  {
    // Far apart, parallel planes, and a vertical one beside: nothing.
    Surface s;
    s.Triangles.push_back({ Add(s, o), Add(s, x), Add(s, y) });
    s.Triangles.push_back({ Add(s, { 0, 0, 1 }), Add(s, { 1, 0, 1 }), Add(s, { 0, 1, 1 }) });
    s.Triangles.push_back({ Add(s, { 0.6, 0.6, -1 }), Add(s, { 0.6, 0.6, 1 }), Add(s, { 1, 1, 0 }) });
    FC_CHECK(CountIntersections(s) == 0);
  }
  {
    // A triangle piercing the first one.
    Surface s;
    s.Triangles.push_back({ Add(s, o), Add(s, x), Add(s, y) });
    s.Triangles.push_back({ Add(s, { 0.2, 0.2, -1 }), Add(s, { 0.3, 0.2, 1 }), Add(s, { 2, 2, 0 }) });
    const auto hits = fc::FindSelfIntersections(s.Points, s.Triangles);
    FC_CHECK(hits.size() == 1 && hits[0].TriangleA == 0 && hits[0].TriangleB == 1);
  }
  {
    // Coplanar overlap without common vertices, and coplanar disjoint.
    Surface s;
    s.Triangles.push_back({ Add(s, o), Add(s, x), Add(s, y) });
    s.Triangles.push_back({ Add(s, { 0.2, 0.2, 0 }), Add(s, { 1.2, 0.2, 0 }), Add(s, { 0.2, 1.2, 0 }) });
    FC_CHECK(CountIntersections(s) == 1);
    s.Points[3] = { 1, 1, 0 };
    s.Points[4] = { 2, 1, 0 };
    s.Points[5] = { 1, 2, 0 };
    FC_CHECK(CountIntersections(s) == 0);
  }
  {
    // Shared edge: a proper hinge is fine; folded flat onto its neighbour is not.
    Surface s;
    s.Triangles.push_back({ Add(s, o), Add(s, x), Add(s, y) });
    const int hinge = Add(s, { 0.5, -1, 0.3 });
    s.Triangles.push_back({ 1, 0, hinge });
    FC_CHECK(CountIntersections(s) == 0);
    s.Points[hinge] = { 0.5, -1, 0 }; // flat, on the other side: a plain surface
    FC_CHECK(CountIntersections(s) == 0);
    s.Points[hinge] = { 0.3, 0.4, 0 }; // folded back over the first triangle
    FC_CHECK(CountIntersections(s) == 1);
  }
  {
    // Shared vertex: a fan neighbour is fine; a triangle through the other is not.
    Surface s;
    s.Triangles.push_back({ Add(s, o), Add(s, x), Add(s, y) });
    s.Triangles.push_back({ 0, Add(s, { -1, 0, 0.2 }), Add(s, { 0, -1, 0.3 }) });
    FC_CHECK(CountIntersections(s) == 0);
    s.Points[3] = { 0.5, 0.5, -1 }; // the second triangle now cuts through the first
    s.Points[4] = { 0.5, 0.5, 1 };
    FC_CHECK(CountIntersections(s) == 1);
    s.Points[3] = { 0.5, 0.2, 0 }; // coplanar and overlapping at the shared corner
    s.Points[4] = { 0.2, 0.5, 0 };
    FC_CHECK(CountIntersections(s) == 1);
    s.Points[3] = { -1, 0.2, 0 }; // coplanar, beside it
    s.Points[4] = { -0.2, -1, 0 };
    FC_CHECK(CountIntersections(s) == 0);
  }
  {
    // The same triangle twice.
    Surface s;
    s.Triangles.push_back({ Add(s, o), Add(s, x), Add(s, y) });
    s.Triangles.push_back({ 1, 2, 0 });
    FC_CHECK(CountIntersections(s) == 1);
  }

#ifdef FC_TEST_AORTA
  const std::string path = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  FC_REQUIRE_SHARED_DATA(path);
  const std::vector<Eigen::Vector3d> endpoints = { { 221.48, 181.08, 22.50 }, { 235.55, 98.44, 30.27 },
    { 209.18, 100.82, 33.00 } };
  const fc::CappedSurface capped = fc::CutAndCapBoundaries(fc::ReadSurface(path), endpoints);
  const Surface aorta = FromPolyData(capped.Surface);
  const size_t found = CountIntersections(aorta);
  std::printf("capped aorta: %zu triangles, %zu intersecting pairs\n", aorta.Triangles.size(), found);
  FC_CHECK(found == 0);
#endif
  return EXIT_SUCCESS;
}
