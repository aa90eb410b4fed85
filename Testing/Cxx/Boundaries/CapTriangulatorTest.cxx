// Caps on circles, lobed and uneven rims: flat, the right area, facing the
// way the rim's direction says, edge lengths like the rim's, no slivers.
#include "CapTriangulator.h"
#include "TestingMacros.h"
#include "TriangleMesh.h"

#include <Eigen/Geometry>

#include <cstdio>
#include <functional>
#include <random>

namespace {

// rim runs clockwise seen from +z (the way a wall below it runs), so the cap faces +z.
std::vector<Eigen::Vector3d> Rim(int n, const std::function<double(double)>& radius, double jitter, double waviness)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  std::vector<Eigen::Vector3d> rim;
  for (int i = 0; i < n; ++i)
  {
    const double angle = -2 * M_PI * (i + jitter * uniform(random)) / n;
    const double r = radius(angle);
    rim.emplace_back(r * std::cos(angle), r * std::sin(angle), waviness * std::sin(2 * angle));
  }
  return rim;
}

int CheckCap(const char* name, const std::vector<Eigen::Vector3d>& rim, double minimumAngle, bool flat)
{
  const fc::CapTriangulation cap = fc::TriangulateCap(rim);
  FC_CHECK(cap.Valid);
  const int n = static_cast<int>(rim.size());
  auto point = [&](int i) { return i < n ? rim[i] : cap.InteriorPoints[i - n]; };
  double area = 0, rimLength = 0, longest = 0;
  Eigen::Vector3d areaVector = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i)
  {
    rimLength += (rim[(i + 1) % n] - rim[i]).norm();
  }
  for (const auto& t : cap.Triangles)
  {
    const Eigen::Vector3d cross = (point(t[1]) - point(t[0])).cross(point(t[2]) - point(t[0]));
    area += 0.5 * cross.norm();
    areaVector += 0.5 * cross;
    FC_CHECK(cross.z() > 0); // every triangle faces +z
    for (int k = 0; k < 3; ++k)
    {
      longest = std::max(longest, (point(t[(k + 1) % 3]) - point(t[k])).norm());
    }
  }
  // The polygon's own area, by the shoelace formula in the xy plane.
  double polygonArea = 0;
  for (int i = 0; i < n; ++i)
  {
    polygonArea += 0.5 * (rim[(i + 1) % n].x() * rim[i].y() - rim[i].x() * rim[(i + 1) % n].y());
  }
  const double meanRimEdge = rimLength / n;
  std::printf("%s: %d rim points, %zu interior, %zu triangles, min angle %.1f, area %.3f (polygon %.3f), "
              "longest edge %.2f x rim edge\n",
    name, n, cap.InteriorPoints.size(), cap.Triangles.size(), cap.MinimumAngle, area, polygonArea, longest / meanRimEdge);
  FC_CHECK(cap.MinimumAngle >= minimumAngle);
  FC_CHECK(longest < 2.0 * meanRimEdge);
  if (flat)
  {
    FC_CHECK_NEAR(area, polygonArea, 1e-9 * polygonArea);
    FC_CHECK_NEAR(areaVector.z(), area, 1e-9 * area);
    for (const Eigen::Vector3d& p : cap.InteriorPoints)
    {
      FC_CHECK_NEAR(p.z(), 0.0, 1e-9);
    }
  }
  else
  {
    FC_CHECK_NEAR(areaVector.z(), polygonArea, 1e-6 * polygonArea);
  }
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  auto circle = [](double) { return 4.0; };
  auto lobed = [](double a) { return 4.0 * (1 + 0.25 * std::sin(3 * a)); };
  auto oval = [](double a) { return 4.0 / std::sqrt(std::pow(std::cos(a), 2) + std::pow(2.0 * std::sin(a), 2)); };
  for (int n : { 3, 4, 5, 8, 12, 24, 48, 100 })
  {
    const std::string name = "circle " + std::to_string(n);
    if (CheckCap(name.c_str(), Rim(n, circle, 0, 0), n <= 4 ? 30.0 : 20.0, true) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  }
  if (CheckCap("lobed", Rim(60, lobed, 0, 0), 20.0, true) != EXIT_SUCCESS)
    return EXIT_FAILURE;
  if (CheckCap("oval", Rim(50, oval, 0, 0), 20.0, true) != EXIT_SUCCESS)
    return EXIT_FAILURE;
  if (CheckCap("uneven spacing", Rim(60, circle, 0.6, 0), 15.0, true) != EXIT_SUCCESS)
    return EXIT_FAILURE;
  if (CheckCap("not planar", Rim(60, circle, 0, 0.3), 20.0, false) != EXIT_SUCCESS)
    return EXIT_FAILURE;

  // A C-shaped rim is not star-shaped about its centroid: still a valid cap.
  std::vector<Eigen::Vector3d> c;
  for (int i = 0; i <= 20; ++i)
  {
    const double a = -2 * M_PI * 0.8 * i / 20;
    c.emplace_back(5 * std::cos(a), 5 * std::sin(a), 0);
  }
  for (int i = 20; i >= 0; --i)
  {
    const double a = -2 * M_PI * 0.8 * i / 20;
    c.emplace_back(3 * std::cos(a), 3 * std::sin(a), 0);
  }
  std::reverse(c.begin(), c.end()); // ... and clockwise again
  std::reverse(c.begin(), c.end());
  const fc::CapTriangulation cShape = fc::TriangulateCap(c);
  FC_CHECK(cShape.Valid);
  std::printf("C shape: %zu triangles, min angle %.1f\n", cShape.Triangles.size(), cShape.MinimumAngle);

  // Too few points.
  FC_CHECK(!fc::TriangulateCap({ Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0) }).Valid);
  return EXIT_SUCCESS;
}
