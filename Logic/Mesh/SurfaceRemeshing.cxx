#include "SurfaceRemeshing.h"

#include "CappedSurface.h" // BoundaryIdArrayName
#include "ClosestPointOnTriangle.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_set>
#include <utility>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkStaticCellLocator.h>

namespace fc {

namespace {
// Botsch and Kobbelt's bounds, 4/3 and 4/5 of a target length, for a target
// of 3/4 of the longest edge asked for: an edge longer than that is split,
// one shorter than 0.6 of it collapsed; between them the lengths settle.
// (Asking for edges about as long as the keep test allows, 4/3 of it at the
// most, gave a decimated tube 0.85 % of R from its axis instead of 0.43 %,
// PipelineInputsTest_decimated.)
constexpr double SplitAbove = 1.0;
constexpr double CollapseBelow = 0.6;
constexpr int Iterations = 6;
// A flip or a collapse may not turn a triangle by more than this (cosine of
// 60 degrees), nor flip one at an edge sharper than 30 degrees: the input's
// own creases stay where they are.
constexpr double MinimumNormalTurnCosine = 0.5;
constexpr double FlatEdgeCosine = 0.866;
// No operation leaves a triangle of shape quality (Quality) below this, or
// below the worst of the triangles it replaces when they are worse: about
// a 10 degree isosceles needle. Without it valence flips and smoothing on a
// noisy thresholded wall (a stenosis' throat) left slivers and folds that
// TetGen 1.5 asserts on.
constexpr double MinimumQuality = 0.3;

using Vector3 = Eigen::Vector3d;

// The input surface. A point is projected by walking from the input triangle
// it was last projected onto (its home) to neighbouring triangles while they
// are nearer: a relaxed point moves less than an edge, so this takes a few
// steps where a locator search costs a cell evaluation per triangle in each
// bin it looks at (0.27 of 0.47 s on the decimated 12-outlet tree). Only
// triangles of the point's own boundary id are taken: a point moved on a
// wall is put back onto the wall, never onto a cap across the rim. A point
// with no home yet, or one the walk leaves far off, is found with one
// locator per boundary id.
class ReferenceSurface {
public:
  ReferenceSurface(vtkPolyData* surface, const std::vector<int>& labels, int numberOfFields,
    const std::vector<double>& fields)
    : Labels(labels), Fields(fields), NumberOfFields(numberOfFields)
  {
    const vtkIdType numberOfCells = surface->GetNumberOfCells();
    this->Points.resize(surface->GetNumberOfPoints());
    for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
    {
      surface->GetPoint(v, this->Points[v].data());
    }
    this->PointTriangles.resize(this->Points.size());
    std::map<int, std::vector<vtkIdType>> cellsOfLabel;
    for (vtkIdType c = 0; c < numberOfCells; ++c)
    {
      vtkIdType npts;
      const vtkIdType* pts;
      surface->GetCellPoints(c, npts, pts);
      this->Corners.push_back({static_cast<int>(pts[0]), static_cast<int>(pts[1]), static_cast<int>(pts[2])});
      for (int i = 0; i < 3; ++i)
      {
        this->PointTriangles[pts[i]].push_back(static_cast<int>(c));
      }
      cellsOfLabel[labels[c]].push_back(c);
    }
    for (const auto& entry : cellsOfLabel)
    {
      Part& part = this->Parts[entry.first];
      part.Cells = entry.second;
      vtkNew<vtkCellArray> polys;
      for (vtkIdType c : entry.second)
      {
        const auto& corners = this->Corners[c];
        const vtkIdType ids[3] = {corners[0], corners[1], corners[2]};
        polys->InsertNextCell(3, ids);
      }
      part.Data = vtkSmartPointer<vtkPolyData>::New();
      part.Data->SetPoints(surface->GetPoints());
      part.Data->SetPolys(polys);
      part.Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
      part.Locator->SetDataSet(part.Data);
      part.Locator->BuildLocator();
    }
  }

  // An input triangle of boundary id `label` at input point v (-1 if none).
  int TriangleAt(int v, int label) const
  {
    for (int t : this->PointTriangles[v])
    {
      if (this->Labels[t] == label)
      {
        return t;
      }
    }
    return -1;
  }

