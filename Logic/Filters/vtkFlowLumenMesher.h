#pragma once
// vtkFlowLumenMesher: the vessel surface and its endpoints to the tetrahedral
// mesh of the lumen, the first stages of the flow-based centerline
// (fc::CutAndCapBoundaries, fc::CoarsenFineSurface, fc::MeshLumen underneath).
//
// Input 0: the vessel surface (vtkPolyData, mm), closed or open at the ends.
// Input 1 (optional): a vtkPointSet whose points are the endpoints, inlet
//   first, then the outlets; when connected it replaces SetEndpoints().
// Output 0: vtkUnstructuredGrid of the lumen, tetrahedra and boundary
//   triangles, cell data "BoundaryId" (-1 tetrahedra, 0 wall, 1 inlet, 2..
//   outlets in endpoint order) and the boundaries' centers, normals, areas
//   and radii in field data (fc::AddBoundaryFieldData): what
//   vtkSteadyFlowSolver reads.
// Output 1: the capped surface (vtkPolyData, cell data "BoundaryId", the same
//   field data): what the centerline's inscribed radius is measured on.
//
// Progress through UpdateProgress; SetAbortExecute(1) (from a ProgressEvent
// observer or another thread) stops the run at its next check with empty
// outputs. Bad input makes RequestData fail with a vtkErrorMacro; the
// message (fc::InputError or fc::ComputeError text) is GetErrorMessage().
#include "MeshParameters.h"

#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGridAlgorithm.h>

#include <atomic>
#include <string>

class vtkFlowLumenMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkFlowLumenMesher* New();
  vtkTypeMacro(vtkFlowLumenMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Inlet first, then one or more outlets (mm, the surface's coordinates).
  /// Used when input port 1 is not connected. Default: none. (vtkPoints are
  /// float unless SetDataTypeToDouble(): the requested points stored with the
  /// boundaries are then rounded.)
  void SetEndpoints(vtkPoints* endpoints);
  vtkPoints* GetEndpoints() { return this->Endpoints; }

  /// Edge length at the wall = local diameter / CellsAcrossDiameter (cells, default 8).
  void SetCellsAcrossDiameter(double value) { this->AssignParameter(this->Parameters.CellsAcrossDiameter, value); }
  double GetCellsAcrossDiameter() { return this->Parameters.CellsAcrossDiameter; }
  /// The surface is kept as given (TetGen -Y) when no more than 1 % of its edges are longer than 1.5 x local diameter / this (cells, default 6).
  void SetMinimumCellsAcrossDiameter(double value) { this->AssignParameter(this->Parameters.MinimumCellsAcrossDiameter, value); }
  double GetMinimumCellsAcrossDiameter() { return this->Parameters.MinimumCellsAcrossDiameter; }
  /// TetGen -q radius-edge ratio bound (> 1.1, default 1.5).
  void SetRadiusEdgeRatio(double value) { this->AssignParameter(this->Parameters.RadiusEdgeRatio, value); }
  double GetRadiusEdgeRatio() { return this->Parameters.RadiusEdgeRatio; }
  /// TetGen -q minimum dihedral angle (degrees; default 0: TetGen's own).
  void SetMinDihedralAngle(double value) { this->AssignParameter(this->Parameters.MinDihedralAngle, value); }
  double GetMinDihedralAngle() { return this->Parameters.MinDihedralAngle; }
  /// Upper bound on edge lengths (mm; default 0: from the local radius only).
  void SetMaxEdgeLength(double value) { this->AssignParameter(this->Parameters.MaxEdgeLength, value); }
  double GetMaxEdgeLength() { return this->Parameters.MaxEdgeLength; }
  /// Edge length toward the axis / edge length at the wall (>= 1, default 1.25).
  void SetWallRefinement(double value) { this->AssignParameter(this->Parameters.WallRefinement, value); }
  double GetWallRefinement() { return this->Parameters.WallRefinement; }
  /// Decimate a surface much finer than the mesh needs before meshing (default on).
  void SetCoarsenFineSurface(bool value) { this->AssignParameter(this->Parameters.CoarsenFineSurface, value); }
  bool GetCoarsenFineSurface() { return this->Parameters.CoarsenFineSurface; }
  vtkBooleanMacro(CoarsenFineSurface, bool);
  /// Remesh a wall too coarse to keep to the MinimumCellsAcrossDiameter size (default on; off: TetGen refines it).
  void SetRemeshCoarseWall(bool value) { this->AssignParameter(this->Parameters.RemeshCoarseWall, value); }
  bool GetRemeshCoarseWall() { return this->Parameters.RemeshCoarseWall; }
  vtkBooleanMacro(RemeshCoarseWall, bool);
  /// Look for self-intersections before meshing (default on; off only for surfaces known to be clean).
  void SetCheckSelfIntersections(bool value) { this->AssignParameter(this->Parameters.CheckSelfIntersections, value); }
  bool GetCheckSelfIntersections() { return this->Parameters.CheckSelfIntersections; }
  vtkBooleanMacro(CheckSelfIntersections, bool);

  /// The text of the last run's error (fc::InputError / fc::ComputeError), or "".
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }
  /// What it was: 0 none, 1 bad input (fc::InputError), 2 the stage could not finish (fc::ComputeError), 3 other.
  vtkGetMacro(ErrorKind, int);
  /// Whether the last run stopped on AbortExecute.
  bool GetCancelled() { return this->Cancelled; }
  /// How many times RequestData ran (for checking what a pipeline re-executes).
  vtkGetMacro(NumberOfExecutions, int);

  void SetAbortExecute(vtkTypeBool abort) override;
  vtkMTimeType GetMTime() override;

  /// What the mesh serves: on (default) the centerline, as `flowcenterline
  /// extract` meshes (fine only where the cross-section changes); off the
  /// pressure drop, as `flowcenterline flow` meshes (CellsAcrossDiameter everywhere).
  void SetMeshForCenterline(bool on)
  {
    this->AssignParameter(this->Parameters.Purpose,
      on ? fc::MeshParameters::SizeField::Centerline : fc::MeshParameters::SizeField::Pressure);
  }
  bool GetMeshForCenterline() const { return this->Parameters.Purpose == fc::MeshParameters::SizeField::Centerline; }

#ifndef __VTK_WRAP__
  const fc::MeshParameters& GetParameters() const { return this->Parameters; }
  void SetParameters(const fc::MeshParameters& parameters);
#endif

protected:
  vtkFlowLumenMesher();
  ~vtkFlowLumenMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

  template <class T>
  void AssignParameter(T& field, T value)
  {
    if (!(field == value))
    {
      field = value;
      this->Modified();
    }
  }

  fc::MeshParameters Parameters;
  vtkSmartPointer<vtkPoints> Endpoints;
  std::string ErrorMessage;
  int ErrorKind = 0;
  bool Cancelled = false;
  int NumberOfExecutions = 0;
  std::atomic<bool> CancelFlag{ false };

private:
  vtkFlowLumenMesher(const vtkFlowLumenMesher&) = delete;
  void operator=(const vtkFlowLumenMesher&) = delete;
};
