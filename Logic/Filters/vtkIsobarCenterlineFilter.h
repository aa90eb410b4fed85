#pragma once
// vtkIsobarCenterlineFilter: the centerline from a solved pressure field:
// isobars -> tree -> Catmull-Rom splines (fc::ExtractCenterlineDetails), and
// the maximum inscribed sphere radius along it (fc::ComputeInscribedRadius).
//
// Input 0: vtkUnstructuredGrid with point data "pressure": vtkSteadyFlowSolver's
//   output or a saved flow.vtu (vtkXMLUnstructuredGridReader). The mesh, the
//   boundary faces and the inlet and outlets are rebuilt from the grid alone
//   (fc::TetMeshFromFlowFieldGrid), so changing only the parameters below
//   re-runs only this filter.
// Input 1 (optional): the capped surface (vtkFlowLumenMesher's output 1) to
//   measure the inscribed radius on, as `flowcenterline extract` does;
//   without it, the grid's wall triangles (identical where TetGen kept the
//   surface, its refinement of it otherwise).
// Output 0: the centerline as centerline.vtp (fc::BuildCenterlinePolyData):
//   one polyline per branch segment, point data Radius, EquivalentRadius,
//   Pressure, Abscissa (+ VMTK's aliases), cell data BranchId, ParentBranchId,
//   EndBoundaryId.
// Output 1: isobaric surfaces, cell data Level, Piece, Pressure: with
//   NumberOfDisplayIsobars > 0 that many uniform levels (as isobars.vtp of
//   `extract`), with 0 every piece of the level set the centerline was built from.
//
// Progress, AbortExecute, errors and GetErrorMessage() as vtkFlowLumenMesher.
#include "CenterlineExtraction.h"

#include <vtkPolyDataAlgorithm.h>

#include <atomic>
#include <string>

class vtkIsobarCenterlineFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkIsobarCenterlineFilter* New();
  vtkTypeMacro(vtkIsobarCenterlineFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Pressure levels of the first pass (default 0: about one per half radius of length; else 2..100000).
  void SetNumberOfLevels(int value) { this->AssignParameter(this->Parameters.NumberOfLevels, value); }
  int GetNumberOfLevels() { return this->Parameters.NumberOfLevels; }
  /// 0 uniform in pressure (paper eq. 7), 1 even in arc length (default).
  void SetLevelPlacement(int value) { this->AssignParameter(this->Parameters.Placement, static_cast<fc::LevelPlacement>(value)); }
  int GetLevelPlacement() { return static_cast<int>(this->Parameters.Placement); }
  /// Arc-length placement: one level every factor x local radius (radii, (0, 10], default 0.25).
  void SetArcLengthStepFactor(double value) { this->AssignParameter(this->Parameters.ArcLengthStepFactor, value); }
  double GetArcLengthStepFactor() { return this->Parameters.ArcLengthStepFactor; }
  /// The paper's variant: march on a Delaunay tetrahedralization of the pressure samples (default off).
  void SetRetetrahedralizeSamples(bool value) { this->AssignParameter(this->Parameters.RetetrahedralizeSamples, value); }
  bool GetRetetrahedralizeSamples() { return this->Parameters.RetetrahedralizeSamples; }
  vtkBooleanMacro(RetetrahedralizeSamples, bool);
  /// q': slivers at or below it are dropped when retetrahedralizing ([0, 1), default 0.1).
  void SetMinimumTetrahedronQuality(double value) { this->AssignParameter(this->Parameters.MinimumTetrahedronQuality, value); }
  double GetMinimumTetrahedronQuality() { return this->Parameters.MinimumTetrahedronQuality; }
  /// Center of an isobar piece: 0 area centroid (default), 1 mean triangle center.
  void SetIsobarCenter(int value) { this->AssignParameter(this->Parameters.Tree.Center, static_cast<fc::IsobarCenter>(value)); }
  int GetIsobarCenter() { return static_cast<int>(this->Parameters.Tree.Center); }
  /// How a piece finds its parent: 0 nearest center within R' (default, paper), 1 among pieces joined through the tetrahedra.
  void SetLinkRule(int value) { this->AssignParameter(this->Parameters.Tree.Link, static_cast<fc::TreeLinkRule>(value)); }
  int GetLinkRule() { return static_cast<int>(this->Parameters.Tree.Link); }
  /// R' = factor x max(equivalent radius of child, of parent) (radii, default 2.5).
  void SetLinkRadiusFactor(double value) { this->AssignParameter(this->Parameters.Tree.LinkRadiusFactor, value); }
  double GetLinkRadiusFactor() { return this->Parameters.Tree.LinkRadiusFactor; }
  /// A leaf reaches an outlet within factor x max(leaf radius, cap radius) of its cap center (radii, default 2).
  void SetOutletReachFactor(double value) { this->AssignParameter(this->Parameters.Tree.OutletReachFactor, value); }
  double GetOutletReachFactor() { return this->Parameters.Tree.OutletReachFactor; }
  /// Join the root to the inlet cap center and each leaf to its outlet cap center (default on).
  void SetConnectCaps(bool value) { this->AssignParameter(this->Parameters.Tree.ConnectCaps, value); }
  bool GetConnectCaps() { return this->Parameters.Tree.ConnectCaps; }
  vtkBooleanMacro(ConnectCaps, bool);
  /// Thinning Thres1 on the angle p(i-2)p(i-1), p(i+1)p(i+2) (degrees, default 75; 180 disables).
  void SetThinningAngleDegrees(double value) { this->AssignParameter(this->Parameters.Tree.ThinningAngleDegrees, value); }
  double GetThinningAngleDegrees() { return this->Parameters.Tree.ThinningAngleDegrees; }
  /// Thinning Thres2 = factor x local radius on dist(p(i-1), p(i)) (radii, default 0.25; 0 disables).
  void SetThinningDistanceFactor(double value) { this->AssignParameter(this->Parameters.Tree.ThinningDistanceFactor, value); }
  double GetThinningDistanceFactor() { return this->Parameters.Tree.ThinningDistanceFactor; }
  /// Taubin smoothing passes over the inner nodes of each branch (default 1).
  void SetSmoothingIterations(int value) { this->AssignParameter(this->Parameters.Tree.SmoothingIterations, value); }
  int GetSmoothingIterations() { return this->Parameters.Tree.SmoothingIterations; }
  /// Closed pieces (bubbles) are no cross-sections (default on).
  void SetIgnoreClosedPieces(bool value) { this->AssignParameter(this->Parameters.Tree.IgnoreClosedPieces, value); }
  bool GetIgnoreClosedPieces() { return this->Parameters.Tree.IgnoreClosedPieces; }
  vtkBooleanMacro(IgnoreClosedPieces, bool);
  /// Pieces that separate no inlet from an outlet are no cross-sections (default on).
  void SetIgnoreNonCrossSections(bool value) { this->AssignParameter(this->Parameters.Tree.IgnoreNonCrossSections, value); }
  bool GetIgnoreNonCrossSections() { return this->Parameters.Tree.IgnoreNonCrossSections; }
  vtkBooleanMacro(IgnoreNonCrossSections, bool);
  /// Nodes closer than factor x radius to a daughter are dropped before a split (radii, default 1.3; 0 keeps the split).
  void SetJunctionBackoffFactor(double value) { this->AssignParameter(this->Parameters.Tree.JunctionBackoffFactor, value); }
  double GetJunctionBackoffFactor() { return this->Parameters.Tree.JunctionBackoffFactor; }
  /// Splits closer than factor x the upstream split's radius are one split (radii, default 1.5).
  void SetJunctionMergeFactor(double value) { this->AssignParameter(this->Parameters.Tree.JunctionMergeFactor, value); }
  double GetJunctionMergeFactor() { return this->Parameters.Tree.JunctionMergeFactor; }
  /// Catmull-Rom knots: 0 uniform (paper), 1 centripetal (default).
  void SetSplineVariant(int value) { this->AssignParameter(this->Parameters.Spline.Variant, static_cast<fc::CatmullRomVariant>(value)); }
  int GetSplineVariant() { return static_cast<int>(this->Parameters.Spline.Variant); }
  /// 0 SplineSamples per segment (default), 1 per curve, 2 per mm of chord.
  void SetSplineSampling(int value) { this->AssignParameter(this->Parameters.Spline.Sampling, static_cast<fc::SplineSampling>(value)); }
  int GetSplineSampling() { return static_cast<int>(this->Parameters.Spline.Sampling); }
  /// Samples per segment, per curve or per mm as SplineSampling says (default 10).
  void SetSplineSamples(double value) { this->AssignParameter(this->Parameters.Spline.Samples, value); }
  double GetSplineSamples() { return this->Parameters.Spline.Samples; }

  /// Isobaric surfaces on output 1: uniform levels between the extreme pressures (default 24, as isobars.vtp); 0: the pieces the centerline was built from.
  vtkSetClampMacro(NumberOfDisplayIsobars, int, 0, 100000);
  vtkGetMacro(NumberOfDisplayIsobars, int);

  /// The text of the last run's error (fc::InputError / fc::ComputeError), or "".
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }
  /// What it was: 0 none, 1 bad input (fc::InputError), 2 the stage could not finish (fc::ComputeError), 3 other.
  vtkGetMacro(ErrorKind, int);
  /// Whether the last run stopped on AbortExecute.
  bool GetCancelled() { return this->Cancelled; }
  /// How many times RequestData ran (for checking what a pipeline re-executes).
  vtkGetMacro(NumberOfExecutions, int);

  void SetAbortExecute(vtkTypeBool abort) override;

#ifndef __VTK_WRAP__
  const fc::CenterlineParameters& GetParameters() const { return this->Parameters; }
  void SetParameters(const fc::CenterlineParameters& parameters);
  // The last run's centerline as fc::CenterlineResult (with Radius), for the
  // measurements and the other writers of Logic/Output.
  const fc::CenterlineResult& GetCenterline() const { return this->Centerline; }
#endif

protected:
  vtkIsobarCenterlineFilter();
  ~vtkIsobarCenterlineFilter() override;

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

  fc::CenterlineParameters Parameters;
  int NumberOfDisplayIsobars = 24;
  fc::CenterlineResult Centerline;
  std::string ErrorMessage;
  int ErrorKind = 0;
  bool Cancelled = false;
  int NumberOfExecutions = 0;
  std::atomic<bool> CancelFlag{ false };

private:
  vtkIsobarCenterlineFilter(const vtkIsobarCenterlineFilter&) = delete;
  void operator=(const vtkIsobarCenterlineFilter&) = delete;
};
