#include "SweptTube.h"

#include "Errors.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>

namespace fc {

namespace phantom_detail {

namespace {
constexpr double TwoPi = 2.0 * M_PI;

// Angles unwrapped to increase monotonically from start, one turn in all.
std::vector<double> UnwrapFrom(const std::vector<double>& angles, size_t start, double reference)
{
  std::vector<double> unwrapped(angles.size());
  double previous = reference;
  for (size_t k = 0; k < angles.size(); ++k)
  {
    double a = angles[(start + k) % angles.size()];
    if (k == 0)
    {
      // Nearest representative of a to the reference angle.
      a = reference + std::remainder(a - reference, TwoPi);
    }
    else
    {
      a = previous + std::fmod(std::fmod(a - previous, TwoPi) + TwoPi, TwoPi);
    }
    unwrapped[k] = a;
    previous = a;
  }
  return unwrapped;
}
} // namespace

void ZipRings(const std::vector<vtkIdType>& ringA, const std::vector<double>& anglesA,
  const std::vector<vtkIdType>& ringB, const std::vector<double>& anglesB, bool flip,
  std::vector<std::array<vtkIdType, 3>>& triangles)
{
  const size_t nA = ringA.size(), nB = ringB.size();
  auto add = [&](vtkIdType a, vtkIdType b, vtkIdType c) {
    if (flip)
    {
      triangles.push_back({a, c, b});
    }
    else
    {
      triangles.push_back({a, b, c});
    }
  };
  const std::vector<double> a = UnwrapFrom(anglesA, 0, anglesA[0]);
  // Start ring B at the point angularly nearest to A's first point.
  size_t startB = 0;
  double bestGap = TwoPi;
  for (size_t j = 0; j < nB; ++j)
  {
    const double gap = std::fabs(std::remainder(anglesB[j] - anglesA[0], TwoPi));
    if (gap < bestGap)
    {
      bestGap = gap;
      startB = j;
    }
  }
  const std::vector<double> b = UnwrapFrom(anglesB, startB, anglesA[0]);
  const size_t stepsB = nB > 1 ? nB : 0;
  size_t ia = 0, ib = 0;
  while (ia < nA || ib < stepsB)
  {
    const vtkIdType pa = ringA[ia % nA];
    const vtkIdType pb = ringB[(startB + ib) % nB];
    bool advanceA;
    if (ia == nA)
    {
      advanceA = false;
    }
    else if (ib == stepsB)
    {
      advanceA = true;
    }
    else
    {
      const double nextA = ia + 1 < nA ? a[ia + 1] : a[0] + TwoPi;
      const double nextB = ib + 1 < nB ? b[ib + 1] : b[0] + TwoPi;
      advanceA = nextA <= nextB;
    }
    if (advanceA)
    {
      add(pa, ringA[(ia + 1) % nA], pb);
      ++ia;
    }
    else
    {
      add(pa, ringB[(startB + ib + 1) % nB], pb);
      ++ib;
    }
  }
}

void MeshDiscCap(const Eigen::Vector3d& center, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
  double radius, double edgeLength, const std::vector<vtkIdType>& boundaryRing,
  const std::vector<double>& boundaryAngles, bool flip, std::vector<Eigen::Vector3d>& points,
  std::vector<std::array<vtkIdType, 3>>& triangles)
{
  const int rings = std::max(1, static_cast<int>(std::lround(radius / edgeLength)));
  std::vector<vtkIdType> outer = boundaryRing;
  std::vector<double> outerAngles = boundaryAngles;
  const double outerCount = static_cast<double>(boundaryRing.size());
  for (int k = rings - 1; k >= 0; --k)
  {
    std::vector<vtkIdType> inner;
    std::vector<double> innerAngles;
    if (k == 0)
    {
      inner.push_back(static_cast<vtkIdType>(points.size()));
      innerAngles.push_back(0);
      points.push_back(center);
    }
    else
    {
      const double rho = radius * k / rings;
      const int count = std::max(6, static_cast<int>(std::lround(outerCount * k / rings)));
      // Stagger consecutive rings so that the band triangles are close to equilateral.
      const double offset = (outerAngles.size() > 1 ? outerAngles[0] : 0) + M_PI / count;
      for (int j = 0; j < count; ++j)
      {
        const double angle = offset + TwoPi * j / count;
        inner.push_back(static_cast<vtkIdType>(points.size()));
        innerAngles.push_back(angle);
        points.push_back(center + rho * (std::cos(angle) * u + std::sin(angle) * v));
      }
    }
    ZipRings(outer, outerAngles, inner, innerAngles, flip, triangles);
    outer.swap(inner);
    outerAngles.swap(innerAngles);
  }
}

vtkSmartPointer<vtkPolyData> MakeTaggedSurface(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<vtkIdType, 3>>& triangles, const std::vector<int>& boundaryIds)
{
  vtkNew<vtkPoints> vtkpoints;
  vtkpoints->SetDataTypeToDouble();
  vtkpoints->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    vtkpoints->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(triangles.size()), 3 * static_cast<vtkIdType>(triangles.size()));
  for (const auto& t : triangles)
  {
    polys->InsertNextCell(3, t.data());
  }
  vtkNew<vtkIntArray> ids;
  ids->SetName(BoundaryIdArrayName);
  ids->SetNumberOfValues(static_cast<vtkIdType>(boundaryIds.size()));
  for (size_t i = 0; i < boundaryIds.size(); ++i)
  {
    ids->SetValue(static_cast<vtkIdType>(i), boundaryIds[i]);
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(vtkpoints);
  surface->SetPolys(polys);
  surface->GetCellData()->AddArray(ids);
  return surface;
}

void FinishPhantom(Phantom& phantom, const std::vector<Eigen::Vector3d>& capNormals,
  const std::vector<Eigen::Vector3d>& capCenters)
{
  vtkPolyData* surface = phantom.Capped.Surface;
  vtkIntArray* ids = vtkIntArray::SafeDownCast(surface->GetCellData()->GetArray(BoundaryIdArrayName));
  const size_t caps = capNormals.size();
  std::vector<double> area(caps, 0);
  std::vector<Eigen::Vector3d> moment(caps, Eigen::Vector3d::Zero());
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = surface->GetPolys();
  polys->InitTraversal();
  for (vtkIdType c = 0; polys->GetNextCell(npts, pts); ++c)
  {
    const int id = ids->GetValue(c);
    if (id == WallId)
    {
      continue;
    }
    const size_t k = static_cast<size_t>(id - InletId);
    Eigen::Vector3d p[3];
    for (int i = 0; i < 3; ++i)
    {
      surface->GetPoint(pts[i], p[i].data());
    }
    const double a = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    area[k] += a;
    moment[k] += a * (p[0] + p[1] + p[2]) / 3.0;
  }
  phantom.Capped.Boundaries.clear();
  phantom.Endpoints.clear();
  for (size_t k = 0; k < caps; ++k)
  {
    Boundary boundary;
    boundary.Id = InletId + static_cast<int>(k);
    boundary.Name = k == 0 ? std::string("inlet") : "outlet " + std::to_string(k);
    boundary.Center = area[k] > 0 ? Eigen::Vector3d(moment[k] / area[k]) : capCenters[k];
    boundary.Normal = capNormals[k].normalized();
    boundary.Area = area[k];
    boundary.Radius = std::sqrt(area[k] / M_PI);
    boundary.RequestedPoint = capCenters[k];
    phantom.Capped.Boundaries.push_back(boundary);
    phantom.Endpoints.push_back(capCenters[k]);
  }
  phantom.ClosedSurface = vtkSmartPointer<vtkPolyData>::New();
  phantom.ClosedSurface->DeepCopy(surface);
  phantom.ClosedSurface->GetCellData()->RemoveArray(BoundaryIdArrayName);
}

} // namespace phantom_detail

Phantom SweepTube(const std::string& name, const SweepPath& path, int resolution)
{
  using namespace phantom_detail;
  if (resolution < 8)
  {
    throw InputError("phantom resolution " + std::to_string(resolution) + " is too small: use at least 8 points around the tube");
  }
  if (!(path.Length > 0) || !(path.NominalRadius > 0))
  {
    throw InputError("phantom " + name + ": length and radius must be positive");
  }
  const double L = path.Length;

  // Dense samples: the true centerline and a rotation-minimising frame
  // (double reflection, Wang et al. 2008).
  const int dense = std::max(2, static_cast<int>(std::ceil(L / (0.005 * path.NominalRadius)))) ;
  const double ds = L / dense;
  std::vector<Eigen::Vector3d> centers(dense + 1), normals(dense + 1);
  std::vector<double> radii(dense + 1), ringCoordinate(dense + 1, 0);
  Eigen::Vector3d t0 = path.Tangent(0).normalized();
  Eigen::Vector3d n0 = path.InitialNormal - path.InitialNormal.dot(t0) * t0;
  if (n0.norm() < 1e-9)
  {
    n0 = t0.unitOrthogonal();
  }
  n0.normalize();
  for (int k = 0; k <= dense; ++k)
  {
    const double s = k * ds;
    centers[k] = path.Position(s);
    radii[k] = path.Radius(s);
    if (k == 0)
    {
      normals[k] = n0;
      continue;
    }
    const Eigen::Vector3d tPrev = path.Tangent(s - ds).normalized();
    const Eigen::Vector3d t = path.Tangent(s).normalized();
    const Eigen::Vector3d v1 = centers[k] - centers[k - 1];
    const double c1 = v1.squaredNorm();
    Eigen::Vector3d rL = normals[k - 1] - (2.0 / c1) * v1.dot(normals[k - 1]) * v1;
    Eigen::Vector3d tL = tPrev - (2.0 / c1) * v1.dot(tPrev) * v1;
    const Eigen::Vector3d v2 = t - tL;
    const double c2 = v2.squaredNorm();
    Eigen::Vector3d r = c2 > 1e-30 ? Eigen::Vector3d(rL - (2.0 / c2) * v2.dot(rL) * v2) : rL;
    r -= r.dot(t) * t;
    normals[k] = r.normalized();
    // Ring coordinate: integral of ds / (axial ring spacing), spacing = sqrt(3)/2 of the circumferential edge.
    const double spacingPrev = std::sqrt(3.0) / 2.0 * 2 * M_PI * radii[k - 1] / resolution;
    const double spacing = std::sqrt(3.0) / 2.0 * 2 * M_PI * radii[k] / resolution;
    ringCoordinate[k] = ringCoordinate[k - 1] + 0.5 * ds * (1 / spacingPrev + 1 / spacing);
  }
  const int rings = std::max(1, static_cast<int>(std::lround(ringCoordinate[dense])));

  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<vtkIdType, 3>> triangles;
  std::vector<std::vector<vtkIdType>> ringIds(rings + 1);
  std::vector<std::vector<double>> ringAngles(rings + 1);
  std::vector<Eigen::Vector3d> ringCenter(rings + 1), ringNormal(rings + 1), ringBinormal(rings + 1);
  std::vector<double> ringRadius(rings + 1);
  int k = 0;
  for (int i = 0; i <= rings; ++i)
  {
    // Arc length where the ring coordinate reaches i (scaled to land on L).
    const double target = ringCoordinate[dense] * i / rings;
    while (k + 1 < dense && ringCoordinate[k + 1] < target)
    {
      ++k;
    }
    double s;
    if (i == 0)
    {
      s = 0;
    }
    else if (i == rings)
    {
      s = L;
    }
    else
    {
      const double span = ringCoordinate[k + 1] - ringCoordinate[k];
      const double f = span > 0 ? (target - ringCoordinate[k]) / span : 0;
      s = (k + std::min(1.0, std::max(0.0, f))) * ds;
    }
    const int kk = std::min(dense - 1, static_cast<int>(s / ds));
    const double f = std::min(1.0, std::max(0.0, s / ds - kk));
    const Eigen::Vector3d t = path.Tangent(s).normalized();
    Eigen::Vector3d n = (1 - f) * normals[kk] + f * normals[kk + 1];
    n -= n.dot(t) * t;
    n.normalize();
    const Eigen::Vector3d b = t.cross(n);
    const Eigen::Vector3d c = path.Position(s);
    const double r = path.Radius(s);
    ringCenter[i] = c;
    ringNormal[i] = n;
    ringBinormal[i] = b;
    ringRadius[i] = r;
    for (int j = 0; j < resolution; ++j)
    {
      const double angle = 2 * M_PI * (j + 0.5 * (i % 2)) / resolution;
      ringIds[i].push_back(static_cast<vtkIdType>(points.size()));
      ringAngles[i].push_back(angle);
      points.push_back(c + r * (std::cos(angle) * n + std::sin(angle) * b));
    }
  }
  for (int i = 0; i < rings; ++i)
  {
    ZipRings(ringIds[i], ringAngles[i], ringIds[i + 1], ringAngles[i + 1], false, triangles);
  }
  std::vector<int> boundaryIds(triangles.size(), WallId);

  MeshDiscCap(ringCenter[0], ringNormal[0], ringBinormal[0], ringRadius[0], 2 * M_PI * ringRadius[0] / resolution,
    ringIds[0], ringAngles[0], true, points, triangles);
  boundaryIds.resize(triangles.size(), InletId);
  MeshDiscCap(ringCenter[rings], ringNormal[rings], ringBinormal[rings], ringRadius[rings],
    2 * M_PI * ringRadius[rings] / resolution, ringIds[rings], ringAngles[rings], false, points, triangles);
  boundaryIds.resize(triangles.size(), FirstOutletId);

  Phantom phantom;
  phantom.Name = name;
  phantom.NominalRadius = path.NominalRadius;
  phantom.Capped.Surface = MakeTaggedSurface(points, triangles, boundaryIds);
  phantom.TrueCenterline.push_back(centers);
  phantom.TrueRadius.push_back(radii);
  FinishPhantom(phantom, {-path.Tangent(0).normalized(), path.Tangent(L).normalized()}, {ringCenter[0], ringCenter[rings]});
  return phantom;
}

} // namespace fc
