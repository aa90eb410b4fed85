// Issue 15: bad input to the filters fails through the executive (RequestData
// returns 0, a vtkErrorMacro-style ErrorEvent) with the fc::InputError text in
// GetErrorMessage(): no endpoints, a surface with a hole far from any
// endpoint, a grid without pressure, a parameter out of range.
#include "BoundaryCutter.h"
#include "Errors.h"
#include "FilterExecution.h"
#include "FiltersTesting.h"
#include "TestingMacros.h"
#include "vtkFlowCenterlineFilter.h"
#include "vtkFlowLumenMesher.h"
#include "vtkIsobarCenterlineFilter.h"
#include "vtkSteadyFlowSolver.h"

#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

namespace {

// The algorithm's Update through its executive: the status RequestData gave.
int UpdateStatus(vtkAlgorithm* algorithm, fctest::EventRecorder* errors)
{
  algorithm->AddObserver(vtkCommand::ErrorEvent, errors);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  return algorithm->GetExecutive()->Update();
}

// A closed tube with the wall triangles near (R, 0, 5) (half way along) removed.
vtkSmartPointer<vtkPolyData> TubeWithHole(const fc::Phantom& tube)
{
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(tube.ClosedSurface);
  copy->BuildLinks();
  const Eigen::Vector3d hole(tube.NominalRadius, 0, 5);
  for (vtkIdType c = 0; c < copy->GetNumberOfCells(); ++c)
  {
    vtkNew<vtkIdList> points;
    copy->GetCellPoints(c, points);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (vtkIdType k = 0; k < points->GetNumberOfIds(); ++k)
    {
      double p[3];
      copy->GetPoint(points->GetId(k), p);
      centroid += Eigen::Vector3d(p[0], p[1], p[2]) / static_cast<double>(points->GetNumberOfIds());
    }
    if ((centroid - hole).norm() < 0.75)
    {
      copy->DeleteCell(c);
    }
  }
  copy->RemoveDeletedCells();
  return copy;
}

int Run()
{
  const fc::Phantom tube = fc::MakeStraightTube(1.0, 10.0, 24);

  // No endpoints.
  {
    vtkNew<vtkFlowLumenMesher> mesher;
    mesher->SetInputData(tube.ClosedSurface);
    vtkNew<fctest::EventRecorder> errors;
    FC_CHECK(UpdateStatus(mesher, errors) == 0);
    std::printf("no endpoints: %s\n", mesher->GetErrorMessage());
    FC_CHECK(fctest::Contains(mesher->GetErrorMessage(), "give one inlet and at least one outlet"));
    FC_CHECK(!errors->Errors.empty() && fctest::Contains(errors->Errors.front(), mesher->GetErrorMessage()));
    FC_CHECK(mesher->GetOutput()->GetNumberOfCells() == 0);
    FC_CHECK(mesher->GetErrorKind() == fc::FilterInputError);
  }

  // A hole half way along the tube, far from both ends: the cutter's InputError, word for word.
  {
    const vtkSmartPointer<vtkPolyData> holed = TubeWithHole(tube);
    const vtkIdType removed = tube.ClosedSurface->GetNumberOfCells() - holed->GetNumberOfCells();
    std::printf("hole: %lld of %lld triangles removed\n", static_cast<long long>(removed),
      static_cast<long long>(tube.ClosedSurface->GetNumberOfCells()));
    FC_CHECK(removed > 0 && removed < tube.ClosedSurface->GetNumberOfCells() / 10);
    const std::string expected =
      fctest::ErrorMessage<fc::InputError>([&] { fc::CutAndCapBoundaries(holed, tube.Endpoints); });
    FC_CHECK(!expected.empty());
    vtkNew<vtkFlowLumenMesher> mesher;
    mesher->SetInputData(holed);
    mesher->SetEndpoints(fctest::EndpointPoints(tube.Endpoints));
    vtkNew<fctest::EventRecorder> errors;
    FC_CHECK(UpdateStatus(mesher, errors) == 0);
    FC_CHECK(std::string(mesher->GetErrorMessage()) == expected);
    FC_CHECK(!errors->Errors.empty());
    // Through the composite: the same message, as the composite's error.
    vtkNew<vtkFlowCenterlineFilter> filter;
    filter->SetInputData(holed);
    filter->SetEndpoints(fctest::EndpointPoints(tube.Endpoints));
    vtkNew<fctest::EventRecorder> compositeErrors;
    FC_CHECK(UpdateStatus(filter, compositeErrors) == 0);
    FC_CHECK(std::string(filter->GetErrorMessage()) == expected);
    FC_CHECK(filter->GetErrorKind() == fc::FilterInputError);
    FC_CHECK(compositeErrors->Errors.size() >= 1 && fctest::Contains(compositeErrors->Errors.front(), expected));
    FC_CHECK(filter->GetFlowSolver()->GetNumberOfExecutions() == 0);
    FC_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  }

  // A mesh without pressure into the centerline filter; a parameter out of range into the solver.
  {
    vtkNew<vtkFlowLumenMesher> mesher;
    mesher->SetInputData(tube.ClosedSurface);
    mesher->SetEndpoints(fctest::EndpointPoints(tube.Endpoints));
    mesher->SetCellsAcrossDiameter(6);
    mesher->SetMinimumCellsAcrossDiameter(2);
    mesher->CheckSelfIntersectionsOff();
    vtkNew<vtkIsobarCenterlineFilter> centerline;
    centerline->SetInputConnection(mesher->GetOutputPort());
    vtkNew<fctest::EventRecorder> errors;
    FC_CHECK(UpdateStatus(centerline, errors) == 0);
    std::printf("no pressure: %s\n", centerline->GetErrorMessage());
    FC_CHECK(fctest::Contains(centerline->GetErrorMessage(), "\"pressure\""));
    vtkNew<vtkSteadyFlowSolver> solver;
    solver->SetInputConnection(mesher->GetOutputPort());
    solver->SetViscosity(-1);
    vtkNew<fctest::EventRecorder> solverErrors;
    FC_CHECK(UpdateStatus(solver, solverErrors) == 0);
    std::printf("negative viscosity: %s\n", solver->GetErrorMessage());
    FC_CHECK(fctest::Contains(solver->GetErrorMessage(), "iscosity"));
    FC_CHECK(mesher->GetNumberOfExecutions() == 1);
    // A grid that is no lumen mesh at all.
    vtkNew<vtkUnstructuredGrid> empty;
    vtkNew<vtkSteadyFlowSolver> onEmpty;
    onEmpty->SetInputData(empty);
    vtkNew<fctest::EventRecorder> emptyErrors;
    FC_CHECK(UpdateStatus(onEmpty, emptyErrors) == 0);
    FC_CHECK(fctest::Contains(onEmpty->GetErrorMessage(), "no points"));
  }
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions(Run);
}
