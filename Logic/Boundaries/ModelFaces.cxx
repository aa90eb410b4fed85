#include "ModelFaces.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>

namespace fc {

namespace {

// Deliberately loose: SimVascular's caps are planar to rounding, a cap that
// went through a mesher may bulge a little; a wall patch bulges by far more
// than 5 % of its radius or meets the next wall face smoothly.
constexpr double MaximumPlaneDeviation = 0.05;
constexpr double MinimumRimCreaseDegrees = 45;

int FindRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

int CountSets(std::vector<int>& parent, const std::vector<int>& members)
{
  std::set<int> roots;
  for (int m : members)
  {
    roots.insert(FindRoot(parent, m));
  }
  return static_cast<int>(roots.size());
}

void Join(std::vector<int>& parent, int a, int b)
{
  a = FindRoot(parent, a);
  b = FindRoot(parent, b);
  if (a != b)
  {
    parent[std::max(a, b)] = std::min(a, b);
  }
}

} // namespace

std::string ModelFace::Describe() const
{
  char text[200];
  std::string shape;
  if (this->IsCap)
  {
    shape = "a flat cap";
  }
  else if (this->Pieces != 1)
  {
    shape = std::to_string(this->Pieces) + " pieces";
  }
  else if (this->BoundaryLoops != 1 || this->EulerCharacteristic != 1)
  {
    shape = this->BoundaryLoops == 2 && this->EulerCharacteristic == 0 ? "a tube" : std::to_string(this->BoundaryLoops) + " rims";
  }
  else if (this->PlaneDeviation > MaximumPlaneDeviation)
  {
    std::snprintf(text, sizeof text, "a disk, not flat: %.0f %% of its radius off its plane", 100 * this->PlaneDeviation);
    shape = text;
  }
  else
  {
    std::snprintf(text, sizeof text, "a flat patch meeting its neighbours at %.0f degrees", this->RimCreaseDegrees);
    shape = text;
  }
  std::snprintf(text, sizeof text, "ModelFaceID %d (area %.3g mm^2, ", this->Id, this->Area);
  return text + shape + ")";
}

std::vector<ModelFace> ClassifyModelFaces(vtkPolyData* surface)
{
  std::vector<ModelFace> faces;
  vtkDataArray* ids = surface ? surface->GetCellData()->GetArray("ModelFaceID") : nullptr;
  if (!ids || ids->GetNumberOfTuples() != surface->GetNumberOfCells())
  {
    return faces;
  }
  // Triangles with their face id and unit normal.
  struct Triangle {
    vtkIdType Points[3];
    int Face;
    Eigen::Vector3d Normal;
  };
  std::vector<Triangle> triangles;
  vtkNew<vtkIdList> cell;
  std::map<int, size_t> index;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, cell);
    if (cell->GetNumberOfIds() != 3)
    {
      continue;
    }
    Triangle t;
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k)
    {
      t.Points[k] = cell->GetId(k);
      surface->GetPoint(t.Points[k], p[k].data());
    }
    t.Face = static_cast<int>(ids->GetComponent(c, 0));
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    const double doubleArea = n.norm();
    t.Normal = doubleArea > 0 ? Eigen::Vector3d(n / doubleArea) : Eigen::Vector3d::Zero();
    if (!index.count(t.Face))
    {
      index[t.Face] = 0;
    }
    triangles.push_back(t);
  }
  for (auto& entry : index)
  {
    entry.second = faces.size();
    ModelFace face;
    face.Id = entry.first;
    faces.push_back(face);
  }

  // Edge uses: the triangles on each undirected edge.
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<int>> edges;
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      vtkIdType a = triangles[t].Points[k], b = triangles[t].Points[(k + 1) % 3];
      edges[{ std::min(a, b), std::max(a, b) }].push_back(static_cast<int>(t));
    }
  }

  struct Tally {
    std::set<vtkIdType> Points;
    long long Edges = 0, Triangles = 0;
    std::vector<int> Members;                        // its triangles
    std::vector<std::pair<vtkIdType, vtkIdType>> Rim; // edges with no other triangle of the face
    double CreaseSum = 0;
    int CreaseCount = 0;
    Eigen::Vector3d Moment = Eigen::Vector3d::Zero();
  };
  std::vector<Tally> tallies(faces.size());
  std::vector<int> parent(triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    const Triangle& tri = triangles[t];
    Tally& tally = tallies[index[tri.Face]];
    ModelFace& face = faces[index[tri.Face]];
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k)
    {
      surface->GetPoint(tri.Points[k], p[k].data());
      tally.Points.insert(tri.Points[k]);
    }
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    face.Area += area;
    tally.Moment += area * (p[0] + p[1] + p[2]) / 3.0;
    ++tally.Triangles;
    tally.Members.push_back(static_cast<int>(t));
  }
  for (const auto& [edge, users] : edges)
  {
    std::map<int, std::vector<int>> byFace;
    for (int t : users)
    {
      byFace[triangles[t].Face].push_back(t);
    }
    for (const auto& [faceId, own] : byFace)
    {
      Tally& tally = tallies[index[faceId]];
      ++tally.Edges;
      for (size_t k = 1; k < own.size(); ++k)
      {
        Join(parent, own[0], own[k]);
      }
      if (own.size() == 1)
      {
        tally.Rim.push_back(edge);
        for (int other : users)
        {
          if (triangles[other].Face != faceId)
          {
            const double cosine = std::clamp(triangles[own[0]].Normal.dot(triangles[other].Normal), -1.0, 1.0);
            tally.CreaseSum += std::acos(cosine) * 180.0 / M_PI;
            ++tally.CreaseCount;
          }
        }
      }
    }
  }

  for (size_t f = 0; f < faces.size(); ++f)
  {
    ModelFace& face = faces[f];
    Tally& tally = tallies[f];
    face.Center = tally.Moment / std::max(face.Area, 1e-300);
    face.Radius = std::sqrt(face.Area / M_PI);
    face.Pieces = CountSets(parent, tally.Members);
    face.EulerCharacteristic = static_cast<int>(static_cast<long long>(tally.Points.size()) - tally.Edges + tally.Triangles);
    // Loops of the rim: connected pieces of its edge graph.
    std::map<vtkIdType, int> rimPoint;
    for (const auto& edge : tally.Rim)
    {
      rimPoint.emplace(edge.first, static_cast<int>(rimPoint.size()));
      rimPoint.emplace(edge.second, static_cast<int>(rimPoint.size()));
    }
    std::vector<int> rimParent(rimPoint.size());
    std::iota(rimParent.begin(), rimParent.end(), 0);
    for (const auto& edge : tally.Rim)
    {
      Join(rimParent, rimPoint[edge.first], rimPoint[edge.second]);
    }
    std::vector<int> all(rimParent.size());
    std::iota(all.begin(), all.end(), 0);
    face.BoundaryLoops = CountSets(rimParent, all);
    // Best-fit plane of the points: the smallest principal axis.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> points;
    for (vtkIdType id : tally.Points)
    {
      Eigen::Vector3d p;
      surface->GetPoint(id, p.data());
      points.push_back(p);
      mean += p;
    }
    mean /= std::max<double>(1, static_cast<double>(points.size()));
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points)
    {
      covariance += (p - mean) * (p - mean).transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Vector3d normal = solver.eigenvectors().col(0);
    double deviation = 0;
    for (const Eigen::Vector3d& p : points)
    {
      deviation = std::max(deviation, std::fabs((p - mean).dot(normal)));
    }
    face.PlaneDeviation = deviation / std::max(face.Radius, 1e-300);
    // A rim with no neighbour (an open model) gives no evidence either way.
    face.RimCreaseDegrees = tally.CreaseCount ? tally.CreaseSum / tally.CreaseCount : 90.0;
    face.IsCap = face.Pieces == 1 && face.BoundaryLoops == 1 && face.EulerCharacteristic == 1 &&
      face.PlaneDeviation <= MaximumPlaneDeviation && face.RimCreaseDegrees > MinimumRimCreaseDegrees;
  }
  return faces;
}

} // namespace fc
