#pragma once
// The point of triangle abc nearest to p: what the cap's rim search and the
// remesher's projection onto the input surface both ask.
#include <Eigen/Core>

namespace fc {

Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c);

} // namespace fc
