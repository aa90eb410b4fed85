#include "VesselEnds.h"
#include "Errors.h"
#include "ModelFaces.h"
#include "FlatEnd.h"
#include "SurfaceCheck.h"
#include "TriangleMesh.h"

#include <vtkCellData.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>

namespace fc {

namespace {

struct EdgeGraph {
  std::vector<std::vector<std::pair<int, double>>> Neighbors;
};

EdgeGraph BuildEdgeGraph(const TriangleMesh& mesh)
{
  EdgeGraph graph;
  graph.Neighbors.resize(mesh.Points.size());
  std::set<std::pair<int, int>> seen;
  for (const auto& t : mesh.Triangles)
  {
    for (int e = 0; e < 3; ++e)
    {
      int a = t[e], b = t[(e + 1) % 3];
      if (a > b)
      {
        std::swap(a, b);
      }
      if (a == b || !seen.insert({ a, b }).second)
      {
        continue;
      }
      const double length = (mesh.Points[a] - mesh.Points[b]).norm();
      graph.Neighbors[a].push_back({ b, length });
      graph.Neighbors[b].push_back({ a, length });
    }
  }
  return graph;
}

// Geodesic distance along mesh edges from the sources, up to limit.
std::vector<double> EdgeDistances(const EdgeGraph& graph, const std::vector<int>& sources,
  double limit = std::numeric_limits<double>::infinity())
{
  std::vector<double> distance(graph.Neighbors.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int s : sources)
  {
    distance[s] = 0;
    queue.push({ 0.0, s });
  }
  while (!queue.empty())
  {
    const Item item = queue.top();
    queue.pop();
    if (item.first > distance[item.second] || item.first > limit)
    {
      continue;
    }
    for (const auto& next : graph.Neighbors[item.second])
    {
      const double d = item.first + next.second;
      if (d < distance[next.first])
      {
        distance[next.first] = d;
        queue.push({ d, next.first });
      }
    }
  }
  return distance;
}

// Center and radius of the level line at geodesic distance level from tip.
bool RingAround(const TriangleMesh& mesh, const EdgeGraph& graph, int tip, double level, Eigen::Vector3d& center, double& radius)
{
  const std::vector<double> d = EdgeDistances(graph, { tip }, 1.5 * level);
  std::vector<Eigen::Vector3d> ring;
  for (size_t a = 0; a < graph.Neighbors.size(); ++a)
  {
    if (!(d[a] < level))
    {
      continue;
    }
    for (const auto& next : graph.Neighbors[a])
    {
      const int b = next.first;
      if (d[b] >= level && std::isfinite(d[b]))
      {
        const double t = (level - d[a]) / std::max(d[b] - d[a], 1e-12);
        ring.push_back(mesh.Points[a] + t * (mesh.Points[b] - mesh.Points[a]));
      }
    }
  }
  if (ring.size() < 3)
  {
    return false;
  }
  center.setZero();
  for (const auto& p : ring)
  {
    center += p;
  }
  center /= static_cast<double>(ring.size());
  radius = 0;
  for (const auto& p : ring)
  {
    radius += (p - center).norm();
  }
  radius /= static_cast<double>(ring.size());
  return true;
}

double RimRadiusAndCenter(const std::vector<Eigen::Vector3d>& rim, Eigen::Vector3d& center)
{
  center.setZero();
  double length = 0;
  for (size_t i = 0; i < rim.size(); ++i)
  {
    const Eigen::Vector3d& a = rim[i];
    const Eigen::Vector3d& b = rim[(i + 1) % rim.size()];
    const double l = (b - a).norm();
    center += 0.5 * l * (a + b);
    length += l;
  }
  center /= std::max(length, 1e-300);
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < rim.size(); ++i)
  {
    area += (rim[i] - center).cross(rim[(i + 1) % rim.size()] - center);
  }
  return std::sqrt(0.5 * area.norm() / M_PI);
}

vtkDataArray* FaceIdArray(vtkPolyData* surface)
{
  return surface ? surface->GetCellData()->GetArray("ModelFaceID") : nullptr;
}

} // namespace

