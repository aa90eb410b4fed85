#include "BranchingPhantoms.h"

#include "Errors.h"
#include "SweptTube.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkClipPolyData.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

namespace fc {

namespace {

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double t = std::min(1.0, std::max(0.0, (p - a).dot(ab) / ab.squaredNorm()));
  return (p - (a + t * ab)).norm();
}

// Polynomial smooth minimum (blend width k): equals min(a, b) once they
// differ by more than k, with a rounded fillet in between.
double SmoothMin(double a, double b, double k)
{
  const double h = std::max(k - std::fabs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

// A flat end of the phantom: the cap plane and its outward normal.
struct TubeEnd {
  Eigen::Vector3d Center, Normal;
  double Radius;
};

class BranchImplicit {
public:
  BranchImplicit(const std::vector<BranchSegment>& segments, const std::vector<bool>& freeStart,
    const std::vector<bool>& freeEnd, double blend)
    : Blend(blend)
  {
    // Free ends run on past the cap plane so that the clip cuts a clean cylinder.
    for (size_t i = 0; i < segments.size(); ++i)
    {
      BranchSegment s = segments[i];
      const Eigen::Vector3d d = (s.End - s.Start).normalized();
      if (freeStart[i])
      {
        s.Start -= 1.5 * s.Radius * d;
      }
      if (freeEnd[i])
      {
        s.End += 1.5 * s.Radius * d;
      }
      this->Extended.push_back(s);
    }
  }
  double operator()(const Eigen::Vector3d& p) const
  {
    double f = 0;
    for (size_t i = 0; i < this->Extended.size(); ++i)
    {
      const BranchSegment& s = this->Extended[i];
      const double fi = DistanceToSegment(p, s.Start, s.End) - s.Radius;
      f = i == 0 ? fi : SmoothMin(f, fi, this->Blend);
    }
    return f;
  }
  Eigen::Vector3d Gradient(const Eigen::Vector3d& p, double h) const
  {
    Eigen::Vector3d g;
    for (int k = 0; k < 3; ++k)
    {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[k] = h;
      g[k] = ((*this)(p + e) - (*this)(p - e)) / (2 * h);
    }
    return g;
  }
  // Newton steps along the gradient onto the zero level.
  Eigen::Vector3d Project(Eigen::Vector3d p, double h) const
  {
    for (int iteration = 0; iteration < 3; ++iteration)
    {
      const double f = (*this)(p);
      const Eigen::Vector3d g = this->Gradient(p, h);
      const double g2 = g.squaredNorm();
      if (g2 < 1e-12)
      {
        break;
      }
      p -= f * g / g2;
    }
    return p;
  }
  std::vector<BranchSegment> Extended;
  double Blend;
};

vtkSmartPointer<vtkPolyData> ContourImplicit(const BranchImplicit& implicit, double spacing)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (const BranchSegment& s : implicit.Extended)
  {
    const double margin = s.Radius + implicit.Blend + 3 * spacing;
    lo = lo.cwiseMin(s.Start.cwiseMin(s.End) - Eigen::Vector3d::Constant(margin));
    hi = hi.cwiseMax(s.Start.cwiseMax(s.End) + Eigen::Vector3d::Constant(margin));
  }
  int dims[3];
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = static_cast<int>(std::ceil((hi[k] - lo[k]) / spacing)) + 1;
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  image->SetOrigin(lo.data());
  image->SetSpacing(spacing, spacing, spacing);
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  values->SetNumberOfValues(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  vtkIdType index = 0;
  for (int z = 0; z < dims[2]; ++z)
  {
    for (int y = 0; y < dims[1]; ++y)
    {
      for (int x = 0; x < dims[0]; ++x)
      {
        values->SetValue(index++, implicit(lo + spacing * Eigen::Vector3d(x, y, z)));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(contour->GetOutput());
  return surface;
}

struct TriangleMesh {
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<vtkIdType, 3>> Triangles;
};

TriangleMesh ToTriangleMesh(vtkPolyData* input)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  vtkPolyData* surface = clean->GetOutput();
  TriangleMesh mesh;
  mesh.Points.resize(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    surface->GetPoint(i, mesh.Points[i].data());
  }
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = surface->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(npts, pts))
  {
    if (npts == 3 && pts[0] != pts[1] && pts[1] != pts[2] && pts[0] != pts[2])
    {
      mesh.Triangles.push_back({pts[0], pts[1], pts[2]});
    }
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const TriangleMesh& mesh)
{
  return phantom_detail::MakeTaggedSurface(mesh.Points, mesh.Triangles, std::vector<int>(mesh.Triangles.size(), 0));
}

// Tangential Laplacian relaxation, each step followed by a projection back
// onto the implicit surface: evens out the flying-edges triangles while the
// wall stays on the analytic surface.
void RelaxOntoImplicit(TriangleMesh& mesh, const BranchImplicit& implicit, double h, int iterations)
{
  std::vector<std::set<vtkIdType>> neighbours(mesh.Points.size());
  for (const auto& t : mesh.Triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      neighbours[t[i]].insert(t[(i + 1) % 3]);
      neighbours[t[i]].insert(t[(i + 2) % 3]);
    }
  }
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    std::vector<Eigen::Vector3d> moved(mesh.Points);
    for (size_t v = 0; v < mesh.Points.size(); ++v)
    {
      if (neighbours[v].empty())
      {
        continue;
      }
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (vtkIdType w : neighbours[v])
      {
        centroid += mesh.Points[w];
      }
      centroid /= static_cast<double>(neighbours[v].size());
      const Eigen::Vector3d n = implicit.Gradient(mesh.Points[v], h).normalized();
      Eigen::Vector3d step = centroid - mesh.Points[v];
      step -= step.dot(n) * n;
      moved[v] = implicit.Project(mesh.Points[v] + 0.5 * step, h);
    }
    mesh.Points.swap(moved);
  }
}

} // namespace

Phantom MakeBranchingPhantom(const std::string& name, const std::vector<BranchSegment>& segments,
  double blendRadius, int resolution)
{
  using namespace phantom_detail;
  if (segments.empty())
  {
    throw InputError("MakeBranchingPhantom: no segments");
  }
  if (resolution < 8)
  {
    throw InputError("phantom resolution " + std::to_string(resolution) + " is too small: use at least 8 points around the tube");
  }
  double minRadius = 1e300;
  for (const BranchSegment& s : segments)
  {
    if (!(s.Radius > 0) || !((s.End - s.Start).norm() > 2 * s.Radius))
    {
      throw InputError("MakeBranchingPhantom: every segment needs a positive radius and a length above its diameter");
    }
    minRadius = std::min(minRadius, s.Radius);
  }
  if (!(blendRadius > 0))
  {
    throw InputError("MakeBranchingPhantom: blendRadius must be positive");
  }
  // Free ends: the inlet, and segment ends from which nothing continues.
  const size_t n = segments.size();
  std::vector<bool> freeStart(n, false), freeEnd(n, true);
  freeStart[0] = true;
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = 0; j < n; ++j)
    {
      if ((segments[j].Start - segments[i].End).norm() < 1e-9)
      {
        freeEnd[i] = false;
      }
    }
  }
  std::vector<TubeEnd> ends;
  ends.push_back({segments[0].Start, -(segments[0].End - segments[0].Start).normalized(), segments[0].Radius});
  for (size_t i = 0; i < n; ++i)
  {
    if (freeEnd[i])
    {
      ends.push_back({segments[i].End, (segments[i].End - segments[i].Start).normalized(), segments[i].Radius});
    }
  }
  if (ends.size() < 2)
  {
    throw InputError("MakeBranchingPhantom: the segments have no outlet");
  }

