// Issue 13, items 1 and 2, at the boundary stage (fast, no mesh): ends that
// are already flat are used as they are, ends with warped rims are trimmed.
//  - Marching-cubes tubes and branches whose ends are grid-aligned planes
//    (oblique to the axis when the grid is turned, chamfered at the rim, with
//    and without wall noise, two grid spacings): CutAndCapBoundaries keeps
//    every flat face as the cap (its points on the end plane, the volume
//    unchanged: nothing cut away), with the endpoint at the end centre or at
//    the rim; FindClosedSurfaceEnds puts each endpoint on a flat face.
//  - Open surfaces with tilted, warped and saw-tooth rims: every cap is
//    planar and crosses no wall triangle; a planar (tilted) rim is capped as
//    it is, a warped one trimmed back less than one radius.
//  - Decimated flat-ended vessels (a tube, a trunk with side branches), and a
//    tube whose wall is one ring of slivers 20 radii long between finely
//    triangulated end faces: every flat end is kept as the cap, nothing cut
//    away.
//  - CapCrossesWall itself on two triangles that cross and two that do not.
#include "BoundaryCutter.h"
#include "BranchingPhantoms.h"
#include "CappedSurfaceChecks.h"
#include "InputPhantoms.h"
#include "MarchingCubesPhantoms.h"
#include "OpenEndPhantoms.h"
#include "RimTrim.h"
#include "TubePhantoms.h"
#include "VesselEnds.h"

#include <vtkCellData.h>

#include <cstring>
#include <functional>
#include <string>

namespace {

fc::Phantom MakeSource(const std::string& shape)
{
  if (shape == "straight") return fc::MakeStraightTube(1.0, 8.0, 24);
  if (shape == "torus") return fc::MakeTorusTube(1.0, 4.0, M_PI, 24);
  if (shape == "stenosis") return fc::MakeStenosisTube(1.0, 10.0, 0.7, 4.0, 24);
  if (shape == "y") return fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 5.0, 5.0, 24);
  return fc::MakeTrifurcation(1.0, { 0.8, 0.6, 0.5 }, 5.0, 5.0, 24);
}

fc::MarchingCubesPhantom MakeVessel(const std::string& shape, double spacing, double angle, double noise)
{
  fc::MarchingCubesOptions options;
  options.Spacing = spacing;
  options.Rotation = fc::RotationDegrees(angle, Eigen::Vector3d(0.3, 1.0, 0.2));
  options.NoiseSigma = noise;
  options.Seed = 5;
  return fc::MakeMarchingCubesPhantom(MakeSource(shape), options);
}

// Largest distance of a point of boundary id's triangles from plane (p, n).
double CapDistanceFromPlane(const fc::TriangleMesh& mesh, int id, const Eigen::Vector3d& p, const Eigen::Vector3d& n)
{
  double worst = 0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (mesh.Labels[t] != id) continue;
    for (int v : mesh.Triangles[t]) worst = std::max(worst, std::fabs((mesh.Points[v] - p).dot(n)));
  }
  return worst;
}