std::vector<VesselEnd> FindOpenEnds(vtkPolyData* surface)
{
  std::vector<VesselEnd> ends;
  for (const std::vector<vtkIdType>& loop : FindOpenRims(surface))
  {
    if (loop.size() < 3)
    {
      continue;
    }
    std::vector<Eigen::Vector3d> rim;
    for (vtkIdType id : loop)
    {
      double p[3];
      surface->GetPoint(id, p);
      rim.emplace_back(p[0], p[1], p[2]);
    }
    VesselEnd end;
    end.Radius = RimRadiusAndCenter(rim, end.Center);
    end.Point = end.Center;
    ends.push_back(end);
  }
  std::stable_sort(ends.begin(), ends.end(), [](const VesselEnd& a, const VesselEnd& b) { return a.Radius > b.Radius; });
  return ends;
}

std::vector<VesselEnd> FindClosedSurfaceEnds(vtkPolyData* surface, const Progress& progress)
{
  TriangleMesh mesh = TriangleMesh::FromPolyData(surface);
  const int n = static_cast<int>(mesh.Points.size());
  if (mesh.Triangles.empty() || n < 4)
  {
    throw InputError("end detection: the surface has no triangles");
  }
  progress.Report("Finding vessel ends", 0.0);
  const EdgeGraph graph = BuildEdgeGraph(mesh);
  // Points of the surface that triangles use (and are reachable).
  const int seed = mesh.Triangles.front()[0];
  std::vector<double> fromSeed = EdgeDistances(graph, { seed });
  int extreme = seed;
  for (int p = 0; p < n; ++p)
  {
    if (std::isfinite(fromSeed[p]) && fromSeed[p] > fromSeed[extreme])
    {
      extreme = p;
    }
  }
  const std::vector<double> f = EdgeDistances(graph, { extreme });
  progress.Check();

  double area = 0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    area += mesh.TriangleArea(t);
  }
  // Mean radius of a tube with this volume and wall area.
  const double globalRadius = std::max(2 * std::fabs(mesh.SignedVolume()) / std::max(area, 1e-300), 1e-9);

  // Maxima of f and their persistence, from the merge tree of superlevel sets.
  std::vector<int> order;
  for (int p = 0; p < n; ++p)
  {
    if (std::isfinite(f[p]))
    {
      order.push_back(p);
    }
  }
  std::sort(order.begin(), order.end(), [&f](int a, int b) { return f[a] > f[b] || (f[a] == f[b] && a < b); });
  std::vector<int> parent(n, -1), top(n, -1);
  std::function<int(int)> root = [&](int p) {
    while (parent[p] != p)
    {
      parent[p] = parent[parent[p]];
      p = parent[p];
    }
    return p;
  };
  std::vector<std::pair<int, double>> maxima; // vertex, persistence
  for (int v : order)
  {
    parent[v] = v;
    top[v] = v;
    std::vector<int> roots;
    for (const auto& next : graph.Neighbors[v])
    {
      if (parent[next.first] >= 0)
      {
        const int r = root(next.first);
        if (std::find(roots.begin(), roots.end(), r) == roots.end())
        {
          roots.push_back(r);
        }
      }
    }
    if (roots.empty())
    {
      continue; // v starts a new piece; its maximum is v
    }
    std::sort(roots.begin(), roots.end(), [&](int a, int b) { return f[top[a]] > f[top[b]]; });
    for (size_t k = 1; k < roots.size(); ++k)
    {
      maxima.push_back({ top[roots[k]], f[top[roots[k]]] - f[v] });
      parent[roots[k]] = roots[0];
    }
    parent[v] = roots[0];
  }
  maxima.push_back({ order.front(), std::numeric_limits<double>::infinity() });
  progress.Check();

  std::vector<VesselEnd> ends;
  auto measure = [&](int tip, VesselEnd& end) {
    end.Point = mesh.Points[tip];
    double radius = globalRadius;
    Eigen::Vector3d center = end.Point;
    for (int pass = 0; pass < 3; ++pass)
    {
      double r = 0;
      Eigen::Vector3d c;
      if (!RingAround(mesh, graph, tip, 2 * radius, c, r))
      {
        break;
      }
      radius = r;
      center = c;
    }
    end.Radius = radius;
    end.Center = center;
  };
  // A tip that is a flat face (marching cubes, a cropped segmentation): the
  // endpoint goes to the face's centre, the end's size is the face's.
  if (mesh.SignedVolume() < 0)
  {
    mesh.Flip();
  }
  const std::vector<std::vector<int>> pointTriangles = mesh.PointTriangles();
  double edgeSum = 0;
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      edgeSum += (mesh.Points[t[(k + 1) % 3]] - mesh.Points[t[k]]).norm();
    }
  }
  const double meanEdge = edgeSum / (3.0 * mesh.Triangles.size());
  auto measureFlatOrRound = [&](int tip, VesselEnd& end) {
    measure(tip, end);
    // The tip of an oblique or rough end can lie on the wall beside the face,
    // and the ring around a sharp tip is small: search at least 0.6 of the
    // vessel's mean radius around it.
    const FlatEnd flat =
      FindFlatEnd(mesh, pointTriangles, mesh.Points[tip], std::max({ 3 * meanEdge, 0.6 * end.Radius, 0.6 * globalRadius }));
    if (flat.Found)
    {
      end.Point = flat.Center;
      end.Center = flat.Center;
      end.Radius = flat.Radius;
    }
  };
  VesselEnd first;
  measureFlatOrRound(extreme, first);
  ends.push_back(first);
  for (const auto& maximum : maxima)
  {
    progress.Check();
    if (maximum.second < 0.5 * globalRadius)
    {
      continue;
    }
    VesselEnd end;
    measureFlatOrRound(maximum.first, end);
    if (maximum.second <= 1.5 * end.Radius)
    {
      continue; // a bump on the wall or a stub, not a vessel end
    }
    bool duplicate = false;
    for (const VesselEnd& other : ends)
    {
      duplicate = duplicate || (other.Point - end.Point).norm() < std::max(other.Radius, end.Radius);
    }
    if (!duplicate)
    {
      ends.push_back(end);
    }
  }
  std::stable_sort(ends.begin(), ends.end(), [](const VesselEnd& a, const VesselEnd& b) { return a.Radius > b.Radius; });
  progress.Report("Finding vessel ends", 1.0, std::to_string(ends.size()) + " ends");
  return ends;
}

