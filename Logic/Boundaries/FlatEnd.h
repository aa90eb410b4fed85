#pragma once
// A closed vessel end that is already flat: marching cubes or a segmentation
// cropped by the image box or the scissors leaves a planar face across the
// vessel (often oblique to its axis, with a chamfer at its rim). Such a face
// already is a cap; cutting a plane near it only meets its coplanar triangles.
#include "TriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace fc {

struct FlatEnd {
  bool Found = false;
  std::vector<int> Triangles; // the face's triangles
  std::vector<int> Rim;       // its boundary, mesh point ids in the direction the wall's edges run
  Eigen::Vector3d Center = Eigen::Vector3d::Zero(); // area centroid
  Eigen::Vector3d Normal = Eigen::Vector3d::UnitZ(); // outward (mesh oriented outward)
  double Area = 0;
  double Radius = 0; // sqrt(area / pi)
};

// The largest planar face (normals within 5 degrees, points within 5 % of the
// edge length of one plane) among the wall triangles within searchRadius of
// p, kept when it is a vessel end: bounded by one loop, round, meeting the
// wall at an edge (the surface just outside its rim turns by 30 degrees or
// more on average), and as wide as the vessel's section parallel to it a little
// further in when such a section can be made (not a flat patch on a smooth
// wall, nor a small flat spot on a rounded tip). mesh must be oriented
// outward.
FlatEnd FindFlatEnd(const TriangleMesh& mesh, const std::vector<std::vector<int>>& pointTriangles,
  const Eigen::Vector3d& p, double searchRadius);

} // namespace fc
