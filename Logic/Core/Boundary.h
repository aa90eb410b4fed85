#pragma once
// What the flow needs to know about one inlet or outlet once it has been cut
// and capped: where it is, which way it faces, how large it is.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace fc {

// Boundary ids, stored as the "BoundaryId" cell array on capped surfaces and
// as the face tag of the tetrahedral mesh: 0 is the vessel wall, 1 the inlet,
// 2, 3, ... the outlets in the order the user gave them.
enum : int { WallId = 0, InletId = 1, FirstOutletId = 2 };

struct Boundary {
  int Id = InletId;
  std::string Name;         // "inlet", "outlet 1", ...
  Eigen::Vector3d Center;   // area centroid of the cap
  Eigen::Vector3d Normal;   // unit normal pointing out of the lumen
  double Area = 0;          // cap area
  double Radius = 0;        // sqrt(Area / pi)
  Eigen::Vector3d RequestedPoint; // the point the user (or detection) gave
};

using BoundaryList = std::vector<Boundary>;

} // namespace fc
