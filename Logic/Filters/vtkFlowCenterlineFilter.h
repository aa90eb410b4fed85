#pragma once
// vtkFlowCenterlineFilter: the whole flow-based centerline in one filter, as
// vtkvmtkPolyDataCenterlines is one filter: vtkFlowLumenMesher ->
// vtkSteadyFlowSolver -> vtkIsobarCenterlineFilter inside.
//
// Input 0: the vessel surface (vtkPolyData, mm).
// Input 1 (optional): a vtkPointSet of endpoints, inlet first (else SetEndpoints).
// Output 0: the centerline (as centerline.vtp, see vtkIsobarCenterlineFilter).
// Output 1: the capped surface; output 2: the flow grid (as flow.vtu);
// output 3: the isobaric surfaces.
//
// Parameters live on the three stages: GetLumenMesher()->SetCellsAcrossDiameter(...),
// GetFlowSolver()->SetInletSpeed(...), GetCenterlineFilter()->SetLinkRadiusFactor(...).
// A change reaches this filter's MTime; on Update only the stages whose
// parameters or input changed run again (a tree parameter re-runs only the
// centerline stage). Progress runs 0..1 over the stages (mesh 0-0.35, flow
// 0.35-0.85, centerline 0.85-1, the shares of fc::FlowCenterlinePipeline);
// SetAbortExecute(1) stops the running stage; errors as vtkFlowLumenMesher,
// with the failing stage's message in GetErrorMessage().
#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <atomic>
#include <string>

class vtkFlowLumenMesher;
class vtkIsobarCenterlineFilter;
class vtkPoints;
class vtkSteadyFlowSolver;
class vtkUnstructuredGrid;

class vtkFlowCenterlineFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkFlowCenterlineFilter* New();
  vtkTypeMacro(vtkFlowCenterlineFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Inlet first, then one or more outlets (mm). Used when input port 1 is not connected.
  void SetEndpoints(vtkPoints* endpoints);
  vtkPoints* GetEndpoints();

  /// The stages, for their parameters and diagnostics.
  vtkFlowLumenMesher* GetLumenMesher();
  vtkSteadyFlowSolver* GetFlowSolver();
  vtkIsobarCenterlineFilter* GetCenterlineFilter();

  vtkPolyData* GetCappedSurfaceOutput();
  vtkUnstructuredGrid* GetFlowOutput();
  vtkPolyData* GetIsobarsOutput();

  /// The text of the last run's error (the failing stage's), or "".
  const char* GetErrorMessage() { return this->ErrorMessage.c_str(); }
  /// The failing stage's GetErrorKind(): 0 none, 1 bad input, 2 compute error, 3 other.
  vtkGetMacro(ErrorKind, int);
  /// Whether the last run stopped on AbortExecute.
  bool GetCancelled() { return this->Cancelled; }
  /// How many times RequestData ran.
  vtkGetMacro(NumberOfExecutions, int);

  void SetAbortExecute(vtkTypeBool abort) override;
  vtkMTimeType GetMTime() override;

protected:
  vtkFlowCenterlineFilter();
  ~vtkFlowCenterlineFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

  void OnStageProgress(vtkObject* caller, unsigned long event, void* callData);
  void OnStageError(vtkObject* caller, unsigned long event, void* callData);

  vtkSmartPointer<vtkFlowLumenMesher> Mesher;
  vtkSmartPointer<vtkSteadyFlowSolver> Solver;
  vtkSmartPointer<vtkIsobarCenterlineFilter> Centerline;
  std::atomic<vtkAlgorithm*> RunningStage{ nullptr }; // the stage an abort goes to
  double ReportedProgress = 0;
  std::string ErrorMessage;
  int ErrorKind = 0;
  bool Cancelled = false;
  int NumberOfExecutions = 0;

private:
  vtkFlowCenterlineFilter(const vtkFlowCenterlineFilter&) = delete;
  void operator=(const vtkFlowCenterlineFilter&) = delete;
};
