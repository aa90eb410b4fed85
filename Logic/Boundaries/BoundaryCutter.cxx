#include "BoundaryCutter.h"

#include "CapTriangulator.h"
#include "FlatEnd.h"
#include "PlaneCut.h"
#include "RimCleanup.h"
#include "RimTrim.h"
#include "SurfaceCheck.h"
#include "TriangleMesh.h"
#include "VesselTip.h"

#include "Errors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace fc {

namespace {

const char* const StageName = "Cutting boundaries";

std::string Describe(size_t k, const Eigen::Vector3d& p)
{
  return "the " + BoundaryName(k) + " point " + FormatPoint(p.data());
}

std::string Millimetres(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f mm", value);
  return buffer;
}

int BoundaryIdOf(size_t k)
{
  return k == 0 ? InletId : FirstOutletId + static_cast<int>(k) - 1;
}

// An open rim of the input, with the size used to match endpoints to it.
struct Rim {
  std::vector<int> Points; // in wall direction
  Eigen::Vector3d Centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d Normal = Eigen::Vector3d::Zero(); // of the rim polygon's area vector
  double Radius = 0; // sqrt(area / pi) of the rim polygon
};

Rim DescribeRim(const TriangleMesh& mesh, const std::vector<vtkIdType>& ids)
{
  Rim rim;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (vtkIdType id : ids)
  {
    rim.Points.push_back(static_cast<int>(id));
    mean += mesh.Points[id];
  }
  mean /= static_cast<double>(ids.size());
  // Area vector and area centroid of the fan from the mean point.
  Eigen::Vector3d areaVector = Eigen::Vector3d::Zero(), weighted = Eigen::Vector3d::Zero();
  double totalArea = 0;
  const size_t n = ids.size();
  for (size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector3d& a = mesh.Points[ids[i]];
    const Eigen::Vector3d& b = mesh.Points[ids[(i + 1) % n]];
    const Eigen::Vector3d cross = (a - mean).cross(b - mean);
    areaVector += 0.5 * cross;
    totalArea += 0.5 * cross.norm();
    weighted += 0.5 * cross.norm() * (mean + a + b) / 3.0;
  }
  rim.Centroid = totalArea > 0 ? Eigen::Vector3d(weighted / totalArea) : mean;
  rim.Radius = std::sqrt(areaVector.norm() / M_PI);
  rim.Normal = areaVector.norm() > 0 ? Eigen::Vector3d(areaVector.normalized()) : Eigen::Vector3d::Zero();
  return rim;
}

double DistanceToPolyline(const TriangleMesh& mesh, const std::vector<int>& loop, const Eigen::Vector3d& p)
{
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < loop.size(); ++i)
  {
    const Eigen::Vector3d& a = mesh.Points[loop[i]];
    const Eigen::Vector3d& b = mesh.Points[loop[(i + 1) % loop.size()]];
    const Eigen::Vector3d ab = b - a;
    const double t = std::clamp(ab.squaredNorm() > 0 ? (p - a).dot(ab) / ab.squaredNorm() : 0.0, 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

// Closes rim (mesh point ids in wall direction) with a cap labelled label.
void AddCap(TriangleMesh& mesh, std::vector<int> rim, int label, const std::string& who, Eigen::Vector3d* center,
  double* radius)
{
  // Short against the rim's own edges as well as the wall's: the wall of a
  // decimated vessel is long slivers, and against those a whole rim is short.
  rim = CollapseShortRimEdges(mesh, rim, 0.5 * std::min(MeanEdgeLengthAroundRim(mesh, rim), MeanRimEdgeLength(mesh, rim)));
  std::vector<Eigen::Vector3d> positions;
  for (int id : rim)
  {
    positions.push_back(mesh.Points[id]);
  }
  const CapTriangulation cap = TriangulateCap(positions);
  if (!cap.Valid)
  {
    throw ComputeError(who + ": the end's section (" + std::to_string(rim.size()) +
      " points) could not be triangulated into a cap");
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : positions)
  {
    sum += p;
  }
  *center = sum / static_cast<double>(positions.size());
  *radius = 0;
  for (const Eigen::Vector3d& p : positions)
  {
    *radius += (p - *center).norm() / positions.size();
  }
  const int base = static_cast<int>(mesh.Points.size());
  mesh.Points.insert(mesh.Points.end(), cap.InteriorPoints.begin(), cap.InteriorPoints.end());
  const int n = static_cast<int>(rim.size());
  for (const auto& t : cap.Triangles)
  {
    std::array<int, 3> ids;
    for (int k = 0; k < 3; ++k)
    {
      ids[k] = t[k] < n ? rim[t[k]] : base + t[k] - n;
    }
    mesh.Triangles.push_back(ids);
    mesh.Labels.push_back(label);
  }
}

void RemoveTriangles(TriangleMesh& mesh, const std::set<int>& removed)
{
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> labels;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (!removed.count(t))
    {
      triangles.push_back(mesh.Triangles[t]);
      labels.push_back(mesh.Labels[t]);
    }
  }
  mesh.Triangles.swap(triangles);
  mesh.Labels.swap(labels);
}

// An open end: a flat cap on its rim when the rim is about planar and the cap
// stays clear of the wall; otherwise the end is trimmed back to a plane cut
// across the vessel just inside the rim, and that section is capped.
void CapOpenEnd(TriangleMesh& mesh, const std::vector<int>& rim, int label, const std::string& who,
  const Progress& progress, Eigen::Vector3d* center, double* radius)
{
  Eigen::Vector3d where;
  if (RimWarp(mesh, rim) <= 0.1)
  {
    TriangleMesh capped = mesh;
    AddCap(capped, rim, label, who, center, radius);
    if (!CapCrossesWall(capped, label, &where))
    {
      mesh = std::move(capped);
      return;
    }
  }
  const std::vector<int> trimmed = TrimOpenEnd(mesh, rim, progress);
  if (trimmed.empty())
  {
    AddCap(mesh, rim, label, who, center, radius);
  }
  else
  {
    AddCap(mesh, trimmed, label, who, center, radius);
  }
  if (CapCrossesWall(mesh, label, &where))
  {
    throw InputError(who + ": the open end there could not be closed without its cap crossing the vessel wall (near " +
      FormatPoint(where.data()) + "); trim the surface there to a cleaner cut across the vessel");
  }
}

// Mean edge length of the triangles within radius of p (all when too few).
double LocalEdgeLength(const TriangleMesh& mesh, const Eigen::Vector3d& p, double radius, double fallback)
{
  double sum = 0;
  int count = 0;
  for (const auto& tri : mesh.Triangles)
  {
    if ((mesh.Points[tri[0]] - p).norm() > radius)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      sum += (mesh.Points[tri[(k + 1) % 3]] - mesh.Points[tri[k]]).norm();
      ++count;
    }
  }
  return count >= 30 ? sum / count : fallback;
}

// Area-weighted outward normal of the surface around p.
Eigen::Vector3d LocalNormal(const TriangleMesh& mesh, const Eigen::Vector3d& p, double radius)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto& tri = mesh.Triangles[t];
    const Eigen::Vector3d centroid = (mesh.Points[tri[0]] + mesh.Points[tri[1]] + mesh.Points[tri[2]]) / 3.0;
    if ((centroid - p).norm() <= radius)
    {
      sum += mesh.TriangleArea(t) * mesh.TriangleNormal(t);
    }
  }
  return sum;
}