  // The nearest point of the input with boundary id `label`, its fields in
  // `fields` (barycentric on the triangle found), and that triangle in home.
  Vector3 Project(int label, const Vector3& p, double walkLimit, double* fields, int& home) const
  {
    Vector3 q;
    double best = std::numeric_limits<double>::infinity();
    if (home >= 0 && this->Labels[home] == label)
    {
      q = this->Closest(home, p);
      best = (q - p).squaredNorm();
      for (int step = 0; step < 64; ++step)
      {
        int next = home;
        for (int corner : this->Corners[home])
        {
          for (int t : this->PointTriangles[corner])
          {
            if (t == home || this->Labels[t] != label)
            {
              continue;
            }
            const Vector3 candidate = this->Closest(t, p);
            const double d2 = (candidate - p).squaredNorm();
            if (d2 < best)
            {
              best = d2;
              q = candidate;
              next = t;
            }
          }
        }
        if (next == home)
        {
          break;
        }
        home = next;
      }
    }
    if (!(best <= walkLimit * walkLimit))
    {
      const Part& part = this->Parts.at(label);
      double closest[3], distance2;
      vtkIdType cell;
      int subId;
      part.Locator->FindClosestPoint(p.data(), closest, cell, subId, distance2);
      home = static_cast<int>(part.Cells[cell]);
      q = this->Closest(home, p);
    }
    this->Interpolate(home, q, fields);
    return q;
  }

private:
  Vector3 Closest(int t, const Vector3& p) const
  {
    const auto& corners = this->Corners[t];
    return ClosestPointOnTriangle(p, this->Points[corners[0]], this->Points[corners[1]], this->Points[corners[2]]);
  }

  void Interpolate(int t, const Vector3& q, double* fields) const
  {
    const auto& corners = this->Corners[t];
    const Vector3 &a = this->Points[corners[0]], &b = this->Points[corners[1]], &c = this->Points[corners[2]];
    const Vector3 n = (b - a).cross(c - a);
    const double area2 = n.squaredNorm();
    double w[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
    if (area2 > 0)
    {
      w[0] = (b - q).cross(c - q).dot(n) / area2;
      w[1] = (c - q).cross(a - q).dot(n) / area2;
      w[2] = 1 - w[0] - w[1];
    }
    double weights = 0;
    for (double& weight : w)
    {
      weight = std::max(0.0, std::min(1.0, weight));
      weights += weight;
    }
    for (int k = 0; k < this->NumberOfFields; ++k)
    {
      fields[k] = 0;
      for (int i = 0; i < 3; ++i)
      {
        fields[k] += w[i] * this->Fields[corners[i] * this->NumberOfFields + k];
      }
      fields[k] /= weights > 0 ? weights : 1;
    }
  }

  struct Part {
    std::vector<vtkIdType> Cells; // input triangle of each locator cell
    vtkSmartPointer<vtkPolyData> Data;
    vtkSmartPointer<vtkStaticCellLocator> Locator;
  };
  std::map<int, Part> Parts;
  std::vector<Vector3> Points;
  std::vector<std::array<int, 3>> Corners;
  std::vector<std::vector<int>> PointTriangles;
  const std::vector<int>& Labels;
  const std::vector<double>& Fields;
  int NumberOfFields;
};

// The working mesh: triangles with a label each, and the triangles around
// each point, kept up to date by every operation.
class WorkingMesh {
public:
  std::vector<Vector3> Points;
  std::vector<double> Fields; // NumberOfFields per point, field 0 the longest edge asked for
  int NumberOfFields = 1;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<int> Labels;
  std::vector<char> Alive;
  std::vector<std::vector<int>> PointTriangles;
  std::vector<char> Feature; // on a border between labels: never moved or removed
  std::vector<int> Home;     // the input triangle a point was last projected onto, or -1

  // The longest edge asked for between a and b.
  double Target(int a, int b) const
  {
    return 0.5 * (this->Fields[a * this->NumberOfFields] + this->Fields[b * this->NumberOfFields]);
  }
  double Length(int a, int b) const { return (this->Points[a] - this->Points[b]).norm(); }

  Vector3 Normal(const std::array<int, 3>& t) const
  {
    return (this->Points[t[1]] - this->Points[t[0]]).cross(this->Points[t[2]] - this->Points[t[0]]);
  }

