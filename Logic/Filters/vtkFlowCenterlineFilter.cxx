#include "vtkFlowCenterlineFilter.h"

#include "FilterExecution.h"
#include "vtkFlowLumenMesher.h"
#include "vtkIsobarCenterlineFilter.h"
#include "vtkSteadyFlowSolver.h"

#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointSet.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>

vtkStandardNewMacro(vtkFlowCenterlineFilter);

namespace {
// Where each stage's progress lands, as in fc::FlowCenterlinePipeline.
constexpr double MeshEnd = 0.35;
constexpr double FlowEnd = 0.85;

// Sets the input of `consumer` on `port` only when it differs: setting it
// again would mark the stage modified and make it run again.
void SetInputIfChanged(vtkAlgorithm* consumer, int port, vtkDataObject* input)
{
  vtkDataObject* current = consumer->GetNumberOfInputConnections(port) > 0 ? consumer->GetInputDataObject(port, 0) : nullptr;
  if (current != input)
  {
    consumer->SetInputDataObject(port, input);
  }
}
} // namespace

vtkFlowCenterlineFilter::vtkFlowCenterlineFilter()
  : Mesher(vtkSmartPointer<vtkFlowLumenMesher>::New())
  , Solver(vtkSmartPointer<vtkSteadyFlowSolver>::New())
  , Centerline(vtkSmartPointer<vtkIsobarCenterlineFilter>::New())
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(4);
  this->Solver->SetInputConnection(this->Mesher->GetOutputPort(0));
  this->Centerline->SetInputConnection(0, this->Solver->GetOutputPort(0));
  this->Centerline->SetInputConnection(1, this->Mesher->GetOutputPort(1));
  for (vtkAlgorithm* stage : { static_cast<vtkAlgorithm*>(this->Mesher), static_cast<vtkAlgorithm*>(this->Solver),
         static_cast<vtkAlgorithm*>(this->Centerline) })
  {
    stage->AddObserver(vtkCommand::ProgressEvent, this, &vtkFlowCenterlineFilter::OnStageProgress);
    // The stage's error reaches the caller once, as this filter's.
    stage->AddObserver(vtkCommand::ErrorEvent, this, &vtkFlowCenterlineFilter::OnStageError);
    stage->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this, &vtkFlowCenterlineFilter::OnStageError);
  }
}

vtkFlowCenterlineFilter::~vtkFlowCenterlineFilter() = default;

void vtkFlowCenterlineFilter::SetEndpoints(vtkPoints* endpoints)
{
  this->Mesher->SetEndpoints(endpoints);
}

vtkPoints* vtkFlowCenterlineFilter::GetEndpoints()
{
  return this->Mesher->GetEndpoints();
}

vtkFlowLumenMesher* vtkFlowCenterlineFilter::GetLumenMesher()
{
  return this->Mesher;
}

vtkSteadyFlowSolver* vtkFlowCenterlineFilter::GetFlowSolver()
{
  return this->Solver;
}

vtkIsobarCenterlineFilter* vtkFlowCenterlineFilter::GetCenterlineFilter()
{
  return this->Centerline;
}

vtkPolyData* vtkFlowCenterlineFilter::GetCappedSurfaceOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkUnstructuredGrid* vtkFlowCenterlineFilter::GetFlowOutput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(2));
}

vtkPolyData* vtkFlowCenterlineFilter::GetIsobarsOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(3));
}

void vtkFlowCenterlineFilter::SetAbortExecute(vtkTypeBool abort)
{
  this->Superclass::SetAbortExecute(abort);
  // An abort stops the running stage; the finished ones keep their outputs.
  // Clearing it lets a stage an abort stopped run again.
  if (abort)
  {
    if (vtkAlgorithm* stage = this->RunningStage.load())
    {
      stage->SetAbortExecute(1);
    }
    return;
  }
  for (vtkAlgorithm* stage : { static_cast<vtkAlgorithm*>(this->Mesher), static_cast<vtkAlgorithm*>(this->Solver),
         static_cast<vtkAlgorithm*>(this->Centerline) })
  {
    if (stage->GetAbortExecute())
    {
      stage->SetAbortExecute(0);
    }
  }
}

vtkMTimeType vtkFlowCenterlineFilter::GetMTime()
{
  return std::max({ this->Superclass::GetMTime(), this->Mesher->GetMTime(), this->Solver->GetMTime(),
    this->Centerline->GetMTime() });
}

int vtkFlowCenterlineFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkFlowCenterlineFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 2 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

void vtkFlowCenterlineFilter::OnStageProgress(vtkObject* caller, unsigned long, void* callData)
{
  const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
  const double begin = caller == this->Mesher.Get() ? 0.0 : caller == this->Solver.Get() ? MeshEnd : FlowEnd;
  const double end = caller == this->Mesher.Get() ? MeshEnd : caller == this->Solver.Get() ? FlowEnd : 1.0;
  const double overall = begin + (end - begin) * std::min(1.0, std::max(0.0, fraction));
  if (overall > this->ReportedProgress)
  {
    this->ReportedProgress = overall;
    this->SetProgressText(static_cast<vtkAlgorithm*>(caller)->GetProgressText());
    this->UpdateProgress(overall);
  }
}