// Finds where to cut a closed vessel end: the axis near the endpoint, the
// vessel's radius there, and a plane across it a little inside the tip whose
// section is a single clean loop.
class EndCutter {
public:
  EndCutter(const TriangleMesh& mesh, const std::vector<std::vector<int>>& pointTriangles, double meanEdgeLength,
    const Progress& progress)
    : Mesh(mesh), PointTriangles(pointTriangles), MeanEdgeLength(meanEdgeLength), ProgressReporter(progress)
  {
  }

  std::string LastProblem;
  int ReachedLabel = -1;
  double Radius = 0; // vessel radius estimate near the end

  // A valid trial, or one with Valid false and LastProblem set.
  PlaneCutTrial Find(const Eigen::Vector3d& tipPoint, int seed)
  {
    this->Seed = seed;
    this->TipPoint = tipPoint;
    this->EdgeLength = LocalEdgeLength(this->Mesh, tipPoint, 4 * this->MeanEdgeLength, this->MeanEdgeLength);
    this->SnapTolerance = 0.2 * this->EdgeLength;
    this->MaxRegion = std::max(10, this->Mesh.NumberOfTriangles() / 2);

    // First guess of the axis: into the surface at the tip.
    Eigen::Vector3d outward = LocalNormal(this->Mesh, tipPoint, 2 * this->EdgeLength);
    if (!(outward.norm() > 0))
    {
      outward = this->Mesh.TriangleNormal(seed);
    }
    outward.normalize();

    // A first section close to the tip gives the scale.
    PlaneCutTrial first;
    double depth = this->EdgeLength;
    for (int attempt = 0; attempt < 14 && !first.Valid; ++attempt, depth *= 1.4)
    {
      first = this->Try(outward, tipPoint.dot(outward) - depth);
    }
    if (!first.Valid)
    {
      return first;
    }
    double radius = first.LoopRadius;
    double top = this->TopLevel(first, outward);

    // Axis from the centroids of two sections a little apart, perpendicular
    // to the current axis; a few rounds settle it.
    for (int round = 0; round < 4; ++round)
    {
      const double d1 = std::max(0.6 * radius, 2 * this->EdgeLength);
      PlaneCutTrial s1 = this->Try(outward, top - d1);
      if (!s1.Valid)
      {
        break;
      }
      PlaneCutTrial s2;
      for (double gap : { 1.0, 0.6, 0.35 })
      {
        s2 = this->Try(outward, top - d1 - std::max(gap * radius, 2 * this->EdgeLength));
        if (s2.Valid)
        {
          break;
        }
      }
      if (!s2.Valid)
      {
        radius = std::max(radius, s1.LoopRadius);
        break;
      }
      const Eigen::Vector3d axis = s1.LoopCentroid - s2.LoopCentroid;
      radius = std::max(s1.LoopRadius, s2.LoopRadius);
      if (!(axis.norm() > 1e-9 * radius))
      {
        break;
      }
      const Eigen::Vector3d newOutward = axis.normalized();
      const double change = std::acos(std::clamp(newOutward.dot(outward), -1.0, 1.0));
      outward = newOutward;
      top = this->TopLevel(s1, outward);
      if (change < 1.0 * M_PI / 180.0)
      {
        break;
      }
    }
    this->Radius = radius;
    this->Outward = outward;
    this->Top = top;

    // The cut: close to the tip, moving inward until the section is clean
    // and full (as wide as the vessel a little further in, so not through a
    // rounded tip).
    PlaneCutTrial clean;
    for (double fraction : { 0.5, 0.65, 0.8, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0 })
    {
      PlaneCutTrial trial = this->Try(outward, top - fraction * radius);
      if (!trial.Valid)
      {
        continue;
      }
      if (trial.LoopMaxRadius > 2.0 * trial.LoopRadius)
      {
        this->LastProblem = "the section is not round enough to be a vessel cross-section";
        continue;
      }
      const double expectedArea = 2 * M_PI * trial.LoopRadius * trial.TipHeight + 2 * M_PI * trial.LoopRadius * trial.LoopRadius;
      if (trial.RegionArea > 3.0 * expectedArea)
      {
        this->LastProblem = "the part beyond the plane is much larger than a vessel tip";
        continue;
      }
      if (fraction < 1.5)
      {
        const PlaneCutTrial further = this->Try(outward, top - (fraction + 0.5) * radius);
        if (further.Valid && trial.LoopRadius < 0.97 * further.LoopRadius)
        {
          if (!clean.Valid)
          {
            clean = trial; // the end still widens here; keep looking
          }
          continue;
        }
      }
      return trial;
    }
    if (clean.Valid)
    {
      return clean;
    }
    PlaneCutTrial failed;
    failed.Problem = this->LastProblem;
    return failed;
  }

