#include "vtkSteadyFlowSolver.h"

#include "FilterExecution.h"
#include "FlowFieldReader.h"
#include "FlowFieldWriter.h"
#include "FlowSolver.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkSteadyFlowSolver);

vtkSteadyFlowSolver::vtkSteadyFlowSolver() = default;
vtkSteadyFlowSolver::~vtkSteadyFlowSolver() = default;

void vtkSteadyFlowSolver::SetParameters(const fc::FlowParameters& parameters)
{
  this->Parameters = parameters;
  this->Modified();
}

void vtkSteadyFlowSolver::SetAbortExecute(vtkTypeBool abort)
{
  this->CancelFlag = abort != 0;
  this->Superclass::SetAbortExecute(abort);
}

int vtkSteadyFlowSolver::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  ++this->NumberOfExecutions;
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  this->Field = fc::FlowField();
  fc::FilterExecution execution(this, &this->CancelFlag);
  const int status = execution.Run(
    [&] {
      fc::CheckFlowParameters(this->Parameters);
      const fc::TetMesh mesh = fc::TetMeshFromFlowFieldGrid(input, "vtkSteadyFlowSolver input");
      this->Field = fc::SolveFlow(mesh, this->Parameters, execution.StageProgress(0, 1));
      vtkSmartPointer<vtkUnstructuredGrid> flow;
      flow.TakeReference(fc::NewFlowFieldGrid(mesh, &this->Field));
      output->ShallowCopy(flow);
    },
    this->ErrorMessage);
  this->Cancelled = execution.WasCancelled();
  this->ErrorKind = execution.ErrorKind();
  if (status == 0 || this->Cancelled)
  {
    this->Field = fc::FlowField();
    output->Initialize();
  }
  return status;
}

void vtkSteadyFlowSolver::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FlowModel: " << this->GetFlowModel() << "\n";
  os << indent << "InletProfile: " << this->GetInletProfile() << "\n";
  os << indent << "LinearScheme: " << this->GetLinearScheme() << "\n";
  os << indent << "Viscosity: " << this->GetViscosity() << "\n";
  os << indent << "Density: " << this->GetDensity() << "\n";
  os << indent << "InletSpeed: " << this->GetInletSpeed() << "\n";
  os << indent << "Reynolds: " << this->GetReynolds() << "\n";
  os << indent << "StabilizationFactor: " << this->GetStabilizationFactor() << "\n";
  os << indent << "LinearTolerance: " << this->GetLinearTolerance() << "\n";
  os << indent << "PressureTolerance: " << this->GetPressureTolerance() << "\n";
  os << indent << "ResidualTolerance: " << this->GetResidualTolerance() << "\n";
  os << indent << "MaxIterations: " << this->GetMaxIterations() << "\n";
  os << indent << "MaxLinearIterations: " << this->GetMaxLinearIterations() << "\n";
  os << indent << "NumberOfExecutions: " << this->NumberOfExecutions << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
  os << indent << "ErrorKind: " << this->ErrorKind << "\n";
}
