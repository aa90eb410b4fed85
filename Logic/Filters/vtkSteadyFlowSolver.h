#pragma once
// vtkSteadyFlowSolver: steady incompressible flow through the lumen mesh
// (fc::SolveFlow underneath: finite volumes, plug or parabolic inflow at the
// inlet, no slip on the wall, p = 0 on the outlets).
//
// Input 0: vtkUnstructuredGrid as vtkFlowLumenMesher makes it (tetrahedra,
//   boundary triangles with cell data "BoundaryId", boundaries in field data;
//   a grid without the field data gets its boundaries from its cap triangles).
// Output 0: the same grid as `flowcenterline flow` writes flow.vtu
//   (fc::NewFlowFieldGrid): point data "pressure" (Pa) and "velocity" (mm/s).
//
// Progress, AbortExecute, errors and GetErrorMessage() as vtkFlowLumenMesher.
#include "FlowField.h"
#include "FlowParameters.h"

#include <vtkUnstructuredGridAlgorithm.h>

#include <atomic>
#include <string>

class vtkSteadyFlowSolver : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkSteadyFlowSolver* New();
  vtkTypeMacro(vtkSteadyFlowSolver, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// 0 Stokes (default), 1 Navier-Stokes (Picard iterations).
  void SetFlowModel(int value) { this->AssignParameter(this->Parameters.FlowModel, static_cast<fc::FlowParameters::Model>(value)); }
  int GetFlowModel() { return static_cast<int>(this->Parameters.FlowModel); }
  /// 0 uniform (default), 1 parabolic inlet velocity.
  void SetInletProfile(int value) { this->AssignParameter(this->Parameters.Profile, static_cast<fc::FlowParameters::InletProfile>(value)); }
  int GetInletProfile() { return static_cast<int>(this->Parameters.Profile); }
  /// 0 coupled Schur-complement CG (default), 1 segregated SIMPLE.
  void SetLinearScheme(int value) { this->AssignParameter(this->Parameters.LinearScheme, static_cast<fc::FlowParameters::Solver>(value)); }
  int GetLinearScheme() { return static_cast<int>(this->Parameters.LinearScheme); }
  /// Dynamic viscosity (Pa*s, default 3.5e-3, blood).
  void SetViscosity(double value) { this->AssignParameter(this->Parameters.Viscosity, value); }
  double GetViscosity() { return this->Parameters.Viscosity; }
  /// Density (kg/m^3, default 1060, blood).
  void SetDensity(double value) { this->AssignParameter(this->Parameters.Density, value); }
  double GetDensity() { return this->Parameters.Density; }
  /// Mean inlet speed (mm/s, default 100).
  void SetInletSpeed(double value) { this->AssignParameter(this->Parameters.InletSpeed, value); }
  double GetInletSpeed() { return this->Parameters.InletSpeed; }
  /// > 0: Navier-Stokes with InletSpeed = Re mu / (rho D_inlet) (dimensionless, default -1: off).
  void SetReynolds(double value) { this->AssignParameter(this->Parameters.Reynolds, value); }
  double GetReynolds() { return this->Parameters.Reynolds; }
  /// Pressure stabilisation tau = factor h^2 / mu per tetrahedron (default 0.1).
  void SetStabilizationFactor(double value) { this->AssignParameter(this->Parameters.StabilizationFactor, value); }
  double GetStabilizationFactor() { return this->Parameters.StabilizationFactor; }
  /// Relative residual of each pressure solve (default 1e-6).
  void SetLinearTolerance(double value) { this->AssignParameter(this->Parameters.LinearTolerance, value); }
  double GetLinearTolerance() { return this->Parameters.LinearTolerance; }
  /// Relative pressure change between outer iterations (default 1e-6).
  void SetPressureTolerance(double value) { this->AssignParameter(this->Parameters.PressureTolerance, value); }
  double GetPressureTolerance() { return this->Parameters.PressureTolerance; }
  /// Relative momentum residual, Navier-Stokes (default 1e-6).
  void SetResidualTolerance(double value) { this->AssignParameter(this->Parameters.ResidualTolerance, value); }
  double GetResidualTolerance() { return this->Parameters.ResidualTolerance; }
  /// Outer (Picard / SIMPLE) iterations (default 200).
  void SetMaxIterations(int value) { this->AssignParameter(this->Parameters.MaxIterations, value); }
  int GetMaxIterations() { return this->Parameters.MaxIterations; }
  /// Krylov iterations per pressure solve (default 2000).
  void SetMaxLinearIterations(int value) { this->AssignParameter(this->Parameters.MaxLinearIterations, value); }
  int GetMaxLinearIterations() { return this->Parameters.MaxLinearIterations; }

  /// Of the last run: volume flux in through the inlet and out through the outlets (mm^3/s).
  double GetInflow() { return this->Field.Inflow(); }
  double GetOutflow() { return this->Field.Outflow(); }
  /// Of the last run: rho U D_inlet / mu, and the Krylov iterations summed.
  double GetReynoldsNumber() { return this->Field.ReynoldsNumber; }
  int GetLinearIterations() { return this->Field.LinearIterations; }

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
  const fc::FlowParameters& GetParameters() const { return this->Parameters; }
  void SetParameters(const fc::FlowParameters& parameters);
  // The last run's field with its diagnostics (fluxes, residual history).
  const fc::FlowField& GetFlowField() const { return this->Field; }
#endif

protected:
  vtkSteadyFlowSolver();
  ~vtkSteadyFlowSolver() override;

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

  fc::FlowParameters Parameters;
  fc::FlowField Field;
  std::string ErrorMessage;
  int ErrorKind = 0;
  bool Cancelled = false;
  int NumberOfExecutions = 0;
  std::atomic<bool> CancelFlag{ false };

private:
  vtkSteadyFlowSolver(const vtkSteadyFlowSolver&) = delete;
  void operator=(const vtkSteadyFlowSolver&) = delete;
};