  Eigen::Vector3d Outward = Eigen::Vector3d::UnitZ();
  double Top = 0;

private:
  PlaneCutTrial Try(const Eigen::Vector3d& outward, double level)
  {
    this->ProgressReporter.Check();
    CutPlane plane;
    plane.Normal = outward;
    plane.Origin = level * outward;
    PlaneCutTrial trial = TryPlaneCut(this->Mesh, this->PointTriangles, plane, this->Seed, this->SnapTolerance, this->MaxRegion);
    // Surfaces from labelmaps have flat steps on voxel planes; a plane that
    // happens to lie in one is moved off it, a little inward then outward.
    for (double shift : { -3.0, 3.0, -6.0 })
    {
      if (trial.Valid || trial.Problem.find("lies in the cutting plane") == std::string::npos)
      {
        break;
      }
      plane.Origin = (level + shift * this->SnapTolerance) * outward;
      trial = TryPlaneCut(this->Mesh, this->PointTriangles, plane, this->Seed, this->SnapTolerance, this->MaxRegion);
    }
    // Marching-cubes surfaces have whole rows of points on grid planes; a
    // plane a little tilted about the tip's axis leaves them.
    const Eigen::Vector3d pivot = this->TipPoint - (this->TipPoint.dot(outward) - level) * outward;
    const Eigen::Vector3d u = outward.unitOrthogonal(), w = outward.cross(u);
    for (double degrees : { 2.0, -2.0, 4.0, -4.0 })
    {
      for (const Eigen::Vector3d& about : { u, w })
      {
        if (trial.Valid || trial.Problem.find("lies in the cutting plane") == std::string::npos)
        {
          break;
        }
        plane.Normal = Eigen::AngleAxisd(degrees * M_PI / 180.0, about) * outward;
        plane.Origin = pivot + 0.5 * this->SnapTolerance * plane.Normal;
        trial = TryPlaneCut(this->Mesh, this->PointTriangles, plane, this->Seed, this->SnapTolerance, this->MaxRegion);
      }
    }
    if (!trial.Valid)
    {
      this->LastProblem = trial.Problem;
      if (trial.ReachedLabel >= 0)
      {
        this->ReachedLabel = trial.ReachedLabel;
      }
    }
    return trial;
  }

