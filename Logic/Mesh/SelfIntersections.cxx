#include "SelfIntersections.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace fc {

namespace {

using Vector3 = Eigen::Vector3d;

// Distances below CoplanarTolerance x the longer triangle's longest edge
// count as "in the plane": rounding in a cut, flat cap stays coplanar, and
// nearly coplanar pairs (whose plane-plane line is ill-conditioned) are
// tested in their common plane instead.
constexpr double CoplanarTolerance = 1e-7;
// Sines below this count as "on the ray" in the sector tests.
constexpr double SineTolerance = 1e-9;

struct Triangle {
  Vector3 P[3];
  Vector3 Normal; // unit
  double LongestEdge = 0;
  bool Degenerate = false;
};

Triangle MakeTriangle(const std::vector<Vector3>& points, const std::array<int, 3>& corners)
{
  Triangle t;
  for (int i = 0; i < 3; ++i)
  {
    t.P[i] = points[corners[i]];
  }
  const Vector3 n = (t.P[1] - t.P[0]).cross(t.P[2] - t.P[0]);
  t.LongestEdge = std::max({ (t.P[1] - t.P[0]).norm(), (t.P[2] - t.P[1]).norm(), (t.P[0] - t.P[2]).norm() });
  const double area2 = n.norm();
  t.Degenerate = !(area2 > 1e-12 * t.LongestEdge * t.LongestEdge);
  t.Normal = t.Degenerate ? Vector3::Zero() : Vector3(n / area2);
  return t;
}

// Signed distances of b's corners to a's plane, snapped to 0 within tolerance.
// Returns -1/+1 when all are strictly on one side, 0 otherwise.
int PlaneSide(const Triangle& a, const Triangle& b, double tolerance, double d[3])
{
  int positive = 0, negative = 0;
  for (int i = 0; i < 3; ++i)
  {
    d[i] = a.Normal.dot(b.P[i] - a.P[0]);
    if (std::fabs(d[i]) <= tolerance)
    {
      d[i] = 0;
    }
    positive += d[i] > 0;
    negative += d[i] < 0;
  }
  return positive == 3 ? 1 : negative == 3 ? -1 : 0;
}

bool AllZero(const double d[3])
{
  return d[0] == 0 && d[1] == 0 && d[2] == 0;
}

// The interval of t's projections on direction line where t meets the other
// plane (d: t's corners' distances to that plane, not all of one sign).
std::pair<double, double> LineInterval(const Triangle& t, const double d[3], const Vector3& line)
{
  double low = HUGE_VAL, high = -HUGE_VAL;
  auto add = [&](const Vector3& p) {
    const double s = line.dot(p);
    low = std::min(low, s);
    high = std::max(high, s);
  };
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3;
    if (d[i] == 0)
    {
      add(t.P[i]);
    }
    if ((d[i] < 0 && d[j] > 0) || (d[i] > 0 && d[j] < 0))
    {
      add(t.P[i] + (d[i] / (d[i] - d[j])) * (t.P[j] - t.P[i]));
    }
  }
  return { low, high };
}

// 2-D orientation of (p, q, r) in the plane with unit normal n.
double Orient(const Vector3& n, const Vector3& p, const Vector3& q, const Vector3& r)
{
  return n.dot((q - p).cross(r - p));
}

