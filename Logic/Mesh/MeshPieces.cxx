#include "MeshPieces.h"

#include "Boundary.h"
#include "DisjointSets.h"
#include "Errors.h"
#include "FaceKey.h"
#include "TetFaces.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>

namespace fc {

std::string DroppedMeshPieces::Describe() const
{
  if (this->Pieces == 0)
  {
    return std::string();
  }
  char text[320];
  std::snprintf(text, sizeof(text),
    "the lumen mesh had %d loose piece(s) that touch the rest only along an edge or at a point (%d tetrahedra, "
    "%.3g mm^3 in all, one near %s): no flow reaches them, they are left out",
    this->Pieces, this->Tetrahedra, this->Volume, FormatPoint(this->Sample.data()).c_str());
  return text;
}

DroppedMeshPieces KeepInletPiece(TetMesh& mesh)
{
  const int n = mesh.NumberOfTetrahedra();
  // Tetrahedra joined through the faces they share; each boundary face's
  // piece through the one tetrahedron it bounds.
  const TetFaces tetFaces = FindTetFaces(mesh);
  DisjointSets pieces(n);
  for (const TetFaces::Shared& face : tetFaces.Interior)
  {
    pieces.Join(face.T, face.U);
  }
  std::unordered_map<FaceKey, int, FaceKeyHash> boundaryTet;
  boundaryTet.reserve(tetFaces.Boundary.size());
  for (const TetFaces::Single& face : tetFaces.Boundary)
  {
    boundaryTet.emplace(FaceKey{ face.Vertices[0], face.Vertices[1], face.Vertices[2] }, face.T);
  }
  std::vector<int> facePiece(mesh.Faces.size(), -1);
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    const auto& face = mesh.Faces[f];
    auto it = boundaryTet.find(SortedFaceKey(face[0], face[1], face[2]));
    if (it != boundaryTet.end())
    {
      facePiece[f] = pieces.Find(it->second);
    }
  }
  int inletPiece = -1;
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    if (mesh.FaceBoundaryIds[f] != InletId || facePiece[f] < 0) continue;
    if (inletPiece >= 0 && facePiece[f] != inletPiece)
    {
      const Eigen::Vector3d& p = mesh.Points[mesh.Faces[f][0]];
      throw ComputeError("the lumen mesh falls apart at the inlet: its cap lies on two separate pieces of the lumen (near " +
        FormatPoint(p.data()) + ")");
    }
    inletPiece = facePiece[f];
  }
  if (inletPiece < 0)
  {
    throw ComputeError("the lumen mesh has no inlet face");
  }
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    if (mesh.FaceBoundaryIds[f] >= FirstOutletId && facePiece[f] != inletPiece)
    {
      const Eigen::Vector3d& p = mesh.Points[mesh.Faces[f][0]];
      throw ComputeError("the lumen mesh falls apart: outlet " + std::to_string(mesh.FaceBoundaryIds[f] - FirstOutletId + 1) +
        " is not connected to the inlet through the lumen (its cap near " + FormatPoint(p.data()) + ")");
    }
  }

  DroppedMeshPieces dropped;
  std::unordered_map<int, double> pieceVolume;
  for (int t = 0; t < n; ++t)
  {
    const int piece = pieces.Find(t);
    if (piece != inletPiece)
    {
      pieceVolume[piece] += mesh.TetrahedronVolume(t);
      ++dropped.Tetrahedra;
    }
  }
  if (pieceVolume.empty())
  {
    return dropped;
  }
  dropped.Pieces = static_cast<int>(pieceVolume.size());
  int largest = -1;
  double largestVolume = -1;
  for (const auto& [piece, volume] : pieceVolume)
  {
    dropped.Volume += volume;
    if (volume > largestVolume)
    {
      largest = piece;
      largestVolume = volume;
    }
  }
  dropped.Sample = mesh.Points[mesh.Tetrahedra[largest][0]];

  // Compact: kept tetrahedra, their points renumbered, faces of the kept piece.
  std::vector<int> newIndex(mesh.Points.size(), -1);
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 4>> tetrahedra;
  auto renumber = [&](int i) {
    if (newIndex[i] < 0)
    {
      newIndex[i] = static_cast<int>(points.size());
      points.push_back(mesh.Points[i]);
    }
    return newIndex[i];
  };
  for (int t = 0; t < n; ++t)
  {
    if (pieces.Find(t) != inletPiece) continue;
    const auto& tet = mesh.Tetrahedra[t];
    tetrahedra.push_back({ renumber(tet[0]), renumber(tet[1]), renumber(tet[2]), renumber(tet[3]) });
  }
  std::vector<std::array<int, 3>> faces;
  std::vector<int> faceIds;
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    if (facePiece[f] != inletPiece) continue;
    const auto& face = mesh.Faces[f];
    faces.push_back({ newIndex[face[0]], newIndex[face[1]], newIndex[face[2]] });
    faceIds.push_back(mesh.FaceBoundaryIds[f]);
  }
  mesh.Points = std::move(points);
  mesh.Tetrahedra = std::move(tetrahedra);
  mesh.Faces = std::move(faces);
  mesh.FaceBoundaryIds = std::move(faceIds);
  return dropped;
}

} // namespace fc