  // Highest level along outward of the tip's points.
  double TopLevel(const PlaneCutTrial& trial, const Eigen::Vector3d& outward) const
  {
    double top = -std::numeric_limits<double>::infinity();
    for (int t : trial.Region)
    {
      for (int v : this->Mesh.Triangles[t])
      {
        top = std::max(top, this->Mesh.Points[v].dot(outward));
      }
    }
    return top;
  }

  const TriangleMesh& Mesh;
  const std::vector<std::vector<int>>& PointTriangles;
  double MeanEdgeLength;
  const Progress& ProgressReporter;
  int Seed = -1;
  Eigen::Vector3d TipPoint = Eigen::Vector3d::Zero();
  double EdgeLength = 1;
  double SnapTolerance = 0.1;
  int MaxRegion = 0;
};

double MeanEdgeLength(const TriangleMesh& mesh)
{
  double sum = 0;
  for (const auto& tri : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      sum += (mesh.Points[tri[(k + 1) % 3]] - mesh.Points[tri[k]]).norm();
    }
  }
  return mesh.Triangles.empty() ? 1.0 : sum / (3.0 * mesh.Triangles.size());
}

} // namespace

std::string BoundaryName(size_t k)
{
  return k == 0 ? std::string("inlet") : "outlet " + std::to_string(k);
}