void vtkFlowCenterlineFilter::OnStageError(vtkObject*, unsigned long, void*)
{
  // Reported by RequestData with the stage's message.
}

int vtkFlowCenterlineFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  ++this->NumberOfExecutions;
  this->ErrorMessage.clear();
  this->ErrorKind = 0;
  this->Cancelled = false;
  this->ReportedProgress = 0;
  SetInputIfChanged(this->Mesher, 0, vtkPolyData::GetData(inputVector[0], 0));
  SetInputIfChanged(this->Mesher, 1, vtkPointSet::GetData(inputVector[1], 0));
  // The executive cleared AbortExecute for this run, which cleared it on a
  // stage an earlier abort stopped: that stage runs again.

  vtkPolyData* centerline = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* capped = vtkPolyData::GetData(outputVector, 1);
  vtkUnstructuredGrid* flow = vtkUnstructuredGrid::GetData(outputVector, 2);
  vtkPolyData* isobars = vtkPolyData::GetData(outputVector, 3);
  centerline->Initialize();
  capped->Initialize();
  flow->Initialize();
  isobars->Initialize();

  // Stage by stage, so a stage that failed or was stopped is not followed by
  // the next one on an empty input.
  struct Stage {
    vtkAlgorithm* Algorithm;
    const char* (*Error)(vtkAlgorithm*);
    int (*Kind)(vtkAlgorithm*);
    bool (*Stopped)(vtkAlgorithm*);
  };
  const Stage stages[] = {
    { this->Mesher, [](vtkAlgorithm* a) { return static_cast<vtkFlowLumenMesher*>(a)->GetErrorMessage(); },
      [](vtkAlgorithm* a) { return static_cast<vtkFlowLumenMesher*>(a)->GetErrorKind(); },
      [](vtkAlgorithm* a) { return static_cast<vtkFlowLumenMesher*>(a)->GetCancelled(); } },
    { this->Solver, [](vtkAlgorithm* a) { return static_cast<vtkSteadyFlowSolver*>(a)->GetErrorMessage(); },
      [](vtkAlgorithm* a) { return static_cast<vtkSteadyFlowSolver*>(a)->GetErrorKind(); },
      [](vtkAlgorithm* a) { return static_cast<vtkSteadyFlowSolver*>(a)->GetCancelled(); } },
    { this->Centerline, [](vtkAlgorithm* a) { return static_cast<vtkIsobarCenterlineFilter*>(a)->GetErrorMessage(); },
      [](vtkAlgorithm* a) { return static_cast<vtkIsobarCenterlineFilter*>(a)->GetErrorKind(); },
      [](vtkAlgorithm* a) { return static_cast<vtkIsobarCenterlineFilter*>(a)->GetCancelled(); } },
  };
  for (const Stage& stage : stages)
  {
    // An abort asked for between two stages stops before the next one.
    if (this->GetAbortExecute())
    {
      this->Cancelled = true;
      return 1;
    }
    this->RunningStage = stage.Algorithm;
    const int ok = stage.Algorithm->GetExecutive()->Update();
    this->RunningStage = nullptr;
    if (!ok || *stage.Error(stage.Algorithm))
    {
      this->ErrorMessage = *stage.Error(stage.Algorithm) ? stage.Error(stage.Algorithm)
                                                         : std::string(stage.Algorithm->GetClassName()) + " failed";
      this->ErrorKind = *stage.Error(stage.Algorithm) ? stage.Kind(stage.Algorithm) : fc::FilterOtherError;
      return fc::FailWithError(this, this->ErrorMessage);
    }
    if (stage.Stopped(stage.Algorithm))
    {
      this->Cancelled = true;
      return 1;
    }
  }
  centerline->ShallowCopy(this->Centerline->GetOutput(0));
  capped->ShallowCopy(this->Mesher->GetOutputDataObject(1));
  flow->ShallowCopy(this->Solver->GetOutput());
  isobars->ShallowCopy(this->Centerline->GetOutputDataObject(1));
  return 1;
}

void vtkFlowCenterlineFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LumenMesher:\n";
  this->Mesher->PrintSelf(os, indent.GetNextIndent());
  os << indent << "FlowSolver:\n";
  this->Solver->PrintSelf(os, indent.GetNextIndent());
  os << indent << "CenterlineFilter:\n";
  this->Centerline->PrintSelf(os, indent.GetNextIndent());
  os << indent << "NumberOfExecutions: " << this->NumberOfExecutions << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
  os << indent << "ErrorKind: " << this->ErrorKind << "\n";
}