  // Not collapsed to a line: twice its area over its longest edge squared
  // (the sine of the triangle's largest angle, about) above 1e-6.
  bool NotFlat(const std::array<int, 3>& t) const
  {
    const double longest = std::max({this->Length(t[0], t[1]), this->Length(t[1], t[2]), this->Length(t[2], t[0])});
    return this->Normal(t).norm() > 1e-6 * longest * longest;
  }

  // 4 sqrt(3) area / sum of squared edges: 1 for an equilateral triangle, 0
  // for a flat one.
  double Quality(const std::array<int, 3>& t) const
  {
    const double squares = (this->Points[t[0]] - this->Points[t[1]]).squaredNorm() +
      (this->Points[t[1]] - this->Points[t[2]]).squaredNorm() + (this->Points[t[2]] - this->Points[t[0]]).squaredNorm();
    return squares > 0 ? 2 * std::sqrt(3.0) * this->Normal(t).norm() / squares : 0;
  }

  // The alive triangles holding edge a-b.
  void EdgeTriangles(int a, int b, std::vector<int>& result) const
  {
    result.clear();
    for (int t : this->PointTriangles[a])
    {
      const auto& tri = this->Triangles[t];
      if (tri[0] == b || tri[1] == b || tri[2] == b)
      {
        result.push_back(t);
      }
    }
  }

  // The corner of t that is neither a nor b.
  int Opposite(int t, int a, int b) const
  {
    for (int v : this->Triangles[t])
    {
      if (v != a && v != b)
      {
        return v;
      }
    }
    return -1;
  }

  // The corners of t in its own order, rotated so that the last is c.
  std::array<int, 3> EndingAt(int t, int c) const
  {
    std::array<int, 3> tri = this->Triangles[t];
    while (tri[2] != c)
    {
      std::rotate(tri.begin(), tri.begin() + 1, tri.end());
    }
    return tri;
  }

  void Neighbours(int v, std::vector<int>& result) const
  {
    result.clear();
    for (int t : this->PointTriangles[v])
    {
      for (int u : this->Triangles[t])
      {
        if (u != v && std::find(result.begin(), result.end(), u) == result.end())
        {
          result.push_back(u);
        }
      }
    }
  }

  int AddTriangle(const std::array<int, 3>& tri, int label)
  {
    const int t = static_cast<int>(this->Triangles.size());
    this->Triangles.push_back(tri);
    this->Labels.push_back(label);
    this->Alive.push_back(1);
    for (int v : tri)
    {
      this->PointTriangles[v].push_back(t);
    }
    return t;
  }

  void RemoveTriangle(int t)
  {
    this->Alive[t] = 0;
    for (int v : this->Triangles[t])
    {
      auto& around = this->PointTriangles[v];
      around.erase(std::remove(around.begin(), around.end(), t), around.end());
    }
  }

  // Replaces corner `from` of t with `to`, keeping the incidence lists.
  void ReplaceCorner(int t, int from, int to)
  {
    for (int& v : this->Triangles[t])
    {
      if (v == from)
      {
        v = to;
      }
    }
    auto& around = this->PointTriangles[from];
    around.erase(std::remove(around.begin(), around.end(), t), around.end());
    this->PointTriangles[to].push_back(t);
  }

  int AddPoint(const Vector3& p, const double* fields, bool feature)
  {
    const int v = static_cast<int>(this->Points.size());
    this->Points.push_back(p);
    this->Fields.insert(this->Fields.end(), fields, fields + this->NumberOfFields);
    this->PointTriangles.emplace_back();
    this->Feature.push_back(feature ? 1 : 0);
    this->Home.push_back(-1);
    return v;
  }

  // Every edge once, as (a, b) with a < b: on a closed, consistently
  // oriented surface each edge runs a -> b in exactly one of its triangles.
  std::vector<std::pair<int, int>> Edges() const
  {
    std::vector<std::pair<int, int>> edges;
    edges.reserve(this->Triangles.size() * 3 / 2);
    for (size_t t = 0; t < this->Triangles.size(); ++t)
    {
      if (!this->Alive[t])
      {
        continue;
      }
      const auto& tri = this->Triangles[t];
      for (int i = 0; i < 3; ++i)
      {
        if (tri[i] < tri[(i + 1) % 3])
        {
          edges.emplace_back(tri[i], tri[(i + 1) % 3]);
        }
      }
    }
    return edges;
  }