CappedSurface CutAndCapBoundaries(vtkPolyData* surface, const std::vector<Eigen::Vector3d>& endpoints, const Progress& progress)
{
  if (!surface || surface->GetNumberOfPolys() == 0)
  {
    throw InputError("cutting boundaries: the surface has no triangles");
  }
  if (endpoints.size() < 2)
  {
    throw InputError("cutting boundaries: an inlet and at least one outlet point are needed (got " +
      std::to_string(endpoints.size()) + (endpoints.size() == 1 ? " point)" : " points)"));
  }
  for (size_t k = 0; k < endpoints.size(); ++k)
  {
    if (!endpoints[k].allFinite())
    {
      throw InputError("the " + BoundaryName(k) + " point has a NaN or infinite coordinate");
    }
  }
  progress.Report(StageName, 0.0);
  RequireManifoldSingleComponent(surface, "the vessel surface");

  TriangleMesh mesh = TriangleMesh::FromPolyData(surface);
  const SurfaceDefects defects = AnalyseSurface(surface);
  const bool closedInput = defects.NumberOfBoundaryEdges == 0;
  if (closedInput && mesh.SignedVolume() < 0)
  {
    mesh.Flip();
  }
  double bounds[6];
  surface->GetBounds(bounds);
  const double diagonal = Eigen::Vector3d(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]).norm();
  const double meanEdge = MeanEdgeLength(mesh);

  // Open ends: each endpoint claims the rim it is near.
  std::vector<Rim> rims;
  for (const auto& ids : FindOpenRims(surface))
  {
    rims.push_back(DescribeRim(mesh, ids));
  }
  // Orient an open input outward: closed by a fan at each rim, the surface
  // must enclose a positive volume (trimming and cutting rely on it).
  if (!closedInput)
  {
    double volume = mesh.SignedVolume();
    for (const Rim& rim : rims)
    {
      const size_t n = rim.Points.size();
      for (size_t i = 0; i < n; ++i)
      {
        volume += rim.Centroid.dot(mesh.Points[rim.Points[(i + 1) % n]].cross(mesh.Points[rim.Points[i]])) / 6.0;
      }
    }
    if (volume < 0)
    {
      mesh.Flip();
      for (Rim& rim : rims)
      {
        std::reverse(rim.Points.begin(), rim.Points.end());
      }
    }
  }
  std::vector<int> rimOfEndpoint(endpoints.size(), -1);
  std::vector<int> endpointOfRim(rims.size(), -1);
  for (size_t k = 0; k < endpoints.size(); ++k)
  {
    double bestScore = std::numeric_limits<double>::infinity();
    for (size_t r = 0; r < rims.size(); ++r)
    {
      const double toCentroid = (endpoints[k] - rims[r].Centroid).norm();
      const double toRim = DistanceToPolyline(mesh, rims[r].Points, endpoints[k]);
      // Or on the rim's axis within 3.5 radii of it: inside the lumen a
      // little before the open end, as placed in a slice view.
      const double axial = std::fabs((endpoints[k] - rims[r].Centroid).dot(rims[r].Normal));
      const double lateral = std::sqrt(std::max(0.0, toCentroid * toCentroid - axial * axial));
      if (toCentroid <= 1.5 * rims[r].Radius || toRim <= 0.5 * rims[r].Radius ||
        (axial <= 3.5 * rims[r].Radius && lateral <= 0.75 * rims[r].Radius))
      {
        const double score = toCentroid / rims[r].Radius;
        if (score < bestScore)
        {
          bestScore = score;
          rimOfEndpoint[k] = static_cast<int>(r);
        }
      }
    }
    const int r = rimOfEndpoint[k];
    if (r >= 0)
    {
      if (endpointOfRim[r] >= 0)
      {
        throw InputError(Describe(k, endpoints[k]) + " and " + Describe(endpointOfRim[r], endpoints[endpointOfRim[r]]) +
          " are on the same open end (the rim around " + FormatPoint(rims[r].Centroid.data()) +
          "): give one point per vessel end");
      }
      endpointOfRim[r] = static_cast<int>(k);
    }
  }
  for (size_t r = 0; r < rims.size(); ++r)
  {
    if (endpointOfRim[r] < 0)
    {
      throw InputError("the vessel surface is open at a rim around " + FormatPoint(rims[r].Centroid.data()) +
        " (radius " + Millimetres(rims[r].Radius) + ") that no inlet or outlet point is near: add a point there, "
        "or close the surface");
    }
  }

  std::vector<Eigen::Vector3d> capCenter(endpoints.size(), Eigen::Vector3d::Zero());
  std::vector<double> capRadius(endpoints.size(), 0.0);
  for (size_t k = 0; k < endpoints.size(); ++k)
  {
    progress.Report(StageName, static_cast<double>(k) / endpoints.size());
    const int label = BoundaryIdOf(k);
    const std::string who = Describe(k, endpoints[k]);
    if (rimOfEndpoint[k] >= 0)
    {
      CapOpenEnd(mesh, rims[rimOfEndpoint[k]].Points, label, who, progress, &capCenter[k], &capRadius[k]);
      continue;
    }

    // A closed end: cut it.
    const NearestSurfacePoint nearest = FindNearestSurfacePoint(mesh, endpoints[k]);
    // Far outside the surface is a mistake; inside the lumen (as placed in a
    // slice view) a point may be a whole radius from the wall, which the
    // radius checks below bound.
    const bool inside = (endpoints[k] - nearest.Point).dot(mesh.TriangleNormal(nearest.Triangle)) < 0;
    if (!inside && nearest.Distance > 0.05 * diagonal)
    {
      throw InputError(who + " is " + Millimetres(nearest.Distance) + " from the surface (nearest surface point " +
        FormatPoint(nearest.Point.data()) + "): it must lie on or near the end of a vessel");
    }
    const int nearestLabel = mesh.Labels[nearest.Triangle];
    if (nearestLabel != WallId)
    {
      const size_t other = nearestLabel == InletId ? 0 : static_cast<size_t>(nearestLabel - FirstOutletId + 1);
      throw InputError(who + " and " + Describe(other, endpoints[other]) +
        " are on the same vessel end: give one point per vessel end");
    }
    const std::vector<std::vector<int>> pointTriangles = mesh.PointTriangles();
    // An end that is already flat (marching cubes, a cropped segmentation) is
    // the cap: its face is re-triangulated, nothing of the vessel is cut away.
    const double localEdge = LocalEdgeLength(mesh, nearest.Point, 4 * meanEdge, meanEdge);
    FlatEnd flat = FindFlatEnd(mesh, pointTriangles, nearest.Point, 3 * localEdge);
    EndCutter cutter(mesh, pointTriangles, meanEdge, progress);
    PlaneCutTrial cut;
    if (!flat.Found)
    {
      cut = cutter.Find(nearest.Point, nearest.Triangle);
    }
    // A point inside the lumen a little before the end, or on the side of
    // the wall there, is nearest to the side wall: the end it means lies
    // along the vessel's axis (VesselTip.h).
    if (!flat.Found && !cut.Valid)
    {
      if (const std::optional<VesselTip> tip = FindVesselTipNear(mesh, nearest.Point, LocalNormal(mesh, nearest.Point, 2 * localEdge)))
      {
        flat = FindFlatEnd(mesh, pointTriangles, tip->Point, 3 * LocalEdgeLength(mesh, tip->Point, 4 * meanEdge, meanEdge));
        if (!flat.Found)
        {
          EndCutter atTip(mesh, pointTriangles, meanEdge, progress);
          const PlaneCutTrial tipCut = atTip.Find(tip->Point, tip->Triangle);
          if (tipCut.Valid)
          {
            cut = tipCut;
            cutter.Radius = atTip.Radius;
          }
        }
      }
    }
    if (flat.Found)
    {
      if (nearest.Distance > std::max(1.5 * flat.Radius, 2 * meanEdge))
      {
        throw InputError(who + " is " + Millimetres(nearest.Distance) + " from the surface, more than the radius of the "
          "flat vessel end there (" + Millimetres(flat.Radius) + "): it must lie on or near the end of a vessel");
      }
      const std::set<int> face(flat.Triangles.begin(), flat.Triangles.end());
      for (size_t j = k + 1; j < endpoints.size(); ++j)
      {
        if (rimOfEndpoint[j] < 0 && face.count(FindNearestSurfacePoint(mesh, endpoints[j]).Triangle))
        {
          throw InputError(who + " and " + Describe(j, endpoints[j]) +
            " are on the same vessel end: give one point per vessel end");
        }
      }
      RemoveTriangles(mesh, face);
      // Onto the face's plane exactly (a decimated face is planar only to a
      // small fraction of its edges), so that the cap is flat.
      for (int v : flat.Rim)
      {
        mesh.Points[v] -= (mesh.Points[v] - flat.Center).dot(flat.Normal) * flat.Normal;
      }
      AddCap(mesh, flat.Rim, label, who, &capCenter[k], &capRadius[k]);
      continue;
    }
    if (!cut.Valid)
    {
      const int reached = cutter.ReachedLabel;
      const size_t other = reached == InletId ? 0 : static_cast<size_t>(reached - FirstOutletId + 1);
      if (reached >= 0 && (endpoints[k] - capCenter[other]).norm() < 2.5 * capRadius[other])
      {
        throw InputError(who + " and " + Describe(other, endpoints[other]) +
          " seem to be on the same vessel end (cutting one reaches the cap of the other): give one point per vessel end");
      }
      throw InputError(who + ": the vessel end there could not be cut cleanly (" + cutter.LastProblem +
        "); place the point on the tip of a vessel end, or inside the vessel within about three radii of its end");
    }
    // A point on the axis inside the lumen is a radius from the wall; the
    // radius estimate of a rough end may be a little short of it.
    if (nearest.Distance > std::max(1.5 * cutter.Radius, 2 * meanEdge))
    {
      throw InputError(who + " is " + Millimetres(nearest.Distance) + " from the surface, more than the vessel radius (" +
        Millimetres(cutter.Radius) + ") there: it must lie on or near the end of a vessel");
    }
    // Another endpoint whose tip this cut removes is on the same end.
    std::set<int> region(cut.Region.begin(), cut.Region.end());
    for (size_t j = k + 1; j < endpoints.size(); ++j)
    {
      if (rimOfEndpoint[j] >= 0)
      {
        continue;
      }
      const NearestSurfacePoint other = FindNearestSurfacePoint(mesh, endpoints[j]);
      if (region.count(other.Triangle))
      {
        throw InputError(who + " and " + Describe(j, endpoints[j]) +
          " are on the same vessel end: give one point per vessel end");
      }
    }
    const std::vector<int> rim = ApplyPlaneCut(mesh, cut);
    AddCap(mesh, rim, label, who, &capCenter[k], &capRadius[k]);
  }

  // An open input was oriented by a heuristic; the closed result tells.
  if (mesh.SignedVolume() < 0)
  {
    mesh.Flip();
  }

  CappedSurface result;
  result.Surface = mesh.ToPolyData();
  RequireClosedManifoldSingleComponent(result.Surface, "the surface after cutting and capping its ends");

  for (size_t k = 0; k < endpoints.size(); ++k)
  {
    Boundary boundary;
    boundary.Id = BoundaryIdOf(k);
    boundary.Name = BoundaryName(k);
    boundary.RequestedPoint = endpoints[k];
    Eigen::Vector3d areaVector = Eigen::Vector3d::Zero(), weighted = Eigen::Vector3d::Zero();
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      if (mesh.Labels[t] != boundary.Id)
      {
        continue;
      }
      const auto& tri = mesh.Triangles[t];
      const double area = mesh.TriangleArea(t);
      boundary.Area += area;
      areaVector += area * mesh.TriangleNormal(t);
      weighted += area * (mesh.Points[tri[0]] + mesh.Points[tri[1]] + mesh.Points[tri[2]]) / 3.0;
    }
    boundary.Center = boundary.Area > 0 ? Eigen::Vector3d(weighted / boundary.Area) : endpoints[k];
    boundary.Normal = areaVector.norm() > 0 ? Eigen::Vector3d(areaVector.normalized()) : Eigen::Vector3d::UnitZ();
    boundary.Radius = std::sqrt(boundary.Area / M_PI);
    result.Boundaries.push_back(boundary);
  }
  progress.Report(StageName, 1.0);
  return result;
}

} // namespace fc