std::vector<int> ModelFaceIds(vtkPolyData* surface)
{
  std::set<int> ids;
  if (vtkDataArray* faces = FaceIdArray(surface))
  {
    for (vtkIdType c = 0; c < faces->GetNumberOfTuples(); ++c)
    {
      ids.insert(static_cast<int>(faces->GetComponent(c, 0)));
    }
  }
  return std::vector<int>(ids.begin(), ids.end());
}

namespace {

VesselEnd CapEnd(const ModelFace& face)
{
  VesselEnd cap;
  cap.FaceId = face.Id;
  cap.Center = face.Center;
  cap.Point = face.Center;
  cap.Radius = face.Radius;
  return cap;
}

// The surface without the faces in removed (their rims open), no cell data:
// the wall faces that stay become one wall.
vtkSmartPointer<vtkPolyData> WithoutFaces(vtkPolyData* surface, const std::set<int>& removed)
{
  vtkDataArray* faces = FaceIdArray(surface);
  vtkNew<vtkIdList> ids;
  vtkNew<vtkCellArray> kept;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    if (!removed.count(static_cast<int>(faces->GetComponent(c, 0))))
    {
      surface->GetCellPoints(c, ids);
      kept->InsertNextCell(ids);
    }
  }
  auto open = vtkSmartPointer<vtkPolyData>::New();
  open->SetPoints(surface->GetPoints());
  open->SetPolys(kept);
  return open;
}

std::string ListFaces(const std::vector<ModelFace>& faces)
{
  std::string text;
  for (const ModelFace& face : faces)
  {
    text += (text.empty() ? "" : ", ") + face.Describe();
  }
  return text;
}

const ModelFace* FindFace(const std::vector<ModelFace>& faces, int id)
{
  for (const ModelFace& face : faces)
  {
    if (face.Id == id)
    {
      return &face;
    }
  }
  return nullptr;
}

} // namespace