int FlatEnds(const std::string& shape, double spacing, double angle, double noise, bool atRim)
{
  const fc::MarchingCubesPhantom mc = MakeVessel(shape, spacing, angle, noise);
  const fc::Phantom& vessel = mc.Vessel;
  const double R = vessel.NominalRadius;
  std::vector<Eigen::Vector3d> endpoints = vessel.Endpoints;
  if (atRim)
  {
    // On the rim of the face, where the chamfer starts.
    for (size_t k = 0; k < endpoints.size(); ++k)
    {
      const Eigen::Vector3d& n = mc.EndNormals[k];
      const Eigen::Vector3d across = n.unitOrthogonal();
      endpoints[k] += 0.85 * R * across * (k == 0 ? 1.0 : 0.6);
    }
  }
  const fc::CappedSurface capped = fc::CutAndCapBoundaries(vessel.ClosedSurface, endpoints);
  const int cappedStatus = fctest::CheckCappedSurface(capped, endpoints.size(), nullptr);
  const fc::TriangleMesh mesh = fc::TriangleMesh::FromPolyData(capped.Surface);
  fc::TriangleMesh input = fc::TriangleMesh::FromPolyData(vessel.ClosedSurface);
  const double volumeChange = std::fabs(mesh.SignedVolume() - std::fabs(input.SignedVolume())) / std::fabs(input.SignedVolume());
  std::printf("%s, spacing %.3f, %.0f degrees, noise %.2f, endpoints %s: volume change %.4f %%\n", shape.c_str(), spacing,
    angle, noise, atRim ? "at the rims" : "at the centres", 100 * volumeChange);
  FC_CHECK(volumeChange < 1e-3);
  for (size_t k = 0; k < endpoints.size(); ++k)
  {
    const fc::Boundary& b = capped.Boundaries[k];
    const double off = CapDistanceFromPlane(mesh, b.Id, vessel.Endpoints[k], mc.EndNormals[k]);
    std::printf("  %s: cap %.2e R off the end plane, centre %.3f R from the axis end, normal %.5f\n", b.Name.c_str(),
      off / R, (b.Center - vessel.Endpoints[k]).norm() / R, b.Normal.dot(mc.EndNormals[k]));
    FC_CHECK(off <= 1e-3 * R);
    FC_CHECK((b.Center - vessel.Endpoints[k]).norm() <= 0.5 * R);
    FC_CHECK(b.Normal.dot(mc.EndNormals[k]) > 0.9999);
  }
  FC_CHECK(cappedStatus == EXIT_SUCCESS);

  // Without endpoints: one end on each flat face.
  const std::vector<fc::VesselEnd> ends = fc::FindClosedSurfaceEnds(vessel.ClosedSurface);
  FC_CHECK(ends.size() == vessel.Endpoints.size());
  std::vector<bool> found(ends.size(), false);
  for (const fc::VesselEnd& end : ends)
  {
    size_t k = 0;
    for (size_t j = 1; j < vessel.Endpoints.size(); ++j)
    {
      if ((vessel.Endpoints[j] - end.Point).norm() < (vessel.Endpoints[k] - end.Point).norm()) k = j;
    }
    std::printf("  found end %.3f R off end %zu's plane, %.3f R from its centre (radius %.3f R)\n",
      std::fabs((end.Point - vessel.Endpoints[k]).dot(mc.EndNormals[k])) / R, k, (end.Point - vessel.Endpoints[k]).norm() / R,
      end.Radius / R);
    FC_CHECK(std::fabs((end.Point - vessel.Endpoints[k]).dot(mc.EndNormals[k])) <= 1e-3 * R);
    FC_CHECK((end.Point - vessel.Endpoints[k]).norm() <= 1.0 * R);
    found[k] = true;
  }
  FC_CHECK(std::find(found.begin(), found.end(), false) == found.end());
  return EXIT_SUCCESS;
}

int RaggedRims(const std::string& shape, fc::RimShape rim, double angle)
{
  const fc::MarchingCubesPhantom mc = MakeVessel(shape, 0.125, angle, 0);
  const double R = mc.Vessel.NominalRadius;
  const vtkSmartPointer<vtkPolyData> open = fc::OpenVesselEnds(mc, rim, 1.0);
  const std::vector<fc::VesselEnd> rims = fc::FindOpenEnds(open);
  FC_CHECK(rims.size() == mc.Vessel.Endpoints.size());
  const fc::CappedSurface capped = fc::CutAndCapBoundaries(open, fc::EndpointsFromEnds(rims));
  FC_CHECK(fctest::CheckCappedSurface(capped, rims.size(), nullptr) == EXIT_SUCCESS);
  const fc::TriangleMesh mesh = fc::TriangleMesh::FromPolyData(capped.Surface);
  for (const fc::Boundary& b : capped.Boundaries)
  {
    Eigen::Vector3d where;
    FC_CHECK(!fc::CapCrossesWall(mesh, b.Id, &where));
    const double off = CapDistanceFromPlane(mesh, b.Id, b.Center, b.Normal);
    double nearest = std::numeric_limits<double>::infinity();
    for (const fc::VesselEnd& end : rims) nearest = std::min(nearest, (end.Center - b.Center).norm());
    std::printf("  %s, %s: cap %.2e R off its plane, %.3f R from the rim centre\n", shape.c_str(), b.Name.c_str(), off / R,
      nearest / R);
    FC_CHECK(off <= 1e-3 * R);
    FC_CHECK(nearest <= 1.0 * R);
    if (rim == fc::RimShape::Tilted) FC_CHECK(nearest <= 0.05 * R); // capped where it was cut
  }
  return EXIT_SUCCESS;
}

