#pragma once
// The faces of a model that carries the cell array "ModelFaceID" (what
// SimVascular writes: one wall face per vessel, one flat cap per end), told
// apart by their shape: a cap is a planar disk whose rim is a sharp crease
// with the wall; every other face is wall.
#include <Eigen/Core>

#include <vtkPolyData.h>

#include <string>
#include <vector>

namespace fc {

struct ModelFace {
  int Id = 0;
  double Area = 0;
  Eigen::Vector3d Center = Eigen::Vector3d::Zero(); // area centroid
  double Radius = 0;                                // of the disk of the same area
  int Pieces = 0;                                   // edge-connected pieces of its triangles
  int BoundaryLoops = 0;                            // loops of edges it shares with other faces or nothing
  int EulerCharacteristic = 0;                      // V - E + F (1 for a disk)
  double PlaneDeviation = 0;                        // largest distance of its points from their best-fit plane, / Radius
  double RimCreaseDegrees = 0;                      // mean angle between its normals and its neighbours' across the rim
  bool IsCap = false;

  // "ModelFaceID 3 (area 12.5 mm^2, a flat disk)" or "... (a tube: 2 rims)".
  std::string Describe() const;
};

// Every face of surface, by increasing id (empty without ModelFaceID). A cap
// is one piece, one boundary loop, Euler characteristic 1, within 5 % of its
// radius of a plane, and meets its neighbours at more than 45 degrees.
std::vector<ModelFace> ClassifyModelFaces(vtkPolyData* surface);

} // namespace fc
