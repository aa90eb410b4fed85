#pragma once
// A vessel surface much finer than the lumen mesh needs (a segmentation
// exported at voxel size, a subdivided model) would make TetGen keep every
// small triangle (-Y) and fill the lumen with tetrahedra of that size: the
// aorta subdivided to 207k triangles took 23 s and 570 MB instead of 1.4 s.
// The surface is coarsened toward the mesh size first, as SlicerVMTK
// decimates its input by default, and its ends are cut and capped again.
#include "CappedSurface.h"
#include "MeshParameters.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace fc {

// `surface` decimated (vtkQuadricDecimation, volume preserving) toward the
// mesh size that `parameters` ask for on `capped`, the same surface cut and
// capped: every point of each within 5 % of the thinnest vessel's radius of
// the other, as many open rims. Null when the wall of `capped` holds fewer
// than 7 times the triangles the mesh size needs (the aorta as VMTK ships it:
// 2.4 times), or when no decimation keeps the surface's shape and topology
// (closed or open the same way, manifold, one piece, consistently oriented,
// free of self-intersections): the caller then meshes the surface as given.
vtkSmartPointer<vtkPolyData> CoarsenFineSurface(vtkPolyData* surface, const CappedSurface& capped,
  const MeshParameters& parameters);

} // namespace fc
