#pragma once
// The pieces of a lumen mesh, tetrahedra joined through shared faces. A rough
// wall can leave pockets of lumen that touch the rest only along an edge or
// at a point: TetGen meshes them as pieces of their own, which no flow from
// the inlet reaches and whose pressure the solver cannot determine.
#include "TetMesh.h"

#include <Eigen/Core>
#include <string>

namespace fc {

struct DroppedMeshPieces {
  int Pieces = 0;                 // pieces dropped
  int Tetrahedra = 0;             // their tetrahedra
  double Volume = 0;              // their volume, mm^3
  Eigen::Vector3d Sample = Eigen::Vector3d::Zero(); // a point of the largest
  std::string Describe() const;   // for a note; empty when nothing was dropped
};

// Keeps the piece the inlet's faces are on, renumbering points and dropping
// the other pieces' tetrahedra and boundary faces. Throws ComputeError naming
// the boundary and a point of it when the inlet is on more than one piece or
// an outlet is not on the inlet's piece (the lumen falls apart there).
DroppedMeshPieces KeepInletPiece(TetMesh& mesh);

} // namespace fc