  // A triangle with every corner on a border may lie flat in a cap's
  // plane, across the rim: flips and collapses make none.
  bool AllFeature(const std::array<int, 3>& tri) const
  {
    return this->Feature[tri[0]] && this->Feature[tri[1]] && this->Feature[tri[2]];
  }
};

// Splits every edge longer than SplitAbove x its target at its midpoint,
// longest first. Returns the number split.
int SplitLongEdges(WorkingMesh& mesh, const ReferenceSurface& reference)
{
  std::vector<std::pair<double, std::pair<int, int>>> longEdges;
  for (const auto& edge : mesh.Edges())
  {
    const double ratio = mesh.Length(edge.first, edge.second) / mesh.Target(edge.first, edge.second);
    if (ratio > SplitAbove)
    {
      longEdges.push_back({ratio, edge});
    }
  }
  std::sort(longEdges.begin(), longEdges.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<int> triangles;
  std::vector<double> fields(mesh.NumberOfFields);
  int split = 0;
  for (const auto& entry : longEdges)
  {
    const int a = entry.second.first, b = entry.second.second;
    mesh.EdgeTriangles(a, b, triangles);
    if (triangles.size() != 2)
    {
      continue;
    }
    const bool feature = mesh.Labels[triangles[0]] != mesh.Labels[triangles[1]];
    for (int k = 0; k < mesh.NumberOfFields; ++k)
    {
      fields[k] = 0.5 * (mesh.Fields[a * mesh.NumberOfFields + k] + mesh.Fields[b * mesh.NumberOfFields + k]);
    }
    // A midpoint on a border lies on the input already (the border's edges
    // are the input's, or halves of them); one inside a label is put onto it.
    Vector3 midpoint = 0.5 * (mesh.Points[a] + mesh.Points[b]);
    int home = mesh.Home[a] >= 0 ? mesh.Home[a] : mesh.Home[b];
    if (!feature)
    {
      midpoint = reference.Project(mesh.Labels[triangles[0]], midpoint, mesh.Length(a, b), fields.data(), home);
    }
    const int m = mesh.AddPoint(midpoint, fields.data(), feature);
    mesh.Home[m] = home;
    for (int t : triangles)
    {
      // (x, y, c) with x->y the edge in t's own order: (x, m, c) and (m, y, c).
      const int c = mesh.Opposite(t, a, b);
      const int y = mesh.EndingAt(t, c)[1];
      mesh.ReplaceCorner(t, y, m); // t becomes (x, m, c)
      mesh.AddTriangle({m, y, c}, mesh.Labels[t]);
    }
    ++split;
  }
  return split;
}

// Collapses edges shorter than CollapseBelow x their target into one end,
// when that keeps the surface manifold, makes no edge too long and turns no
// triangle over. A point on a border between labels is never removed.
int CollapseShortEdges(WorkingMesh& mesh)
{
  std::vector<std::pair<double, std::pair<int, int>>> shortEdges;
  for (const auto& edge : mesh.Edges())
  {
    const double ratio = mesh.Length(edge.first, edge.second) / mesh.Target(edge.first, edge.second);
    if (ratio < CollapseBelow)
    {
      shortEdges.push_back({ratio, edge});
    }
  }
  std::sort(shortEdges.begin(), shortEdges.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<int> triangles, aroundFrom, aroundTo;
  int collapsed = 0;
  auto tryCollapse = [&](int from, int to) {
    if (mesh.Feature[from])
    {
      return false;
    }
    mesh.EdgeTriangles(from, to, triangles);
    if (triangles.size() != 2)
    {
      return false;
    }
    const int c = mesh.Opposite(triangles[0], from, to), d = mesh.Opposite(triangles[1], from, to);
    // Link condition: from and to share exactly the neighbours c and d.
    mesh.Neighbours(from, aroundFrom);
    mesh.Neighbours(to, aroundTo);
    int shared = 0;
    for (int u : aroundFrom)
    {
      if (std::find(aroundTo.begin(), aroundTo.end(), u) != aroundTo.end())
      {
        ++shared;
      }
    }
    if (shared != 2 || mesh.PointTriangles[c].size() <= 3 || mesh.PointTriangles[d].size() <= 3)
    {
      return false;
    }
    for (int u : aroundFrom)
    {
      if (u != to && mesh.Length(u, to) > SplitAbove * mesh.Target(u, to))
      {
        return false;
      }
    }
    double worstBefore = 1;
    for (int t : mesh.PointTriangles[from])
    {
      worstBefore = std::min(worstBefore, mesh.Quality(mesh.Triangles[t]));
    }
    const double allowed = std::min(MinimumQuality, worstBefore);
    for (int t : mesh.PointTriangles[from])
    {
      if (t == triangles[0] || t == triangles[1])
      {
        continue;
      }
      std::array<int, 3> moved = mesh.Triangles[t];
      const Vector3 before = mesh.Normal(moved);
      for (int& v : moved)
      {
        v = v == from ? to : v;
      }
      const Vector3 after = mesh.Normal(moved);
      if (mesh.AllFeature(moved) || !mesh.NotFlat(moved) || mesh.Quality(moved) < allowed ||
        after.dot(before) < MinimumNormalTurnCosine * after.norm() * before.norm())
      {
        return false;
      }
    }
    mesh.RemoveTriangle(triangles[0]);
    mesh.RemoveTriangle(triangles[1]);
    for (int t : std::vector<int>(mesh.PointTriangles[from]))
    {
      mesh.ReplaceCorner(t, from, to);
    }
    return true;
  };
  for (const auto& entry : shortEdges)
  {
    const int a = entry.second.first, b = entry.second.second;
    if (mesh.PointTriangles[a].empty() || mesh.PointTriangles[b].empty() ||
      mesh.Length(a, b) >= CollapseBelow * mesh.Target(a, b))
    {
      continue;
    }
    if (tryCollapse(a, b) || tryCollapse(b, a))
    {
      ++collapsed;
    }
  }
  return collapsed;
}

// Flips an edge inside one label when that brings the four points' valences
// closer to 6, the edge is nearly flat and neither new triangle turns over.
int FlipTowardRegularValence(WorkingMesh& mesh)
{
  std::vector<int> triangles, around;
  int flipped = 0;
  for (const auto& edge : mesh.Edges())
  {
    const int a = edge.first, b = edge.second;
    mesh.EdgeTriangles(a, b, triangles);
    if (triangles.size() != 2 || mesh.Labels[triangles[0]] != mesh.Labels[triangles[1]])
    {
      continue;
    }
    const int t0 = triangles[0], t1 = triangles[1];
    const int c = mesh.Opposite(t0, a, b), d = mesh.Opposite(t1, a, b);
    if (c == d)
    {
      continue;
    }
    mesh.Neighbours(c, around);
    if (std::find(around.begin(), around.end(), d) != around.end())
    {
      continue; // c-d is an edge already
    }
    auto valence = [&](int v) { return static_cast<int>(mesh.PointTriangles[v].size()); };
    const int va = valence(a), vb = valence(b), vc = valence(c), vd = valence(d);
    if (va <= 3 || vb <= 3)
    {
      continue;
    }
    const int before = std::abs(va - 6) + std::abs(vb - 6) + std::abs(vc - 6) + std::abs(vd - 6);
    const int after = std::abs(va - 7) + std::abs(vb - 7) + std::abs(vc - 5) + std::abs(vd - 5);
    if (after >= before)
    {
      continue;
    }
    const Vector3 n0 = mesh.Normal(mesh.Triangles[t0]), n1 = mesh.Normal(mesh.Triangles[t1]);
    if (n0.dot(n1) < FlatEdgeCosine * n0.norm() * n1.norm())
    {
      continue;
    }
    // t0 holds a->b in its order (a, b, c); the new pair is (a, d, c), (b, c, d).
    const std::array<int, 3> tri = mesh.EndingAt(t0, c);
    const int x = tri[0], y = tri[1];
    const std::array<int, 3> first = {x, d, c}, second = {y, c, d};
    const double allowed =
      std::min(MinimumQuality, std::min(mesh.Quality(mesh.Triangles[t0]), mesh.Quality(mesh.Triangles[t1])));
    if (mesh.AllFeature(first) || mesh.AllFeature(second) || !mesh.NotFlat(first) || !mesh.NotFlat(second) ||
      mesh.Quality(first) < allowed || mesh.Quality(second) < allowed)
    {
      continue;
    }
    const Vector3 sum = n0 + n1;
    const Vector3 m0 = mesh.Normal(first), m1 = mesh.Normal(second);
    if (m0.dot(sum) < MinimumNormalTurnCosine * m0.norm() * sum.norm() ||
      m1.dot(sum) < MinimumNormalTurnCosine * m1.norm() * sum.norm())
    {
      continue;
    }
    const int label = mesh.Labels[t0];
    mesh.RemoveTriangle(t0);
    mesh.RemoveTriangle(t1);
    mesh.AddTriangle(first, label);
    mesh.AddTriangle(second, label);
    ++flipped;
  }
  return flipped;
}

// Moves each point that is not on a border toward the centroid of its
// neighbours within its tangent plane, then back onto the input surface.
void RelaxTangentially(WorkingMesh& mesh, const ReferenceSurface& reference)
{
  std::vector<int> around;
  std::vector<double> fields(mesh.NumberOfFields);
  for (size_t v = 0; v < mesh.Points.size(); ++v)
  {
    const auto& triangles = mesh.PointTriangles[v];
    if (mesh.Feature[v] || triangles.size() < 3)
    {
      continue;
    }
    mesh.Neighbours(static_cast<int>(v), around);
    Vector3 centroid = Vector3::Zero(), normal = Vector3::Zero();
    for (int u : around)
    {
      centroid += mesh.Points[u];
    }
    centroid /= static_cast<double>(around.size());
    for (int t : triangles)
    {
      normal += mesh.Normal(mesh.Triangles[t]);
    }
    if (normal.norm() <= 0)
    {
      continue;
    }
    normal.normalize();
    const Vector3 old = mesh.Points[v];
    const Vector3 tangential = centroid + normal * normal.dot(old - centroid);
    int home = mesh.Home[v];
    const Vector3 projected =
      reference.Project(mesh.Labels[triangles.front()], tangential, 0.5 * mesh.Fields[v * mesh.NumberOfFields], fields.data(), home);
    // A point that would land far from where it was is left there: the
    // nearest part of the input may be another vessel close by.
    if ((projected - tangential).norm() > 0.5 * mesh.Fields[v * mesh.NumberOfFields])
    {
      continue;
    }
    std::vector<Vector3> before;
    double allowed = MinimumQuality;
    for (int t : triangles)
    {
      before.push_back(mesh.Normal(mesh.Triangles[t]));
      allowed = std::min(allowed, mesh.Quality(mesh.Triangles[t]));
    }
    mesh.Points[v] = projected;
    // No triangle may turn far, nor away from the point's normal, nor
    // flatten (one flat before the move has no normal of its own to compare).
    bool folded = false;
    for (size_t i = 0; i < triangles.size() && !folded; ++i)
    {
      const Vector3 after = mesh.Normal(mesh.Triangles[triangles[i]]);
      folded = after.dot(before[i]) < MinimumNormalTurnCosine * after.norm() * before[i].norm() ||
        after.dot(normal) <= 0 || !mesh.NotFlat(mesh.Triangles[triangles[i]]) ||
        mesh.Quality(mesh.Triangles[triangles[i]]) < allowed;
    }
    if (folded)
    {
      mesh.Points[v] = old;
      continue;
    }
    std::copy(fields.begin(), fields.end(), mesh.Fields.begin() + v * mesh.NumberOfFields);
    mesh.Home[v] = home;
  }
}

// Every edge in exactly two triangles, run once each way (closed, manifold
// at its edges and consistently oriented), no triangle with a repeated corner.
bool IsClosedManifold(const WorkingMesh& mesh)
{
  std::unordered_set<int64_t> directed;
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (!mesh.Alive[t])
    {
      continue;
    }
    const auto& tri = mesh.Triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
    {
      return false;
    }
    for (int i = 0; i < 3; ++i)
    {
      const int64_t key = (static_cast<int64_t>(tri[i]) << 32) | tri[(i + 1) % 3];
      if (!directed.insert(key).second)
      {
        return false;
      }
    }
  }
  for (int64_t key : directed)
  {
    const int64_t reverse = ((key & 0xffffffff) << 32) | (key >> 32);
    if (!directed.count(reverse))
    {
      return false;
    }
  }
  return true;
}

} // namespace

RemeshedSurface RemeshToEdgeLength(vtkPolyData* surface, const std::vector<int>& boundaryIds,
  const std::vector<double>& maximumEdgeLength, const std::vector<std::vector<double>>& pointFields)
{
  RemeshedSurface result;
  const vtkIdType numberOfPoints = surface->GetNumberOfPoints();
  const vtkIdType numberOfCells = surface->GetNumberOfCells();
  WorkingMesh mesh;
  mesh.NumberOfFields = 1 + static_cast<int>(pointFields.size());
  mesh.Points.resize(numberOfPoints);
  mesh.Fields.resize(numberOfPoints * mesh.NumberOfFields);
  mesh.PointTriangles.resize(numberOfPoints);
  mesh.Feature.assign(numberOfPoints, 0);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    surface->GetPoint(v, mesh.Points[v].data());
    mesh.Fields[v * mesh.NumberOfFields] = maximumEdgeLength[v];
    for (size_t k = 0; k < pointFields.size(); ++k)
    {
      mesh.Fields[v * mesh.NumberOfFields + 1 + k] = pointFields[k][v];
    }
  }
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    surface->GetCellPoints(c, npts, pts);
    if (npts != 3)
    {
      return result;
    }
    mesh.AddTriangle({static_cast<int>(pts[0]), static_cast<int>(pts[1]), static_cast<int>(pts[2])}, boundaryIds[c]);
  }
  if (!IsClosedManifold(mesh))
  {
    return result;
  }
  // Points where two labels meet.
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    for (int t : mesh.PointTriangles[v])
    {
      if (mesh.Labels[t] != mesh.Labels[mesh.PointTriangles[v].front()])
      {
        mesh.Feature[v] = 1;
      }
    }
  }
  const std::vector<double> referenceFields(mesh.Fields);
  const ReferenceSurface reference(surface, boundaryIds, mesh.NumberOfFields, referenceFields);
  mesh.Home.assign(numberOfPoints, -1);
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    if (!mesh.Feature[v] && !mesh.PointTriangles[v].empty())
    {
      mesh.Home[v] = reference.TriangleAt(static_cast<int>(v), mesh.Labels[mesh.PointTriangles[v].front()]);
    }
  }

  // The slivers first: halve until no edge is long (each pass halves).
  for (int pass = 0; pass < 20 && SplitLongEdges(mesh, reference) > 0; ++pass)
  {
  }
  for (int iteration = 0; iteration < Iterations; ++iteration)
  {
    SplitLongEdges(mesh, reference);
    CollapseShortEdges(mesh);
    FlipTowardRegularValence(mesh);
    RelaxTangentially(mesh, reference);
  }
  // Smoothing and flips may have stretched a few edges again.
  SplitLongEdges(mesh, reference);
  if (!IsClosedManifold(mesh))
  {
    return result;
  }

  // Compact: only points in use, in order.
  std::vector<int> newId(mesh.Points.size(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  result.PointFields.assign(pointFields.size(), {});
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> labels;
  labels->SetName(BoundaryIdArrayName);
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (!mesh.Alive[t])
    {
      continue;
    }
    vtkIdType ids[3];
    for (int i = 0; i < 3; ++i)
    {
      const int v = mesh.Triangles[t][i];
      if (newId[v] < 0)
      {
        newId[v] = static_cast<int>(points->InsertNextPoint(mesh.Points[v].data()));
        for (size_t k = 0; k < pointFields.size(); ++k)
        {
          result.PointFields[k].push_back(mesh.Fields[v * mesh.NumberOfFields + 1 + k]);
        }
      }
      ids[i] = newId[v];
    }
    polys->InsertNextCell(3, ids);
    labels->InsertNextValue(mesh.Labels[t]);
    result.BoundaryIds.push_back(mesh.Labels[t]);
  }
  result.Surface = vtkSmartPointer<vtkPolyData>::New();
  result.Surface->SetPoints(points);
  result.Surface->SetPolys(polys);
  result.Surface->GetCellData()->AddArray(labels);
  return result;
}

} // namespace fc