int CapCrossing()
{
  fc::TriangleMesh mesh;
  mesh.Points = { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { 0.5, 0.5, -1 }, { 0.5, 0.5, 1 }, { 1.5, 1.5, 1 },
    { 3, 3, -1 }, { 3, 3, 1 }, { 4, 3, 1 } };
  mesh.Triangles = { { 0, 1, 2 }, { 3, 4, 5 } };
  mesh.Labels = { fc::InletId, fc::WallId };
  Eigen::Vector3d where;
  FC_CHECK(fc::CapCrossesWall(mesh, fc::InletId, &where));
  FC_CHECK(std::fabs(where.z()) < 1e-9);
  mesh.Triangles[1] = { 6, 7, 8 };
  FC_CHECK(!fc::CapCrossesWall(mesh, fc::InletId, &where));
  return EXIT_SUCCESS;
}

// A flat-ended phantom decimated to a few triangles per end, as a model
// exported from a planning tool or decimated in Slicer often is.
int DecimatedFlatEnds(const std::string& shape, vtkIdType triangles)
{
  std::vector<fc::BranchSegment> segments;
  if (shape == "tube")
  {
    segments.push_back({ Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 20), 1.0 });
  }
  else
  {
    // A trunk with side branches at right angles; the first one near the inlet.
    for (int i = 0; i < 4; ++i)
      segments.push_back({ Eigen::Vector3d(0, 0, 10.0 * i), Eigen::Vector3d(0, 0, 10.0 * (i + 1)), 2.0 });
    for (int i = 0; i < 3; ++i)
    {
      const double azimuth = i * 137.5 * M_PI / 180;
      const Eigen::Vector3d start(0, 0, 10.0 * (i + 1));
      segments.push_back({ start, start + 12 * Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0), 1.0 });
    }
  }
  const fc::Phantom vessel = fc::MakeBranchingPhantom(shape, segments, 0.3, 32);
  const vtkSmartPointer<vtkPolyData> surface = fctest::DecimatedTo(vessel.ClosedSurface, triangles);
  const fc::CappedSurface capped = fc::CutAndCapBoundaries(surface, vessel.Endpoints);
  const fc::TriangleMesh mesh = fc::TriangleMesh::FromPolyData(capped.Surface);
  const fc::TriangleMesh input = fc::TriangleMesh::FromPolyData(surface);
  const double volumeChange = std::fabs(mesh.SignedVolume() - std::fabs(input.SignedVolume())) / std::fabs(input.SignedVolume());
  std::printf("decimated %s, %lld triangles: volume %.4f -> %.4f, change %.4f %%\n", shape.c_str(),
    static_cast<long long>(surface->GetNumberOfPolys()), std::fabs(input.SignedVolume()), mesh.SignedVolume(), 100 * volumeChange);
  FC_CHECK(volumeChange < 1e-3);
  for (size_t k = 0; k < vessel.Endpoints.size(); ++k)
  {
    const fc::Boundary& b = capped.Boundaries[k];
    // The end's own plane: normal along the segment that ends there.
    Eigen::Vector3d axis = (segments[0].Start - segments[0].End).normalized();
    double R = segments[0].Radius;
    for (const fc::BranchSegment& segment : segments)
    {
      if (k > 0 && (segment.End - vessel.Endpoints[k]).norm() < 1e-9)
      {
        axis = (segment.End - segment.Start).normalized();
        R = segment.Radius;
      }
    }
    const double off = CapDistanceFromPlane(mesh, b.Id, vessel.Endpoints[k], axis);
    std::printf("  %s: cap %.2e R off the end plane, centre %.3f R from the axis end\n", b.Name.c_str(), off / R,
      (b.Center - vessel.Endpoints[k]).norm() / R);
    FC_CHECK(off <= 1e-3 * R);
    FC_CHECK((b.Center - vessel.Endpoints[k]).norm() <= 0.25 * R);
  }
  return EXIT_SUCCESS;
}

