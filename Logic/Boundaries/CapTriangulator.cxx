#include "CapTriangulator.h"

#include "TriangleMesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>

namespace fc {

namespace {

// Cap points in plane coordinates: x, y in the plane, z along the normal.
using Point = Eigen::Vector3d;
using Triangle = std::array<int, 3>;

double Orient2D(const Point& a, const Point& b, const Point& c)
{
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Points at equal arc-length steps along the closed polygon, first at its
// first vertex, as parameters in [0, 1).
std::vector<Point> Resample(const std::vector<Point>& polygon, int count)
{
  const size_t n = polygon.size();
  std::vector<double> cumulative(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i)
  {
    cumulative[i + 1] = cumulative[i] + (polygon[(i + 1) % n] - polygon[i]).head<2>().norm();
  }
  const double length = cumulative[n];
  std::vector<Point> samples;
  size_t segment = 0;
  for (int m = 0; m < count; ++m)
  {
    const double target = length * m / count;
    while (segment + 1 < n && cumulative[segment + 1] < target)
    {
      ++segment;
    }
    const double span = cumulative[segment + 1] - cumulative[segment];
    const double t = span > 0 ? (target - cumulative[segment]) / span : 0;
    samples.push_back(polygon[segment] + t * (polygon[(segment + 1) % n] - polygon[segment]));
  }
  return samples;
}

std::vector<double> ArcParameters(const std::vector<Point>& polygon)
{
  const size_t n = polygon.size();
  std::vector<double> parameters(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i)
  {
    parameters[i + 1] = parameters[i] + (polygon[(i + 1) % n] - polygon[i]).head<2>().norm();
  }
  for (double& p : parameters)
  {
    p /= parameters[n];
  }
  return parameters; // parameters[n] == 1 closes the loop
}

// Triangles between two closed rings running the same way (counter-clockwise),
// advancing along whichever ring is behind.
void Zip(const std::vector<int>& outer, const std::vector<double>& outerParameters, const std::vector<int>& inner,
  const std::vector<double>& innerParameters, std::vector<Triangle>& triangles)
{
  const size_t na = outer.size(), nb = inner.size();
  size_t i = 0, j = 0;
  while (i < na || j < nb)
  {
    const bool advanceOuter = j == nb || (i < na && outerParameters[i + 1] <= innerParameters[j + 1]);
    if (advanceOuter)
    {
      triangles.push_back({ outer[i % na], outer[(i + 1) % na], inner[j % nb] });
      ++i;
    }
    else
    {
      triangles.push_back({ outer[i % na], inner[(j + 1) % nb], inner[j % nb] });
      ++j;
    }
  }
}

double MinimumAngle2D(const std::vector<Point>& points, const Triangle& t)
{
  auto flat = [&](int i) { return Eigen::Vector3d(points[i].x(), points[i].y(), 0.0); };
  return MinimumAngleDegrees(flat(t[0]), flat(t[1]), flat(t[2]));
}

bool AllPositive(const std::vector<Point>& points, const std::vector<Triangle>& triangles)
{
  for (const Triangle& t : triangles)
  {
    if (!(Orient2D(points[t[0]], points[t[1]], points[t[2]]) > 0))
    {
      return false;
    }
  }
  return true;
}

// Moves each interior point to the mean of its neighbours; undone when a
// triangle would fold.
void Relax(std::vector<Point>& points, const std::vector<Triangle>& triangles, int firstInterior, int iterations)
{
  std::vector<std::vector<int>> neighbours(points.size());
  for (const Triangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      neighbours[t[k]].push_back(t[(k + 1) % 3]);
      neighbours[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  for (auto& list : neighbours)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    std::vector<Point> moved = points;
    for (size_t i = firstInterior; i < points.size(); ++i)
    {
      if (neighbours[i].empty())
      {
        continue;
      }
      Point mean = Point::Zero();
      for (int j : neighbours[i])
      {
        mean += points[j];
      }
      moved[i] = mean / static_cast<double>(neighbours[i].size());
    }
    if (!AllPositive(moved, triangles))
    {
      return;
    }
    points.swap(moved);
  }
}

// Lawson flips toward the Delaunay triangulation, never flipping rim edges.
void MakeDelaunay(const std::vector<Point>& points, std::vector<Triangle>& triangles, int rimSize)
{
  auto isRimEdge = [&](int a, int b) {
    return a < rimSize && b < rimSize && ((a + 1) % rimSize == b || (b + 1) % rimSize == a);
  };
  for (int pass = 0; pass < 50; ++pass)
  {
    std::map<std::pair<int, int>, std::pair<int, int>> edgeTriangles; // directed edge -> (triangle, opposite)
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        edgeTriangles[{ triangles[t][k], triangles[t][(k + 1) % 3] }] = { static_cast<int>(t), triangles[t][(k + 2) % 3] };
      }
    }
    std::vector<char> touched(triangles.size(), 0);
    bool flipped = false;
    for (const auto& entry : edgeTriangles)
    {
      const int a = entry.first.first, b = entry.first.second;
      if (a > b || isRimEdge(a, b))
      {
        continue;
      }
      auto other = edgeTriangles.find({ b, a });
      if (other == edgeTriangles.end())
      {
        continue;
      }
      const int t1 = entry.second.first, c = entry.second.second; // triangle a b c
      const int t2 = other->second.first, d = other->second.second; // triangle b a d
      if (touched[t1] || touched[t2])
      {
        continue;
      }
      // Flip ab -> cd when d lies inside the circumcircle of abc and the
      // quad is convex.
      const Point& pa = points[a];
      const Point& pb = points[b];
      const Point& pc = points[c];
      const Point& pd = points[d];
      const double adx = pa.x() - pd.x(), ady = pa.y() - pd.y();
      const double bdx = pb.x() - pd.x(), bdy = pb.y() - pd.y();
      const double cdx = pc.x() - pd.x(), cdy = pc.y() - pd.y();
      const double inCircle = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) -
        (bdx * bdx + bdy * bdy) * (adx * cdy - cdx * ady) + (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
      const double scale = std::pow((pa - pd).head<2>().squaredNorm() + (pb - pd).head<2>().squaredNorm(), 2);
      if (!(inCircle > 1e-12 * scale))
      {
        continue;
      }
      const Triangle n1{ c, d, b }, n2{ d, c, a };
      if (!(Orient2D(points[n1[0]], points[n1[1]], points[n1[2]]) > 0) ||
        !(Orient2D(points[n2[0]], points[n2[1]], points[n2[2]]) > 0))
      {
        continue;
      }
      triangles[t1] = n1;
      triangles[t2] = n2;
      touched[t1] = touched[t2] = 1;
      flipped = true;
    }
    if (!flipped)
    {
      return;
    }
  }
}

// Ear clipping, for rims that are not star-shaped about their centroid.
// Splits triangles larger than an equilateral triangle of edge edgeLength
// (by more than half) at their centroids, flipping to Delaunay and relaxing
// the new points after each round.
void RefineLargeTriangles(std::vector<Point>& points, std::vector<Triangle>& triangles, int rimSize, double edgeLength)
{
  const double largest = 1.5 * 0.433 * edgeLength * edgeLength;
  for (int round = 0; round < 16; ++round)
  {
    std::vector<Triangle> refined;
    bool split = false;
    for (const Triangle& t : triangles)
    {
      const double area = 0.5 * Orient2D(points[t[0]], points[t[1]], points[t[2]]);
      if (area <= largest)
      {
        refined.push_back(t);
        continue;
      }
      const int c = static_cast<int>(points.size());
      points.push_back((points[t[0]] + points[t[1]] + points[t[2]]) / 3.0);
      refined.push_back({ t[0], t[1], c });
      refined.push_back({ t[1], t[2], c });
      refined.push_back({ t[2], t[0], c });
      split = true;
    }
    triangles.swap(refined);
    if (!split)
    {
      break;
    }
    MakeDelaunay(points, triangles, rimSize);
    Relax(points, triangles, rimSize, 3);
  }
}

bool EarClip(const std::vector<Point>& points, int n, std::vector<Triangle>& triangles)
{
  std::vector<int> remaining(n);
  for (int i = 0; i < n; ++i)
  {
    remaining[i] = i;
  }
  while (remaining.size() > 3)
  {
    const int m = static_cast<int>(remaining.size());
    int best = -1;
    double bestAngle = -1;
    for (int k = 0; k < m; ++k)
    {
      const int a = remaining[(k + m - 1) % m], b = remaining[k], c = remaining[(k + 1) % m];
      if (!(Orient2D(points[a], points[b], points[c]) > 0))
      {
        continue;
      }
      bool empty = true;
      for (int other : remaining)
      {
        if (other == a || other == b || other == c)
        {
          continue;
        }
        if (Orient2D(points[a], points[b], points[other]) >= 0 && Orient2D(points[b], points[c], points[other]) >= 0 &&
          Orient2D(points[c], points[a], points[other]) >= 0)
        {
          empty = false;
          break;
        }
      }
      if (!empty)
      {
        continue;
      }
      const double angle = MinimumAngle2D(points, { a, b, c });
      if (angle > bestAngle)
      {
        bestAngle = angle;
        best = k;
      }
    }
    if (best < 0)
    {
      return false;
    }
    triangles.push_back({ remaining[(best + m - 1) % m], remaining[best], remaining[(best + 1) % m] });
    remaining.erase(remaining.begin() + best);
  }
  triangles.push_back({ remaining[0], remaining[1], remaining[2] });
  return true;
}

} // namespace

CapTriangulation TriangulateCap(const std::vector<Eigen::Vector3d>& rim)
{
  CapTriangulation cap;
  const int n = static_cast<int>(rim.size());
  if (n < 3)
  {
    return cap;
  }
  // The cap runs against the rim: reverse it, so that the cap polygon is
  // counter-clockwise about the outward normal.
  std::vector<Eigen::Vector3d> polygon(rim.rbegin(), rim.rend());
  Eigen::Vector3d newell = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double perimeter = 0;
  for (int i = 0; i < n; ++i)
  {
    newell += polygon[i].cross(polygon[(i + 1) % n]);
    mean += polygon[i];
    perimeter += (polygon[(i + 1) % n] - polygon[i]).norm();
  }
  mean /= n;
  if (!(newell.norm() > 0))
  {
    return cap;
  }
  const Eigen::Vector3d normal = newell.normalized();
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  std::vector<Point> points;
  for (const Eigen::Vector3d& p : polygon)
  {
    const Eigen::Vector3d d = p - mean;
    points.emplace_back(d.dot(u), d.dot(v), d.dot(normal));
  }
  // Area centroid in the plane; its height is the mean rim height.
  double twiceArea = 0;
  Eigen::Vector2d centroid(0, 0);
  double height = 0;
  for (int i = 0; i < n; ++i)
  {
    const Point& a = points[i];
    const Point& b = points[(i + 1) % n];
    const double cross = a.x() * b.y() - b.x() * a.y();
    twiceArea += cross;
    centroid += (a.head<2>() + b.head<2>()) * cross;
    height += a.z();
  }
  centroid /= 3.0 * twiceArea;
  const Point center(centroid.x(), centroid.y(), height / n);

  std::vector<Triangle> triangles;
  bool starShaped = true;
  for (int i = 0; i < n; ++i)
  {
    if (!(Orient2D(center, points[i], points[(i + 1) % n]) > 0))
    {
      starShaped = false;
    }
  }
  const double edgeLength = perimeter / n;
  if (n == 3)
  {
    triangles.push_back({ 0, 1, 2 });
  }
  else if (starShaped)
  {
    double meanRadius = 0;
    for (int i = 0; i < n; ++i)
    {
      meanRadius += (points[i] - center).head<2>().norm();
    }
    meanRadius /= n;
    // Rings about an equilateral triangle's height apart.
    const int rings = std::max(1, static_cast<int>(std::lround(meanRadius / (0.866 * edgeLength))));
    std::vector<int> outer(n);
    for (int i = 0; i < n; ++i)
    {
      outer[i] = i;
    }
    std::vector<double> outerParameters = ArcParameters(points);
    for (int ring = 1; ring < rings; ++ring)
    {
      const double scale = 1.0 - static_cast<double>(ring) / rings;
      std::vector<Point> scaled;
      for (int i = 0; i < n; ++i)
      {
        scaled.push_back(center + scale * (points[i] - center));
      }
      const int count = static_cast<int>(std::lround(scale * perimeter / edgeLength));
      if (count < 5)
      {
        break;
      }
      std::vector<Point> samples = Resample(scaled, count);
      std::vector<int> inner;
      for (const Point& p : samples)
      {
        inner.push_back(static_cast<int>(points.size()));
        points.push_back(p);
      }
      std::vector<double> innerParameters(count + 1);
      for (int m = 0; m <= count; ++m)
      {
        innerParameters[m] = static_cast<double>(m) / count;
      }
      Zip(outer, outerParameters, inner, innerParameters, triangles);
      outer = inner;
      outerParameters = innerParameters;
    }
    const int centerId = static_cast<int>(points.size());
    points.push_back(center);
    const size_t m = outer.size();
    for (size_t i = 0; i < m; ++i)
    {
      triangles.push_back({ outer[i], outer[(i + 1) % m], centerId });
    }
    if (!AllPositive(points, triangles))
    {
      starShaped = false; // resampled rings folded over; clip ears instead
    }
  }
  if (!starShaped && n > 3)
  {
    points.resize(n);
    triangles.clear();
    if (!EarClip(points, n, triangles))
    {
      return cap;
    }
    // Ear clipping adds no points: a jagged rim (a marching-cubes face, a
    // staircase) would be spanned by long slivers. Split the large triangles
    // at their centroids until they have about the rim's edge length.
    RefineLargeTriangles(points, triangles, n, edgeLength);
  }

  // Relax and flip, twice: the rings' points settle, the edges become Delaunay.
  for (int round = 0; round < 2; ++round)
  {
    MakeDelaunay(points, triangles, n);
    Relax(points, triangles, n, 5);
  }
  MakeDelaunay(points, triangles, n);
  if (!AllPositive(points, triangles))
  {
    return cap;
  }

  // Back to file coordinates, and to the rim's numbering.
  for (size_t i = n; i < points.size(); ++i)
  {
    cap.InteriorPoints.push_back(mean + points[i].x() * u + points[i].y() * v + points[i].z() * normal);
  }
  auto toRimNumbering = [n](int i) { return i < n ? n - 1 - i : i; };
  cap.MinimumAngle = 180;
  for (const Triangle& t : triangles)
  {
    const Triangle mapped{ toRimNumbering(t[0]), toRimNumbering(t[1]), toRimNumbering(t[2]) };
    cap.Triangles.push_back(mapped);
    auto position = [&](int i) { return i < n ? rim[i] : cap.InteriorPoints[i - n]; };
    cap.MinimumAngle = std::min(cap.MinimumAngle, MinimumAngleDegrees(position(mapped[0]), position(mapped[1]), position(mapped[2])));
  }
  cap.Valid = true;
  return cap;
}

} // namespace fc