vtkSmartPointer<vtkPolyData> RemoveCapFaces(vtkPolyData* surface, const std::vector<int>& capIds,
  std::vector<VesselEnd>& caps, const std::string& what)
{
  vtkDataArray* faces = FaceIdArray(surface);
  if (!faces || faces->GetNumberOfTuples() != surface->GetNumberOfCells())
  {
    throw InputError(what + ": --cap-ids needs a cell array ModelFaceID on the surface, and it has none");
  }
  const std::vector<ModelFace> described = ClassifyModelFaces(surface);
  std::string presentText;
  for (const ModelFace& face : described)
  {
    presentText += (presentText.empty() ? "" : ", ") + std::to_string(face.Id);
  }
  std::vector<int> chosen = capIds;
  if (chosen.empty())
  {
    std::vector<ModelFace> flat;
    for (const ModelFace& face : described)
    {
      if (face.IsCap)
      {
        flat.push_back(face);
      }
    }
    std::stable_sort(flat.begin(), flat.end(), [](const ModelFace& a, const ModelFace& b) { return a.Area > b.Area; });
    for (const ModelFace& face : flat)
    {
      chosen.push_back(face.Id);
    }
    if (chosen.size() < 2)
    {
      throw InputError(what + ": " + std::to_string(chosen.size()) + " of the ModelFaceID faces look like a flat cap (" +
        ListFaces(described) + "); an inlet and at least one outlet are needed: name the caps with --cap-ids INLET,OUTLET,...");
    }
  }
  for (int id : chosen)
  {
    if (!FindFace(described, id))
    {
      throw InputError(what + ": cap id " + std::to_string(id) + " is not a ModelFaceID of the surface (it has " + presentText + ")");
    }
  }
  if (std::set<int>(chosen.begin(), chosen.end()).size() != chosen.size())
  {
    throw InputError(what + ": --cap-ids lists a face twice");
  }
  if (chosen.size() < 2)
  {
    throw InputError(what + ": " + std::to_string(chosen.size()) + " cap face(s) (ModelFaceID " + presentText +
      "); an inlet and at least one outlet are needed");
  }
  caps.clear();
  for (int id : chosen)
  {
    caps.push_back(CapEnd(*FindFace(described, id)));
  }
  return WithoutFaces(surface, std::set<int>(chosen.begin(), chosen.end()));
}

vtkSmartPointer<vtkPolyData> RemoveCapFacesNear(vtkPolyData* surface, const std::vector<Eigen::Vector3d>& points,
  const std::vector<int>& capIds, std::vector<VesselEnd>& caps, const std::string& what)
{
  caps.clear();
  if (!capIds.empty() && !FaceIdArray(surface))
  {
    throw InputError(what + ": --cap-ids needs a cell array ModelFaceID on the surface, and it has none");
  }
  const std::vector<ModelFace> described = ClassifyModelFaces(surface);
  std::vector<const ModelFace*> candidates;
  for (const ModelFace& face : described)
  {
    const bool listed = std::find(capIds.begin(), capIds.end(), face.Id) != capIds.end();
    if (capIds.empty() ? face.IsCap : listed)
    {
      candidates.push_back(&face);
    }
  }
  for (int id : capIds)
  {
    if (!FindFace(described, id))
    {
      throw InputError(what + ": cap id " + std::to_string(id) + " is not a ModelFaceID of the surface");
    }
  }
  // Each point takes the cap whose centre it is nearest, within 1.5 cap
  // radii (what the boundary cutter asks of a point on an open rim).
  std::set<int> removed;
  for (const Eigen::Vector3d& p : points)
  {
    const ModelFace* best = nullptr;
    for (const ModelFace* face : candidates)
    {
      const double d = (p - face->Center).norm();
      if (d <= 1.5 * face->Radius && (!best || d / face->Radius < (p - best->Center).norm() / best->Radius))
      {
        best = face;
      }
    }
    if (best && removed.insert(best->Id).second)
    {
      caps.push_back(CapEnd(*best));
    }
  }
  if (removed.empty())
  {
    return surface;
  }
  return WithoutFaces(surface, removed);
}

std::vector<Eigen::Vector3d> EndpointsFromEnds(const std::vector<VesselEnd>& ends, const std::optional<Eigen::Vector3d>& inlet)
{
  std::vector<Eigen::Vector3d> points;
  size_t inletEnd = 0;
  if (inlet)
  {
    for (size_t k = 1; k < ends.size(); ++k)
    {
      if ((ends[k].Center - *inlet).norm() < (ends[inletEnd].Center - *inlet).norm())
      {
        inletEnd = k;
      }
    }
  }
  points.push_back(inlet ? *inlet : ends.empty() ? Eigen::Vector3d::Zero() : ends[inletEnd].Point);
  for (size_t k = 0; k < ends.size(); ++k)
  {
    if (k != inletEnd)
    {
      points.push_back(ends[k].Point);
    }
  }
  return points;
}

} // namespace fc
