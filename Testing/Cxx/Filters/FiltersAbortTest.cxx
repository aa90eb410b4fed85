// Issue 15: SetAbortExecute(1) from a progress observer during the flow
// solve stops vtkSteadyFlowSolver (and the composite filter) with empty
// outputs, no error and no crash; clearing it lets the next Update finish.
#include "FiltersTesting.h"
#include "TestingMacros.h"
#include "vtkFlowCenterlineFilter.h"
#include "vtkFlowLumenMesher.h"
#include "vtkIsobarCenterlineFilter.h"
#include "vtkSteadyFlowSolver.h"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>

namespace {

// Aborts its algorithm once the progress passes Threshold.
class AbortAt : public vtkCommand {
public:
  static AbortAt* New() { return new AbortAt; }
  void Execute(vtkObject* caller, unsigned long, void* callData) override
  {
    const double progress = *static_cast<double*>(callData);
    this->Highest = std::max(this->Highest, progress);
    if (this->Armed && progress > this->Threshold && progress < 1.0)
    {
      this->AbortedAt = progress;
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      this->Armed = false;
    }
  }
  double Threshold = 0;
  bool Armed = true;
  double AbortedAt = -1;
  double Highest = 0;
};

int Run()
{
  const fc::Phantom tube = fc::MakeStraightTube(1.0, 10.0, 24);
  fc::MeshParameters mesh;
  mesh.CellsAcrossDiameter = 6;
  mesh.MinimumCellsAcrossDiameter = 2;
  mesh.CheckSelfIntersections = false;

  vtkNew<vtkFlowLumenMesher> mesher;
  mesher->SetInputData(tube.ClosedSurface);
  mesher->SetEndpoints(fctest::EndpointPoints(tube.Endpoints));
  mesher->SetParameters(mesh);
  vtkNew<vtkSteadyFlowSolver> solver;
  solver->SetInputConnection(mesher->GetOutputPort());
  mesher->Update();
  FC_CHECK(mesher->GetOutput()->GetNumberOfCells() > 0);

  vtkNew<AbortAt> abort;
  abort->Threshold = 0.0;
  solver->AddObserver(vtkCommand::ProgressEvent, abort);
  vtkNew<fctest::EventRecorder> errors;
  solver->AddObserver(vtkCommand::ErrorEvent, errors);
  solver->Update();
  std::printf("solver aborted at progress %.3f, highest reported %.3f\n", abort->AbortedAt, abort->Highest);
  FC_CHECK(abort->AbortedAt > 0);
  FC_CHECK(solver->GetCancelled());
  FC_CHECK(abort->Highest < 1.0);
  FC_CHECK(solver->GetOutput()->GetNumberOfPoints() == 0);
  FC_CHECK(solver->GetOutput()->GetPointData()->GetArray("pressure") == nullptr);
  FC_CHECK(std::string(solver->GetErrorMessage()).empty());
  FC_CHECK(errors->Errors.empty());
  // Cleared, the same solver runs to the end.
  solver->SetAbortExecute(0);
  solver->Update();
  FC_CHECK(!solver->GetCancelled());
  FC_CHECK(solver->GetOutput()->GetPointData()->GetArray("pressure") != nullptr);
  FC_CHECK(solver->GetInflow() > 0);

  // The composite, aborted during its flow stage (progress 0.35 .. 0.85).
  vtkNew<vtkFlowCenterlineFilter> filter;
  filter->SetInputData(tube.ClosedSurface);
  filter->SetEndpoints(fctest::EndpointPoints(tube.Endpoints));
  filter->GetLumenMesher()->SetParameters(mesh);
  filter->GetLumenMesher()->SetMeshForCenterline(false); // flow's mesh: a solve long enough to report progress
  vtkNew<AbortAt> abortComposite;
  abortComposite->Threshold = 0.355; // just inside the flow stage: the solver's first report
  filter->AddObserver(vtkCommand::ProgressEvent, abortComposite);
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->Update();
  std::printf("composite aborted at progress %.3f\n", abortComposite->AbortedAt);
  FC_CHECK(abortComposite->AbortedAt > 0.35 && abortComposite->AbortedAt < 0.85);
  FC_CHECK(filter->GetCancelled());
  FC_CHECK(filter->GetFlowSolver()->GetCancelled());
  FC_CHECK(filter->GetCenterlineFilter()->GetNumberOfExecutions() == 0);
  FC_CHECK(filter->GetOutput(0)->GetNumberOfPoints() == 0);
  FC_CHECK(filter->GetFlowOutput()->GetNumberOfPoints() == 0);
  FC_CHECK(filter->GetCappedSurfaceOutput()->GetNumberOfPoints() == 0);
  FC_CHECK(errors->Errors.empty());
  filter->SetAbortExecute(0);
  filter->Update();
  FC_CHECK(!filter->GetCancelled());
  FC_CHECK(filter->GetOutput(0)->GetNumberOfPoints() > 0);
  FC_CHECK(filter->GetLumenMesher()->GetNumberOfExecutions() == 1); // the mesh had been finished
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions(Run);
}
