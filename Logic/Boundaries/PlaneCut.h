#pragma once
// Cutting the tip off a vessel end with a plane: find the triangles on the
// far side of the plane that are connected to the endpoint (and only those),
// the loop where the plane crosses them, and, once accepted, split the
// straddling triangles exactly at the plane and drop the tip.
#include "TriangleMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace fc {

struct CutPlane {
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d Normal = Eigen::Vector3d::UnitZ(); // unit, toward the tip that is removed
};

struct PlaneCutTrial {
  bool Valid = false;
  std::string Problem; // why the trial is not valid
  CutPlane Plane;

  // A point of the section: a mesh point that lies on the plane (after
  // snapping) or the crossing of the plane with mesh edge (A, B).
  struct Node {
    int Vertex = -1;
    int A = -1, B = -1;
    Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  };
  std::vector<Node> Loop; // in the direction the cut wall's edges run

  Eigen::Vector3d LoopCentroid = Eigen::Vector3d::Zero(); // area centroid of the section
  double LoopArea = 0;
  double LoopRadius = 0;    // sqrt(area / pi)
  double LoopMaxRadius = 0; // largest distance of a loop node from the centroid
  double TipHeight = 0;     // largest distance of a removed point above the plane
  double RegionArea = 0;    // area of the triangles that are removed or split
  std::vector<int> Region;  // those triangles

  // Per mesh point: +1 beyond the plane, 0 on it (within the snap tolerance),
  // -1 on the kept side.
  std::vector<signed char> Side;
  std::vector<double> Distance; // signed distance of each mesh point to the plane
  int ReachedLabel = -1;         // label of another boundary's cap the tip ran into
};

// Does not change mesh. seedTriangle: a triangle of the tip (nearest to the
// endpoint). Points closer than snapTolerance to the plane count as on it,
// which keeps slivers out of the split. maxRegionTriangles bounds the tip.
PlaneCutTrial TryPlaneCut(const TriangleMesh& mesh, const std::vector<std::vector<int>>& pointTriangles,
  const CutPlane& plane, int seedTriangle, double snapTolerance, int maxRegionTriangles);

// Applies a valid trial made on this mesh: moves the points within the snap
// tolerance onto the plane, splits the straddling triangles, removes the tip.
// Returns the new rim as point ids, in the direction the wall's edges run.
std::vector<int> ApplyPlaneCut(TriangleMesh& mesh, const PlaneCutTrial& trial);

} // namespace fc
