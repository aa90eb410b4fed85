#include "MarchingTetrahedra.h"
#include "DisjointSets.h"

#include "IsobarTopology.h"

#include "Errors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace fc {

namespace {


struct RawTriangle {
  std::array<int, 3> Vertices;
  int Level;
  int Tetrahedron;
};

} // namespace

IsobarSet ExtractIsobars(const TetMesh& mesh, const std::vector<double>& pressure,
  const std::vector<double>& levels, const Progress& progress, std::shared_ptr<const TetFaces> meshFaces)
{
  const int numberOfPoints = mesh.NumberOfPoints();
  if (static_cast<int>(pressure.size()) != numberOfPoints)
  {
    throw InputError("isobars: the pressure array has " + std::to_string(pressure.size()) +
      " values but the mesh has " + std::to_string(numberOfPoints) + " points");
  }
  for (int i = 0; i < numberOfPoints; ++i)
  {
    if (!std::isfinite(pressure[i]))
    {
      throw InputError("isobars: pressure at mesh point " + std::to_string(i) + " " +
        FormatPoint(mesh.Points[i].data()) + " is not finite");
    }
  }
  for (size_t m = 0; m < levels.size(); ++m)
  {
    if (!std::isfinite(levels[m]) || (m > 0 && !(levels[m] > levels[m - 1])))
    {
      throw InputError("isobars: pressure levels must be finite and strictly ascending (level " +
        std::to_string(m) + ")");
    }
  }

  IsobarSet result;
  result.Levels = levels;
  result.MeshFaces = std::move(meshFaces);
  if (levels.empty())
  {
    return result;
  }

  // A level crosses a triangle on 0 or 2 of its edges, so an isobar vertex on
  // a mesh boundary edge has an isobar edge on the boundary face beside it,
  // used by one isobar triangle only: the piece is open. Its vertices say
  // whether a piece is a cross-section or a closed bubble. The faces of one
  // tetrahedron only are the boundary (of any mesh, also a re-tetrahedralized one).
  if (!result.MeshFaces)
  {
    result.MeshFaces = std::make_shared<const TetFaces>(FindTetFaces(mesh));
  }
  std::unordered_set<unsigned long long> boundaryEdges;
  std::vector<char> onBoundary(static_cast<size_t>(numberOfPoints), 0);
  for (const TetFaces::Single& face : result.MeshFaces->Boundary)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = std::min(face.Vertices[k], face.Vertices[(k + 1) % 3]);
      const int b = std::max(face.Vertices[k], face.Vertices[(k + 1) % 3]);
      boundaryEdges.insert(static_cast<unsigned long long>(a) * numberOfPoints + b);
      onBoundary[a] = onBoundary[b] = 1;
    }
  }
  std::vector<char> vertexOnBoundary; // per isobar vertex

  // The levels an edge (a, b) with p[a] < p[b] crosses are those in
  // (p[a], p[b]]: a contiguous index range. All of them get their vertex the
  // first time the edge is seen, as a block; every tetrahedron sharing the
  // edge cuts it at the same levels, so every block vertex is used.
  std::unordered_map<unsigned long long, int> edgeFirstVertex;
  edgeFirstVertex.reserve(static_cast<size_t>(mesh.NumberOfTetrahedra()) * 2);
  auto firstLevelAbove = [&levels](double value) {
    return static_cast<int>(std::upper_bound(levels.begin(), levels.end(), value) - levels.begin());
  };
  auto edgeVertex = [&](int a, int b, int level) {
    if (pressure[a] > pressure[b] || (pressure[a] == pressure[b] && a > b))
    {
      std::swap(a, b);
    }
    const unsigned long long key = static_cast<unsigned long long>(a) * numberOfPoints + b;
    auto found = edgeFirstVertex.find(key);
    const int lo = firstLevelAbove(pressure[a]);
    if (found == edgeFirstVertex.end())
    {
      const int hi = firstLevelAbove(pressure[b]);
      const int first = static_cast<int>(result.Points.size());
      const Eigen::Vector3d& pa = mesh.Points[a];
      const Eigen::Vector3d& pb = mesh.Points[b];
      const double dp = pressure[b] - pressure[a];
      const char boundary = onBoundary[a] && onBoundary[b] &&
        boundaryEdges.count(static_cast<unsigned long long>(std::min(a, b)) * numberOfPoints + std::max(a, b));
      for (int m = lo; m < hi; ++m)
      {
        const double t = (levels[m] - pressure[a]) / dp;
        result.Points.push_back(pa + t * (pb - pa));
        vertexOnBoundary.push_back(boundary);
      }
      found = edgeFirstVertex.emplace(key, first).first;
    }
    return found->second + (level - lo);
  };

  std::vector<RawTriangle> triangles;
  for (int t = 0; t < mesh.NumberOfTetrahedra(); ++t)
  {
    if ((t & 4095) == 0)
    {
      progress.Check();
    }
    const std::array<int, 4>& tet = mesh.Tetrahedra[t];
    double pmin = pressure[tet[0]], pmax = pmin;
    for (int k = 1; k < 4; ++k)
    {
      pmin = std::min(pmin, pressure[tet[k]]);
      pmax = std::max(pmax, pressure[tet[k]]);
    }
    const int lo = firstLevelAbove(pmin);
    const int hi = firstLevelAbove(pmax);
    for (int m = lo; m < hi; ++m)
    {
      int below[4], above[4], nb = 0, na = 0;
      for (int k = 0; k < 4; ++k)
      {
        if (pressure[tet[k]] < levels[m])
        {
          below[nb++] = tet[k];
        }
        else
        {
          above[na++] = tet[k];
        }
      }
      // Downstream: from the high-pressure corners to the low-pressure ones.
      Eigen::Vector3d aboveCenter = Eigen::Vector3d::Zero(), belowCenter = Eigen::Vector3d::Zero();
      for (int k = 0; k < na; ++k) aboveCenter += mesh.Points[above[k]] / na;
      for (int k = 0; k < nb; ++k) belowCenter += mesh.Points[below[k]] / nb;
      const Eigen::Vector3d downstream = belowCenter - aboveCenter;

      auto addTriangle = [&](int v0, int v1, int v2) {
        const Eigen::Vector3d n = (result.Points[v1] - result.Points[v0]).cross(result.Points[v2] - result.Points[v0]);
        if (n.dot(downstream) < 0)
        {
          std::swap(v1, v2);
        }
        triangles.push_back({{v0, v1, v2}, m, t});
      };
      if (nb == 1 || na == 1)
      {
        const int apex = nb == 1 ? below[0] : above[0];
        const int* others = nb == 1 ? above : below;
        addTriangle(edgeVertex(apex, others[0], m), edgeVertex(apex, others[1], m), edgeVertex(apex, others[2], m));
      }
      else
      {
        // Quad on edges ac, ad, bd, bc (a, b below; c, d above).
        const int ac = edgeVertex(below[0], above[0], m);
        const int ad = edgeVertex(below[0], above[1], m);
        const int bd = edgeVertex(below[1], above[1], m);
        const int bc = edgeVertex(below[1], above[0], m);
        addTriangle(ac, ad, bd);
        addTriangle(ac, bd, bc);
      }
    }
  }

  // Connected pieces of each level (vertex ids never cross levels).
  const int numberOfVertices = static_cast<int>(result.Points.size());
  DisjointSets sets(numberOfVertices);
  for (const RawTriangle& triangle : triangles)
  {
    sets.Join(triangle.Vertices[0], triangle.Vertices[1]);
    sets.Join(triangle.Vertices[0], triangle.Vertices[2]);
  }
  progress.Check();

  // Number pieces by level, then by first appearance (tetrahedron order).
  std::vector<int> rootPiece(numberOfVertices, -1);
  std::vector<int> pieceLevel;
  std::vector<int> rawPiece(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i)
  {
    const int root = sets.Find(triangles[i].Vertices[0]);
    if (rootPiece[root] < 0)
    {
      rootPiece[root] = static_cast<int>(pieceLevel.size());
      pieceLevel.push_back(triangles[i].Level);
    }
    rawPiece[i] = rootPiece[root];
  }
  const int numberOfPieces = static_cast<int>(pieceLevel.size());
  std::vector<int> order(numberOfPieces);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return pieceLevel[a] < pieceLevel[b]; });
  std::vector<int> pieceIndex(numberOfPieces);
  for (int i = 0; i < numberOfPieces; ++i)
  {
    pieceIndex[order[i]] = i;
  }

  // Group triangles by piece (counting sort) and measure each piece.
  result.Pieces.resize(numberOfPieces);
  std::vector<int> count(numberOfPieces + 1, 0);
  for (size_t i = 0; i < triangles.size(); ++i)
  {
    ++count[pieceIndex[rawPiece[i]] + 1];
  }
  for (int p = 0; p < numberOfPieces; ++p)
  {
    result.Pieces[p].FirstTriangle = count[p];
    result.Pieces[p].NumberOfTriangles = count[p + 1];
    count[p + 1] += count[p];
  }
  result.Triangles.resize(triangles.size());
  result.TrianglePiece.resize(triangles.size());
  result.TriangleTetrahedron.resize(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i)
  {
    const int p = pieceIndex[rawPiece[i]];
    const int slot = count[p]++;
    result.Triangles[slot] = triangles[i].Vertices;
    result.TrianglePiece[slot] = p;
    result.TriangleTetrahedron[slot] = triangles[i].Tetrahedron;
    result.Pieces[p].Level = triangles[i].Level;
  }
  triangles.clear();
  triangles.shrink_to_fit();
  progress.Check();

  std::vector<char> hasBoundaryEdge(numberOfPieces, 0);
  for (size_t i = 0; i < result.Triangles.size(); ++i)
  {
    for (int v : result.Triangles[i])
    {
      hasBoundaryEdge[result.TrianglePiece[i]] |= vertexOnBoundary[v];
    }
  }

  std::vector<std::pair<double, double>> cellSizes; // per triangle of a piece: (its tetrahedron's mean edge, its area)
  for (int p = 0; p < numberOfPieces; ++p)
  {
    IsobarPiece& piece = result.Pieces[p];
    piece.Pressure = levels[piece.Level];
    piece.Closed = !hasBoundaryEdge[p];
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero(), plain = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    // sum of center x areaVector^T: times the normal, once known, the
    // triangles' centers weighted by their area projected on it.
    Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
    double area = 0;
    cellSizes.clear();
    for (int i = piece.FirstTriangle; i < piece.FirstTriangle + piece.NumberOfTriangles; ++i)
    {
      const auto& tet = mesh.Tetrahedra[result.TriangleTetrahedron[i]];
      double edges = 0;
      for (int m = 0; m < 4; ++m)
      {
        for (int k = m + 1; k < 4; ++k) edges += (mesh.Points[tet[m]] - mesh.Points[tet[k]]).norm();
      }
      const double cellSize = edges / 6.0;
      const auto& triangle = result.Triangles[i];
      const Eigen::Vector3d& a = result.Points[triangle[0]];
      const Eigen::Vector3d& b = result.Points[triangle[1]];
      const Eigen::Vector3d& c = result.Points[triangle[2]];
      const Eigen::Vector3d areaVector = 0.5 * (b - a).cross(c - a);
      const double triangleArea = areaVector.norm();
      cellSizes.push_back({ cellSize, triangleArea });
      const Eigen::Vector3d center = (a + b + c) / 3.0;
      weighted += triangleArea * center;
      plain += center;
      normal += areaVector;
      moments += center * areaVector.transpose();
      area += triangleArea;
    }
    piece.Area = area;
    piece.EquivalentRadius = std::sqrt(area / M_PI);
    // The area-weighted median, not the mean: on a wall of long slivers (a
    // decimated surface) the long tetrahedra along it, many but each cut in
    // a thin strip, would make every cross-section look narrower than a cell.
    if (!cellSizes.empty())
    {
      std::sort(cellSizes.begin(), cellSizes.end());
      double below = 0;
      piece.CellSize = cellSizes.back().first;
      for (const auto& [size, triangleArea] : cellSizes)
      {
        below += triangleArea;
        if (below >= 0.5 * area)
        {
          piece.CellSize = size;
          break;
        }
      }
    }
    piece.MeanTriangleCenter = plain / std::max(1, piece.NumberOfTriangles);
    piece.AreaCentroid = area > 0 ? Eigen::Vector3d(weighted / area) : piece.MeanTriangleCenter;
    const double normalLength = normal.norm();
    piece.Normal = normalLength > 0 ? Eigen::Vector3d(normal / normalLength) : Eigen::Vector3d::Zero();
    piece.Flatness = area > 0 ? normalLength / area : 1;
    // Divided by sum(areaVector) . Normal = |sum(areaVector)|, the projected area.
    piece.ProjectedCentroid =
      normalLength > 0 ? Eigen::Vector3d(moments * piece.Normal / normalLength) : piece.AreaCentroid;
  }
  progress.Check();
  MarkCrossSections(result, mesh, pressure);
  return result;
}

} // namespace fc