// A tube of radius 1 and the given length whose wall is a single ring of
// slivers from end to end, and whose flat ends are fine polar grids: what a
// decimator leaves of a straight vessel whose caps it kept.
int SliverWallTube(double length)
{
  const int sides = 32, rings = 10;
  fc::TriangleMesh mesh;
  std::vector<std::vector<int>> ring(2, std::vector<int>(sides));
  for (int end = 0; end < 2; ++end)
    for (int i = 0; i < sides; ++i)
    {
      ring[end][i] = static_cast<int>(mesh.Points.size());
      mesh.Points.emplace_back(std::cos(2 * M_PI * i / sides), std::sin(2 * M_PI * i / sides), end * length);
    }
  for (int i = 0; i < sides; ++i)
  {
    const int j = (i + 1) % sides;
    mesh.Triangles.push_back({ ring[0][i], ring[0][j], ring[1][j] });
    mesh.Triangles.push_back({ ring[0][i], ring[1][j], ring[1][i] });
  }
  for (int end = 0; end < 2; ++end)
  {
    // Concentric rings inward from the rim, then the centre.
    std::vector<int> outer = ring[end];
    for (int k = rings - 1; k >= 0; --k)
    {
      std::vector<int> inner(sides);
      const double r = static_cast<double>(k) / rings;
      for (int i = 0; i < sides; ++i)
      {
        inner[i] = static_cast<int>(mesh.Points.size());
        mesh.Points.emplace_back(r * std::cos(2 * M_PI * (i + 0.5 * (k % 2)) / sides),
          r * std::sin(2 * M_PI * (i + 0.5 * (k % 2)) / sides), end * length);
        if (k == 0) break;
      }
      for (int i = 0; i < sides; ++i)
      {
        const int j = (i + 1) % sides;
        std::array<int, 3> a = { outer[i], k == 0 ? inner[0] : inner[i], outer[j] };
        if (end == 1) std::swap(a[1], a[2]);
        mesh.Triangles.push_back(a);
        if (k > 0)
        {
          std::array<int, 3> b = { outer[j], inner[i], inner[j] };
          if (end == 1) std::swap(b[1], b[2]);
          mesh.Triangles.push_back(b);
        }
      }
      outer = inner;
      if (k == 0) break;
    }
  }
  mesh.Labels.assign(mesh.Triangles.size(), fc::WallId);
  if (mesh.SignedVolume() < 0) mesh.Flip();
  vtkSmartPointer<vtkPolyData> surface = mesh.ToPolyData();
  const std::vector<Eigen::Vector3d> endpoints = { Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, length) };
  const fc::CappedSurface capped = fc::CutAndCapBoundaries(surface, endpoints);
  const fc::TriangleMesh result = fc::TriangleMesh::FromPolyData(capped.Surface);
  const double volumeChange = std::fabs(result.SignedVolume() - mesh.SignedVolume()) / mesh.SignedVolume();
  std::printf("tube of slivers %.0f R long, %d triangles: volume change %.4f %%\n", length, mesh.NumberOfTriangles(),
    100 * volumeChange);
  FC_CHECK(volumeChange < 1e-3);
  for (size_t k = 0; k < 2; ++k)
  {
    const double off = CapDistanceFromPlane(result, capped.Boundaries[k].Id, endpoints[k], Eigen::Vector3d::UnitZ());
    FC_CHECK(off <= 1e-3);
  }
  return EXIT_SUCCESS;
}

} // namespace

int main(int argc, char* argv[])
{
  const char* which = argc > 1 ? argv[1] : "all";
  return fctest::RunReportingExceptions([&] {
    int status = EXIT_SUCCESS;
    auto run = [&](const char* name, const std::function<int()>& test) {
      if (std::strcmp(which, "all") && std::strcmp(which, name)) return;
      if (test() != EXIT_SUCCESS) status = EXIT_FAILURE;
    };
    run("flat", [] {
      int s = EXIT_SUCCESS;
      for (double angle : { 0.0, 20.0, 45.0 })
        for (double spacing : { 0.125, 0.25 })
          s |= FlatEnds("straight", spacing, angle, 0, false);
      s |= FlatEnds("straight", 0.125, 20, 0, true);
      s |= FlatEnds("torus", 0.125, 20, 0.06, false);
      s |= FlatEnds("stenosis", 0.1, 45, 0, true);
      s |= FlatEnds("y", 0.125, 0, 0, false);
      s |= FlatEnds("y", 0.15, 45, 0.04, false);
      s |= FlatEnds("trifurcation", 0.1, 20, 0, false);
      return s;
    });
    run("ragged", [] {
      int s = EXIT_SUCCESS;
      for (fc::RimShape rim : { fc::RimShape::Tilted, fc::RimShape::Warped, fc::RimShape::SawTooth })
      {
        s |= RaggedRims("straight", rim, 20);
        s |= RaggedRims("torus", rim, 0);
        s |= RaggedRims("y", rim, 45);
      }
      return s;
    });
    run("decimated", [] {
      int s = EXIT_SUCCESS;
      s |= DecimatedFlatEnds("tube", 200);
      s |= DecimatedFlatEnds("tube", 60);
      s |= DecimatedFlatEnds("tree", 1500);
      s |= DecimatedFlatEnds("tree", 600);
      s |= DecimatedFlatEnds("tree", 300);
      s |= DecimatedFlatEnds("tree", 200);
      s |= DecimatedFlatEnds("tube", 30);
      s |= SliverWallTube(20);
      return s;
    });
    run("crossing", CapCrossing);
    return status;
  });
}