  const BranchImplicit implicit(segments, freeStart, freeEnd, blendRadius);
  // Contour at about the wanted edge length: the relaxation below projects
  // every vertex onto the exact implicit surface, so the grid only needs to
  // resolve the topology (the blend fillet spans a few cells).
  // resolution counts points around the inlet; the thinnest branch keeps at
  // least 24.
  const double edge = std::min(2 * M_PI * segments[0].Radius / resolution, 2 * M_PI * minRadius / 24);
  const double spacing = std::min(edge, 0.75 * blendRadius);
  const double h = 1e-4 * minRadius;
  vtkSmartPointer<vtkPolyData> iso = ContourImplicit(implicit, spacing);

  TriangleMesh mesh = ToTriangleMesh(iso);
  RelaxOntoImplicit(mesh, implicit, h, 20);

  // Keep vertices away from the cap planes so that clipping leaves no slivers;
  // near an end the wall is a cylinder, so an axial shift keeps it exact.
  const double clearance = 0.35 * edge;
  for (Eigen::Vector3d& p : mesh.Points)
  {
    for (const TubeEnd& end : ends)
    {
      const double d = (p - end.Center).dot(end.Normal);
      const double radial = ((p - end.Center) - d * end.Normal).norm();
      if (std::fabs(d) < clearance && radial < 1.5 * end.Radius)
      {
        p += ((d >= 0 ? clearance : -clearance) - d) * end.Normal;
      }
    }
  }

