#pragma once
// Isobaric surfaces of a pressure field on a tetrahedral mesh, split into
// connected pieces: the output of marching tetrahedra and the input of the
// centerline tree. One piece is one cross-section of one vessel branch.
#include "TetFaces.h"

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

namespace fc {

struct IsobarPiece {
  int Level = 0;                       // index into IsobarSet::Levels
  double Pressure = 0;                 // the level's pressure
  Eigen::Vector3d AreaCentroid = Eigen::Vector3d::Zero();       // area-weighted centroid
  // Centroid of the piece projected on the plane across Normal (triangles
  // weighted by their signed area along Normal; the default center). Next to
  // a rough wall the isobars fold axially over each bump (paper-like flows
  // give flatness 0.7 at 5 % R wall noise): folds add area, and so pull the
  // area centroid, but cancel in projection, which depends only on the rim.
  Eigen::Vector3d ProjectedCentroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d MeanTriangleCenter = Eigen::Vector3d::Zero(); // paper eq. 8: plain mean of triangle centers
  double Area = 0;
  double EquivalentRadius = 0;         // sqrt(Area / pi)
  // Median of the mean edge lengths of the tetrahedra the piece was cut
  // from, each weighted by the area of the piece inside it: a piece not much
  // wider than the cells it cuts is no cross-section the mesh resolves.
  double CellSize = 0;
  Eigen::Vector3d Normal = Eigen::Vector3d::Zero(); // area-weighted unit normal, downstream (along -grad p)
  bool Closed = false;                 // no boundary edge: a bubble around a local extremum, not a cross-section
  // |sum of triangle area vectors| / Area: 1 for a flat piece, less for one
  // that bends around a flow divider or spans two lumens.
  double Flatness = 1;
  // The piece separates the inlet from an outlet: its high side reaches the
  // inlet cap through pressures >= its level and its low side reaches an
  // outlet cap through pressures below it. Caps on the wall around a local
  // pressure extremum (stagnation at a flow divider, wall noise) do not,
  // and neither does a piece cut by a cap (one touching a cap tetrahedron).
  bool CrossSection = true;
  int FirstTriangle = 0;               // triangles [FirstTriangle, FirstTriangle + NumberOfTriangles) of IsobarSet
  int NumberOfTriangles = 0;
};

// Which point of a piece stands for it in the tree.
enum class IsobarCenter { ProjectedCentroid, AreaCentroid, MeanTriangleCenter };

struct IsobarSet {
  std::vector<double> Levels;                 // ascending pressures
  std::vector<Eigen::Vector3d> Points;        // triangle vertices (on mesh edges)
  std::vector<std::array<int, 3>> Triangles;  // grouped by piece, normals downstream
  std::vector<int> TrianglePiece;             // piece index of each triangle
  std::vector<int> TriangleTetrahedron;       // mesh tetrahedron each triangle was cut from
  std::vector<IsobarPiece> Pieces;            // sorted by level, then by first mesh tet
  // The faces of the mesh the isobars were cut from: the isobar topology and
  // the tree need them, and further extractions on the same mesh reuse them.
  std::shared_ptr<const TetFaces> MeshFaces;

  const Eigen::Vector3d& Center(int piece, IsobarCenter center) const
  {
    switch (center)
    {
      case IsobarCenter::AreaCentroid: return this->Pieces[piece].AreaCentroid;
      case IsobarCenter::MeanTriangleCenter: return this->Pieces[piece].MeanTriangleCenter;
      default: return this->Pieces[piece].ProjectedCentroid;
    }
  }
};

} // namespace fc
