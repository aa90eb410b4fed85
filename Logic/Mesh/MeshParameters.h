#pragma once
// How fine the lumen mesh is. Sizes follow the local vessel radius so a thin
// branch gets as many cells across as the trunk.
#include <algorithm>
#include <string>

namespace fc {

struct MeshParameters {
  // Edge length at the wall = local diameter / CellsAcrossDiameter. 8, not 10:
  // on the aorta the centerline moves 0.004 mm (0.256 -> 0.260 mm from VMTK's)
  // while extraction takes 1.3 instead of 2.4 s; Poiseuille's pressure drop
  // errs +1.0 instead of +0.7 % (measured, see Testing/Benchmark).
  double CellsAcrossDiameter = 8;
  // What the mesh serves. Pressure (`flow`): CellsAcrossDiameter everywhere,
  // for Poiseuille's pressure drop. Centerline (`extract`): the isobars'
  // centres hardly move with the resolution where the lumen keeps its
  // cross-section, so there StraightCellsAcrossDiameter (at most
  // CellsAcrossDiameter) suffices, and CellsAcrossDiameter is asked for only
  // where the cross-section changes (bifurcations, stenoses): the number of
  // tetrahedra then follows the surface and the branches, not the vessel's
  // length over its radius (ComputeWallSizes, SizeField.h).
  enum class SizeField { Pressure, Centerline };
  SizeField Purpose = SizeField::Pressure;
  double StraightCellsAcrossDiameter = 6;
  // Centerline only: WallRefinement where the cross-section does not change.
  // 6 and 2 by default (measured on this machine, with isobar centers
  // projected across their normals, IsobarCenter::ProjectedCentroid): 2.6 %
  // of R from VMTK's centerline on the open-ended aorta (bound 5 %), 3.2 % on
  // the closed one (bound 5 %), every phantom and rim test within its bound
  // (AortaOpenEndsAccuracyTest, PipelineAortaTest, Pipeline*Test). 6 and 3:
  // 4.4 % on the open aorta; 4 and 2 or 4 and 3: a path end more than R from
  // a sawtooth rim and points outside a tilted-rim torus. With area centroids
  // 8 and 1.25 was needed. --straight-cells-across / --straight-wall-refinement
  // trade accuracy for speed.
  double StraightWallRefinement = 2;
  // The surface is kept as given (TetGen -Y, much faster) when no more than 1 %
  // of its edges are longer than 1.5 x local diameter / MinimumCellsAcrossDiameter;
  // otherwise its wall is remeshed to edges no longer than the
  // MinimumCellsAcrossDiameter size (RemeshCoarseWall; before, TetGen refined
  // it) and the interior is sized from it as for a kept wall. 4, not 6 (chosen
  // when TetGen refined such walls): a wall TetGen refined came out at about
  // 0.6 of the size asked for (branches of R 1.5 mm: 0.42 mm edges for
  // 0.67 mm), and 4 gave the benchmark's decimated 12-outlet tree 196k
  // instead of 390k tetrahedra, 7.5 instead of 11.6 s (whole process), at the
  // same distance to its true axis (1.43 against 1.46 % of R); of the 30
  // accuracy figures of the flat-end, open-rim and labelmap tests one moved
  // (a stenosis, 0.024 to 0.037 % of R). At 3 an outlet of that tree went
  // unreached. Remeshed at 4, the tree takes 43k tetrahedra.
  double MinimumCellsAcrossDiameter = 4;
  // TetGen -q radius-edge ratio bound (> 1.1; smaller is better shaped, more cells).
  double RadiusEdgeRatio = 1.5;
  // TetGen -q minimum dihedral angle in degrees; 0 keeps TetGen's default.
  double MinDihedralAngle = 0;
  // Upper bound on edge lengths in mm; 0 derives sizes from the local radius only.
  double MaxEdgeLength = 0;
  // Edge length toward the axis / edge length at the wall (>= 1): the mesh is
  // finer at the wall, where the velocity gradient is largest.
  double WallRefinement = 1.25;
  // Decimate a surface much finer than the mesh needs before meshing
  // (CoarsenFineSurface, in the pipeline): the lumen mesh then follows the
  // mesh size, not the size of the input's triangles.
  bool CoarsenFineSurface = true;
  // A wall too coarse to keep (the slivers of a decimated model) is remeshed
  // to the MinimumCellsAcrossDiameter size and then kept (RemeshToEdgeLength,
  // SurfaceRemeshing.h); false leaves its refinement to TetGen, which splits
  // the slivers in place.
  bool RemeshCoarseWall = true;
  // Look for self-intersections before meshing (FindSelfIntersections, ~30 ms
  // on the aorta) and name a point where the surface crosses itself. Without
  // it a self-intersecting surface still fails with an error (TetGen's, or,
  // where TetGen crashes in the helper, the same search run afterwards); in
  // process (no TetGenExecutable) TetGen 1.5 may crash the program instead.
  bool CheckSelfIntersections = true;
  // The flowcenterline-tetgen helper that runs TetGen in a process of its own
  // (TetGenRunner.h; TetGenExecutable.h finds it), so that a TetGen crash is
  // an error, not the end of the program. Empty: TetGen runs in this process
  // (the library's default). The helper costs about 10 ms of CPU on the aorta
  // (its start, 0.4 MB of input, 2.2 MB of mesh), within the noise of a run.
  std::string TetGenExecutable;
  // Stop the helper after this many seconds; 0: no limit.
  double TetGenTimeoutSeconds = 0;
};

// The edge length asked for at the wall where the local vessel radius is
// localRadius: the diameter over CellsAcrossDiameter, at most MaxEdgeLength.
inline double WallEdgeLength(double localRadius, const MeshParameters& parameters)
{
  const double size = 2 * localRadius / parameters.CellsAcrossDiameter;
  return parameters.MaxEdgeLength > 0 ? std::min(size, parameters.MaxEdgeLength) : size;
}

// The edge length a wall must resolve to be meshed as it is (TetGen -Y), and
// that a coarser wall is refined to: the wall size at
// MinimumCellsAcrossDiameter instead of CellsAcrossDiameter.
inline double MinimumWallEdgeLength(double wallEdgeLength, const MeshParameters& parameters)
{
  return parameters.CellsAcrossDiameter / std::max(1.0, parameters.MinimumCellsAcrossDiameter) * wallEdgeLength;
}

// For a requested size coarser than MinimumCellsAcrossDiameter (the panel's
// and Slicer's "cells across" field): keep the surface as given whenever it
// already resolves the requested size.
inline void KeepSurfaceAtRequestedSize(MeshParameters& parameters)
{
  parameters.MinimumCellsAcrossDiameter =
    std::min(parameters.MinimumCellsAcrossDiameter, parameters.CellsAcrossDiameter);
}

} // namespace fc
