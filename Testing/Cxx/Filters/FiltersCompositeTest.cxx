// Issue 15: vtkFlowCenterlineFilter, the whole method as one filter (as
// vtkvmtkPolyDataCenterlines is one), gives fc::FlowCenterlinePipeline's
// centerline bit for bit, reports monotonic progress over its stages, and
// re-runs only its centerline stage when only a tree parameter changes.
#include "FiltersTesting.h"
#include "TestingMacros.h"
#include "vtkFlowCenterlineFilter.h"
#include "vtkFlowLumenMesher.h"
#include "vtkIsobarCenterlineFilter.h"
#include "vtkSteadyFlowSolver.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <sstream>

namespace {

int Run()
{
  const fc::Phantom phantom = fctest::FilterPhantom();
  const fc::PipelineParameters parameters = fctest::FilterPipelineParameters(phantom);
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult reference = pipeline.Run(phantom.ClosedSurface, parameters);
  const vtkSmartPointer<vtkPolyData> expected = fc::BuildCenterlinePolyData(reference.Centerline);

  vtkNew<vtkFlowCenterlineFilter> filter;
  filter->SetInputData(phantom.ClosedSurface);
  // The endpoints on input port 1 this time, as a point set.
  vtkNew<vtkPolyData> endpoints;
  endpoints->SetPoints(fctest::EndpointPoints(phantom.Endpoints));
  filter->SetInputData(1, endpoints);
  filter->GetLumenMesher()->SetParameters(parameters.Mesh);
  vtkNew<fctest::EventRecorder> events;
  filter->AddObserver(vtkCommand::ProgressEvent, events);
  filter->Update();
  FC_CHECK(std::string(filter->GetErrorMessage()).empty());
  FC_CHECK(!filter->GetCancelled());
  FC_CHECK(fctest::SamePolyData(expected, filter->GetOutput(0), "composite centerline"));
  FC_CHECK(fctest::SamePolyData(reference.Capped.Surface, filter->GetCappedSurfaceOutput(), "composite capped surface"));
  FC_CHECK(filter->GetFlowOutput()->GetNumberOfPoints() == reference.Mesh.NumberOfPoints());
  FC_CHECK(filter->GetFlowOutput()->GetPointData()->GetArray("pressure") != nullptr);
  FC_CHECK(filter->GetIsobarsOutput()->GetNumberOfCells() > 0);

  // Progress: monotonic from 0 to 1, through each stage's share.
  const std::vector<double>& p = events->Progress;
  std::printf("%zu progress events, %.3f .. %.3f\n", p.size(), p.empty() ? -1.0 : p.front(), p.empty() ? -1.0 : p.back());
  FC_CHECK(p.size() >= 10);
  FC_CHECK(events->Monotonic());
  FC_CHECK(p.front() >= 0 && p.back() == 1.0);
  const auto within = [&](double low, double high) {
    return std::any_of(p.begin(), p.end(), [&](double v) { return v > low && v < high; });
  };
  FC_CHECK(within(0, 0.35) && within(0.35, 0.85) && within(0.85, 1.0));

  // A tree parameter changes: the composite runs again, but only its centerline stage.
  vtkFlowLumenMesher* mesher = filter->GetLumenMesher();
  vtkSteadyFlowSolver* solver = filter->GetFlowSolver();
  vtkIsobarCenterlineFilter* centerline = filter->GetCenterlineFilter();
  FC_CHECK(mesher->GetNumberOfExecutions() == 1 && solver->GetNumberOfExecutions() == 1 &&
    centerline->GetNumberOfExecutions() == 1);
  filter->Update(); // nothing changed: nothing runs
  FC_CHECK(filter->GetNumberOfExecutions() == 1);
  centerline->SetLinkRadiusFactor(2.0);
  filter->Update();
  std::printf("after SetLinkRadiusFactor(2): composite ran %d, mesher %d, solver %d, centerline %d times\n",
    filter->GetNumberOfExecutions(), mesher->GetNumberOfExecutions(), solver->GetNumberOfExecutions(),
    centerline->GetNumberOfExecutions());
  FC_CHECK(filter->GetNumberOfExecutions() == 2);
  FC_CHECK(mesher->GetNumberOfExecutions() == 1);
  FC_CHECK(solver->GetNumberOfExecutions() == 1);
  FC_CHECK(centerline->GetNumberOfExecutions() == 2);
  FC_CHECK(filter->GetOutput(0)->GetNumberOfPoints() > 0);
  // A mesh parameter re-runs everything.
  mesher->SetCellsAcrossDiameter(5);
  filter->Update();
  FC_CHECK(mesher->GetNumberOfExecutions() == 2 && solver->GetNumberOfExecutions() == 2 &&
    centerline->GetNumberOfExecutions() == 3);

  std::ostringstream printed;
  filter->Print(printed);
  FC_CHECK(fctest::Contains(printed.str(), "LinkRadiusFactor: 2"));
  FC_CHECK(fctest::Contains(printed.str(), "CellsAcrossDiameter: 5"));
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions(Run);
}