// Coplanar triangles without common vertices: interiors overlap when two
// edges cross properly or a corner lies strictly inside the other triangle.
bool CoplanarOverlap(const Triangle& a, const Triangle& b)
{
  const Vector3& n = a.Normal;
  const double scale = std::max(a.LongestEdge, b.LongestEdge);
  const double tolerance = SineTolerance * scale * scale;
  auto sign = [&](double value) { return value > tolerance ? 1 : value < -tolerance ? -1 : 0; };
  for (int i = 0; i < 3; ++i)
  {
    const Vector3& p = a.P[i];
    const Vector3& q = a.P[(i + 1) % 3];
    for (int j = 0; j < 3; ++j)
    {
      const Vector3& r = b.P[j];
      const Vector3& s = b.P[(j + 1) % 3];
      const int s1 = sign(Orient(n, p, q, r)), s2 = sign(Orient(n, p, q, s));
      const int s3 = sign(Orient(n, r, s, p)), s4 = sign(Orient(n, r, s, q));
      if (s1 * s2 < 0 && s3 * s4 < 0)
      {
        return true;
      }
    }
  }
  auto strictlyInside = [&](const Triangle& t, const Vector3& p) {
    const int s0 = sign(Orient(n, t.P[0], t.P[1], p));
    const int s1 = sign(Orient(n, t.P[1], t.P[2], p));
    const int s2 = sign(Orient(n, t.P[2], t.P[0], p));
    return s0 != 0 && s0 == s1 && s1 == s2;
  };
  for (int i = 0; i < 3; ++i)
  {
    if (strictlyInside(b, a.P[i]) || strictlyInside(a, b.P[i]))
    {
      return true;
    }
  }
  return false;
}

// Direction r strictly inside the angle at apex between rays to u and w,
// in the plane with unit normal n.
bool InsideSector(const Vector3& n, const Vector3& apex, const Vector3& u, const Vector3& w, const Vector3& r)
{
  const Vector3 du = (u - apex).normalized(), dw = (w - apex).normalized(), dr = r.normalized();
  const double turn = n.dot(du.cross(dw));
  const double s1 = n.dot(du.cross(dr)), s2 = n.dot(dr.cross(dw));
  if (std::fabs(turn) <= SineTolerance)
  {
    return false;
  }
  return turn > 0 ? (s1 > SineTolerance && s2 > SineTolerance) : (s1 < -SineTolerance && s2 < -SineTolerance);
}

// Triangles sharing exactly one corner: a (with corners a[ia] == b[ib]).
bool SharedVertexOverlap(const Triangle& a, int ia, const Triangle& b, int ib)
{
  const Vector3& v = a.P[ia];
  const Vector3& a1 = a.P[(ia + 1) % 3];
  const Vector3& a2 = a.P[(ia + 2) % 3];
  const Vector3& b1 = b.P[(ib + 1) % 3];
  const Vector3& b2 = b.P[(ib + 2) % 3];
  const double tolerance = CoplanarTolerance * std::max(a.LongestEdge, b.LongestEdge);
  const bool coplanar = std::fabs(a.Normal.dot(b1 - v)) <= tolerance && std::fabs(a.Normal.dot(b2 - v)) <= tolerance;
  if (coplanar)
  {
    // Two convex angles at one apex overlap when a side of one lies
    // strictly inside the other.
    return InsideSector(a.Normal, v, a1, a2, b1 - v) || InsideSector(a.Normal, v, a1, a2, b2 - v) ||
      InsideSector(a.Normal, v, b1, b2, a1 - v) || InsideSector(a.Normal, v, b1, b2, a2 - v);
  }
  // Otherwise they can only meet on the planes' common line through v: on a
  // ray from v that enters both angles.
  const Vector3 line = a.Normal.cross(b.Normal);
  if (line.norm() <= SineTolerance)
  {
    return false;
  }
  for (const Vector3& r : { Vector3(line), Vector3(-line) })
  {
    if (InsideSector(a.Normal, v, a1, a2, r) && InsideSector(b.Normal, v, b1, b2, r))
    {
      return true;
    }
  }
  return false;
}

// Triangles sharing an edge (p, q) overlap only when folded onto each other:
// the opposite corners in one plane, on the same side of the edge.
bool SharedEdgeOverlap(const Triangle& a, const Vector3& p, const Vector3& q, const Vector3& oppositeA,
  const Triangle& b, const Vector3& oppositeB)
{
  const double tolerance = CoplanarTolerance * std::max(a.LongestEdge, b.LongestEdge);
  if (std::fabs(a.Normal.dot(oppositeB - p)) > tolerance)
  {
    return false;
  }
  const Vector3 edge = q - p;
  return edge.cross(oppositeA - p).dot(edge.cross(oppositeB - p)) > 0;
}

