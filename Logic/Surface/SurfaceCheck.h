#pragma once
// Topological checks of a triangle surface: holes (boundary edges), edges
// shared by more than two triangles, inconsistent orientation, separate
// pieces. The mesher needs one closed manifold piece; open-ended surfaces are
// described by their rims.
#include <Eigen/Core>

#include <vtkPolyData.h>
#include <vtkType.h>

#include <string>
#include <vector>

namespace fc {

struct SurfaceDefects {
  vtkIdType NumberOfTriangles = 0;
  vtkIdType NumberOfBoundaryEdges = 0;     // used by exactly one triangle
  vtkIdType NumberOfNonManifoldEdges = 0;  // used by more than two triangles
  vtkIdType NumberOfInconsistentEdges = 0; // used twice in the same direction
  int NumberOfComponents = 0;              // connected through shared edges
  vtkIdType LargestComponentTriangles = 0;

  // A point on one defect of each kind (edge midpoint; for components, a
  // point of a component other than the largest); meaningful when the
  // matching count is non-zero.
  Eigen::Vector3d BoundaryEdgeSample = Eigen::Vector3d::Zero();
  Eigen::Vector3d NonManifoldEdgeSample = Eigen::Vector3d::Zero();
  Eigen::Vector3d InconsistentEdgeSample = Eigen::Vector3d::Zero();
  Eigen::Vector3d OtherComponentSample = Eigen::Vector3d::Zero();

  bool IsClosedManifoldSingleComponent() const
  {
    return this->NumberOfTriangles > 0 && this->NumberOfBoundaryEdges == 0 &&
      this->NumberOfNonManifoldEdges == 0 && this->NumberOfComponents == 1;
  }
};

// Edges and components of the triangles of surface (other cells are ignored).
SurfaceDefects AnalyseSurface(vtkPolyData* surface);

// Throws fc::InputError "<what>: the surface is not closed: 14 boundary edges,
// one near (x, y, z)", "... is not manifold: ...", or "... has 3 separate
// components (largest 12,000 triangles; another near (x, y, z))".
void RequireClosedManifoldSingleComponent(vtkPolyData* surface, const std::string& what);

// The same checks except closedness, for surfaces whose open rims are about
// to be capped.
void RequireManifoldSingleComponent(vtkPolyData* surface, const std::string& what);

// The open rims of surface: closed loops of boundary edges, each as point ids
// in the direction the edges run in their triangles (so a cap closing the rim
// must run the other way). A rim that touches itself at a point is split
// there into simple loops; chains that do not close are left out.
std::vector<std::vector<vtkIdType>> FindOpenRims(vtkPolyData* surface);

// "12,000"
std::string FormatCount(long long count);

} // namespace fc
