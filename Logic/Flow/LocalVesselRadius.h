#pragma once
// The radius of the vessel around each mesh point, for the pressure
// preconditioner: a thin branch conducts like a pipe of its own radius
// (R^2 / 8 mu), not like the trunk.
#include "TetMesh.h"

#include <Eigen/SparseCore>
#include <vector>

namespace fc {

// Distance from each point to the nearest wall point (boundary id WallId),
// propagated along the mesh edges of adjacency (any matrix with the point
// adjacency as its pattern) from nearest wall point to nearest wall point.
std::vector<double> WallDistance(const TetMesh& mesh, const Eigen::SparseMatrix<double>& adjacency);

// The wall distance at the ridge (the vessel axis) that steepest ascent of
// the wall distance reaches from each point: R on the whole cross-section of
// a pipe of radius R. A point with nothing uphill (a wall point among wall
// points) takes the radius of the nearest point that has one.
std::vector<double> LocalVesselRadius(const TetMesh& mesh, const Eigen::SparseMatrix<double>& adjacency);

} // namespace fc