  // Cut every end flat.
  vtkSmartPointer<vtkPolyData> clipped = ToPolyData(mesh);
  for (const TubeEnd& end : ends)
  {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(end.Center.data());
    plane->SetNormal(end.Normal.data());
    vtkNew<vtkClipPolyData> clip;
    clip->SetInputData(clipped);
    clip->SetClipFunction(plane);
    clip->InsideOutOn();
    clip->Update();
    clipped = vtkSmartPointer<vtkPolyData>::New();
    clipped->DeepCopy(clip->GetOutput());
  }
  mesh = ToTriangleMesh(clipped);

  // Orient the wall outward: compare with the implicit gradient.
  double agreement = 0;
  for (const auto& t : mesh.Triangles)
  {
    const Eigen::Vector3d c = (mesh.Points[t[0]] + mesh.Points[t[1]] + mesh.Points[t[2]]) / 3.0;
    const Eigen::Vector3d normal = (mesh.Points[t[1]] - mesh.Points[t[0]]).cross(mesh.Points[t[2]] - mesh.Points[t[0]]);
    agreement += normal.dot(implicit.Gradient(c, h));
  }
  if (agreement < 0)
  {
    for (auto& t : mesh.Triangles)
    {
      std::swap(t[1], t[2]);
    }
  }

