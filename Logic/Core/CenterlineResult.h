#pragma once
// The product of the pipeline: the centerline as a tree of branch segments,
// each a sampled polyline with per-point attributes. Writers and measurements
// read only this.
#include "Boundary.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace fc {

// One branch segment: from the inlet or a bifurcation to a bifurcation or an
// outlet, sampled along its spline. Points run downstream (inlet to outlet).
struct CenterlineBranch {
  int Id = 0;                       // index in CenterlineResult::Branches
  int ParentId = -1;                // -1 for the branch that starts at the inlet
  std::vector<int> ChildIds;
  int EndBoundaryId = -1;           // outlet boundary id where the branch ends at an outlet, else -1

  std::vector<Eigen::Vector3d> Points;
  std::vector<double> Radius;           // maximum inscribed sphere radius: distance to the wall
  std::vector<double> EquivalentRadius; // sqrt(area / pi) of the isobar piece
  std::vector<double> Pressure;         // Pa
  std::vector<double> Abscissa;         // arc length from the inlet along the tree, mm

  double Length() const;
};

struct CenterlineResult {
  std::vector<CenterlineBranch> Branches;
  BoundaryList Boundaries;          // inlet first, then outlets

  // Branch ids from the inlet branch down to the branch that ends at the
  // given outlet boundary id; empty when no branch reaches it.
  std::vector<int> PathToOutlet(int outletBoundaryId) const;
  // The path as one polyline (shared points at junctions appear once).
  std::vector<Eigen::Vector3d> PathPoints(int outletBoundaryId) const;
};

} // namespace fc
