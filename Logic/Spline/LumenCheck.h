#pragma once
// Is the centerline inside the vessel? Every point of every branch is looked
// up in the lumen mesh (the tetrahedra the flow was solved on).
#include "CenterlineResult.h"
#include "TetMesh.h"

#include <Eigen/Core>
#include <vector>

namespace fc {

struct PointOutsideLumen {
  int Branch = 0;
  int Point = 0;
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
};

// The points of `centerline` that lie in no tetrahedron of `lumen`. A point
// on the wall or on a cap counts as inside: the barycentric tolerance is
// relativeTolerance (of the tetrahedron's own coordinates), which lets the
// cap-center end points through.
std::vector<PointOutsideLumen> FindPointsOutsideLumen(const CenterlineResult& centerline, const TetMesh& lumen,
  double relativeTolerance = 1e-6);

} // namespace fc