  // Boundary loops left by the clips, one per end.
  std::set<std::pair<vtkIdType, vtkIdType>> directed;
  for (const auto& t : mesh.Triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      directed.insert({t[i], t[(i + 1) % 3]});
    }
  }
  std::map<vtkIdType, vtkIdType> nextOnBoundary;
  for (const auto& e : directed)
  {
    if (!directed.count({e.second, e.first}))
    {
      nextOnBoundary[e.first] = e.second;
    }
  }
  std::vector<int> boundaryIds(mesh.Triangles.size(), WallId);
  std::vector<bool> capped(ends.size(), false);
  while (!nextOnBoundary.empty())
  {
    std::vector<vtkIdType> loop;
    vtkIdType v = nextOnBoundary.begin()->first;
    while (nextOnBoundary.count(v))
    {
      loop.push_back(v);
      const vtkIdType next = nextOnBoundary[v];
      nextOnBoundary.erase(v);
      v = next;
    }
    // The end whose plane holds the loop.
    size_t best = 0;
    double bestDistance = 1e300;
    for (size_t e = 0; e < ends.size(); ++e)
    {
      double worst = 0;
      for (vtkIdType p : loop)
      {
        worst = std::max(worst, std::fabs((mesh.Points[p] - ends[e].Center).dot(ends[e].Normal)) +
          std::max(0.0, (mesh.Points[p] - ends[e].Center).norm() - 2 * ends[e].Radius));
      }
      if (worst < bestDistance)
      {
        bestDistance = worst;
        best = e;
      }
    }
    const TubeEnd& end = ends[best];
    if (bestDistance > 1e-6 * end.Radius || capped[best] || loop.size() < 3)
    {
      throw ComputeError("MakeBranchingPhantom " + name + ": clipping left an unexpected open boundary near " +
        FormatPoint(mesh.Points[loop[0]].data()) + " (branches too close to an end plane?)");
    }
    capped[best] = true;
    const Eigen::Vector3d u = end.Normal.unitOrthogonal();
    const Eigen::Vector3d w = end.Normal.cross(u);
    std::vector<double> angles;
    double meanRadius = 0, turning = 0;
    for (vtkIdType p : loop)
    {
      const Eigen::Vector3d r = mesh.Points[p] - end.Center;
      angles.push_back(std::atan2(r.dot(w), r.dot(u)));
      meanRadius += r.norm() / loop.size();
    }
    for (size_t i = 0; i < angles.size(); ++i)
    {
      turning += std::remainder(angles[(i + 1) % angles.size()] - angles[i], 2 * M_PI);
    }
    if (turning < 0)
    {
      std::reverse(loop.begin(), loop.end());
      std::reverse(angles.begin(), angles.end());
    }
    MeshDiscCap(end.Center, u, w, meanRadius, 2 * M_PI * meanRadius / loop.size(), loop, angles, false,
      mesh.Points, mesh.Triangles);
    boundaryIds.resize(mesh.Triangles.size(), InletId + static_cast<int>(best));
  }
  for (size_t e = 0; e < ends.size(); ++e)
  {
    if (!capped[e])
    {
      throw ComputeError("MakeBranchingPhantom " + name + ": end " + std::to_string(e) + " was not cut open");
    }
  }

  Phantom phantom;
  phantom.Name = name;
  phantom.NominalRadius = segments[0].Radius;
  phantom.Capped.Surface = MakeTaggedSurface(mesh.Points, mesh.Triangles, boundaryIds);
  for (const BranchSegment& s : segments)
  {
    const double length = (s.End - s.Start).norm();
    const int samples = std::max(2, static_cast<int>(std::ceil(length / (0.005 * s.Radius))));
    std::vector<Eigen::Vector3d> line;
    for (int i = 0; i <= samples; ++i)
    {
      line.push_back(s.Start + (s.End - s.Start) * (static_cast<double>(i) / samples));
    }
    phantom.TrueCenterline.push_back(line);
    phantom.TrueRadius.push_back(std::vector<double>(line.size(), s.Radius));
  }
  std::vector<Eigen::Vector3d> normals, centers;
  for (const TubeEnd& end : ends)
  {
    normals.push_back(end.Normal);
    centers.push_back(end.Center);
  }
  FinishPhantom(phantom, normals, centers);
  return phantom;
}

Phantom MakeYBifurcation(double parentRadius, double daughterRadius, double angle, double parentLength,
  double daughterLength, int resolution)
{
  if (!(angle > 0 && angle < M_PI))
  {
    throw InputError("MakeYBifurcation: angle between the daughters must be in (0, pi)");
  }
  const Eigen::Vector3d junction(0, 0, parentLength);
  const Eigen::Vector3d d1(std::sin(angle / 2), 0, std::cos(angle / 2));
  const Eigen::Vector3d d2(-std::sin(angle / 2), 0, std::cos(angle / 2));
  std::vector<BranchSegment> segments = {
    {Eigen::Vector3d::Zero(), junction, parentRadius},
    {junction, junction + daughterLength * d1, daughterRadius},
    {junction, junction + daughterLength * d2, daughterRadius},
  };
  return MakeBranchingPhantom("Y bifurcation", segments, 0.3 * std::min(parentRadius, daughterRadius), resolution);
}

Phantom MakeTrifurcation(double parentRadius, const std::vector<double>& daughterRadii, double parentLength,
  double daughterLength, int resolution)
{
  if (daughterRadii.size() != 3)
  {
    throw InputError("MakeTrifurcation: three daughter radii are needed");
  }
  const Eigen::Vector3d junction(0, 0, parentLength);
  std::vector<BranchSegment> segments = {{Eigen::Vector3d::Zero(), junction, parentRadius}};
  const double polar = 40.0 * M_PI / 180.0;
  double smallest = parentRadius;
  for (int k = 0; k < 3; ++k)
  {
    const double azimuth = 2 * M_PI * k / 3;
    const Eigen::Vector3d d(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
    segments.push_back({junction, junction + daughterLength * d, daughterRadii[k]});
    smallest = std::min(smallest, daughterRadii[k]);
  }
  return MakeBranchingPhantom("trifurcation", segments, 0.3 * smallest, resolution);
}

} // namespace fc