bool Overlap(const Triangle& a, const std::array<int, 3>& ca, const Triangle& b, const std::array<int, 3>& cb)
{
  int shared = 0, sharedA[3], sharedB[3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (ca[i] == cb[j])
      {
        sharedA[shared] = i;
        sharedB[shared] = j;
        ++shared;
      }
    }
  }
  if (shared == 3)
  {
    return true; // the same triangle twice
  }
  if (a.Degenerate || b.Degenerate)
  {
    return false; // zero-area triangles are the surface check's business
  }
  if (shared == 2)
  {
    const int oa = 3 - sharedA[0] - sharedA[1], ob = 3 - sharedB[0] - sharedB[1];
    return SharedEdgeOverlap(a, a.P[sharedA[0]], a.P[sharedA[1]], a.P[oa], b, b.P[ob]);
  }
  if (shared == 1)
  {
    return SharedVertexOverlap(a, sharedA[0], b, sharedB[0]);
  }
  // Moeller's test: each triangle must straddle the other's plane, and their
  // intervals on the planes' common line must overlap.
  const double tolerance = CoplanarTolerance * std::max(a.LongestEdge, b.LongestEdge);
  double dB[3], dA[3];
  if (PlaneSide(a, b, tolerance, dB) != 0 || PlaneSide(b, a, tolerance, dA) != 0)
  {
    return false;
  }
  if (AllZero(dA) || AllZero(dB))
  {
    return CoplanarOverlap(a, b);
  }
  const Vector3 line = a.Normal.cross(b.Normal);
  if (line.norm() <= SineTolerance)
  {
    return CoplanarOverlap(a, b);
  }
  const Vector3 direction = line.normalized();
  const auto ia = LineInterval(a, dA, direction);
  const auto ib = LineInterval(b, dB, direction);
  return std::max(ia.first, ib.first) < std::min(ia.second, ib.second);
}

struct Box {
  Vector3 Min, Max;
};

} // namespace

std::vector<TriangleIntersection> FindSelfIntersections(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 3>>& triangles, size_t maxPairs, const Progress& progress)
{
  std::vector<TriangleIntersection> found;
  const int count = static_cast<int>(triangles.size());
  if (count < 2 || maxPairs == 0)
  {
    return found;
  }
  std::vector<Triangle> geometry(count);
  std::vector<Box> boxes(count);
  Box bounds{ Vector3::Constant(HUGE_VAL), Vector3::Constant(-HUGE_VAL) };
  double extentSum = 0;
  for (int t = 0; t < count; ++t)
  {
    geometry[t] = MakeTriangle(points, triangles[t]);
    const Triangle& g = geometry[t];
    // Pad by the coplanar tolerance so that flat neighbours' boxes touch.
    const double pad = CoplanarTolerance * g.LongestEdge;
    boxes[t].Min = g.P[0].cwiseMin(g.P[1]).cwiseMin(g.P[2]).array() - pad;
    boxes[t].Max = g.P[0].cwiseMax(g.P[1]).cwiseMax(g.P[2]).array() + pad;
    bounds.Min = bounds.Min.cwiseMin(boxes[t].Min);
    bounds.Max = bounds.Max.cwiseMax(boxes[t].Max);
    extentSum += (boxes[t].Max - boxes[t].Min).maxCoeff();
  }
  if (!bounds.Min.allFinite() || !bounds.Max.allFinite())
  {
    return found;
  }

  // Uniform grid of cells about the mean triangle size, stored sparsely as
  // sorted (cell, triangle) entries: a vessel fills little of its box.
  const Vector3 span = (bounds.Max - bounds.Min).cwiseMax(1e-300);
  double cell = std::max(extentSum / count, 1e-12 * span.maxCoeff());
  // At most ~2^20 cells per axis, so that a key fits 63 bits.
  cell = std::max(cell, span.maxCoeff() / (1 << 20));
  Eigen::Array3i cells;
  for (int k = 0; k < 3; ++k)
  {
    cells[k] = std::max(1, static_cast<int>(std::ceil(span[k] / cell)));
  }
  auto cellOf = [&](const Vector3& p) {
    Eigen::Array3i c;
    for (int k = 0; k < 3; ++k)
    {
      c[k] = std::min(cells[k] - 1, std::max(0, static_cast<int>(std::floor((p[k] - bounds.Min[k]) / cell))));
    }
    return c;
  };
  auto key = [&](const Eigen::Array3i& c) {
    return (static_cast<std::int64_t>(c[0]) * cells[1] + c[1]) * cells[2] + c[2];
  };
  std::vector<std::pair<std::int64_t, int>> entries;
  entries.reserve(static_cast<size_t>(count) * 4);
  for (int t = 0; t < count; ++t)
  {
    const Eigen::Array3i low = cellOf(boxes[t].Min), high = cellOf(boxes[t].Max);
    for (int i = low[0]; i <= high[0]; ++i)
    {
      for (int j = low[1]; j <= high[1]; ++j)
      {
        for (int k = low[2]; k <= high[2]; ++k)
        {
          entries.emplace_back(key(Eigen::Array3i(i, j, k)), t);
        }
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  progress.Check();

  for (size_t begin = 0, groups = 0; begin < entries.size(); ++groups)
  {
    size_t end = begin + 1;
    while (end < entries.size() && entries[end].first == entries[begin].first)
    {
      ++end;
    }
    for (size_t i = begin; i < end; ++i)
    {
      const int s = entries[i].second;
      for (size_t j = i + 1; j < end; ++j)
      {
        const int t = entries[j].second;
        const Box& bs = boxes[s];
        const Box& bt = boxes[t];
        if ((bs.Min.array() > bt.Max.array()).any() || (bt.Min.array() > bs.Max.array()).any())
        {
          continue;
        }
        // Test each pair once: in the cell holding the corner of the boxes' overlap.
        if (key(cellOf(bs.Min.cwiseMax(bt.Min))) != entries[begin].first)
        {
          continue;
        }
        if (Overlap(geometry[s], triangles[s], geometry[t], triangles[t]))
        {
          TriangleIntersection hit;
          hit.TriangleA = std::min(s, t);
          hit.TriangleB = std::max(s, t);
          const Triangle& a = geometry[s];
          const Triangle& b = geometry[t];
          hit.Point = (a.P[0] + a.P[1] + a.P[2] + b.P[0] + b.P[1] + b.P[2]) / 6;
          found.push_back(hit);
          if (found.size() >= maxPairs)
          {
            return found;
          }
        }
      }
    }
    begin = end;
    if (groups % 4096 == 0)
    {
      progress.Check();
    }
  }
  std::sort(found.begin(), found.end(), [](const TriangleIntersection& x, const TriangleIntersection& y) {
    return std::make_pair(x.TriangleA, x.TriangleB) < std::make_pair(y.TriangleA, y.TriangleB);
  });
  return found;
}

std::vector<TriangleIntersection> FindSelfIntersections(vtkPolyData* surface, size_t maxPairs, const Progress& progress)
{
  std::vector<Eigen::Vector3d> points(surface->GetNumberOfPoints());
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    surface->GetPoint(p, points[p].data());
  }
  std::vector<std::array<int, 3>> triangles(surface->GetNumberOfCells());
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    triangles[c] = { static_cast<int>(pts[0]), static_cast<int>(pts[1]), static_cast<int>(pts[2]) };
  }
  return FindSelfIntersections(points, triangles, maxPairs, progress);
}

} // namespace fc
