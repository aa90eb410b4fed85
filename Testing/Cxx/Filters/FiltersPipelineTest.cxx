// Issue 15: the method as a VTK pipeline of filters, reader ->
// vtkFlowLumenMesher -> vtkSteadyFlowSolver -> vtkIsobarCenterlineFilter ->
// writer, gives the centerline fc::FlowCenterlinePipeline gives (what
// `flowcenterline extract` writes as centerline.vtp), bit for bit; a tree
// parameter changed on the last filter re-runs only that filter; a saved
// flow.vtu is enough to extract the centerline again.
#include "CenterlineExtraction.h"
#include "FiltersTesting.h"
#include "FlowFieldWriter.h"
#include "InscribedRadius.h"
#include "IsobarOutput.h"
#include "TestingMacros.h"
#include "vtkFlowLumenMesher.h"
#include "vtkIsobarCenterlineFilter.h"
#include "vtkSteadyFlowSolver.h"

#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace {

vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

int Run()
{
  const fc::Phantom phantom = fctest::FilterPhantom();
  const fc::PipelineParameters parameters = fctest::FilterPipelineParameters(phantom);
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult reference = pipeline.Run(phantom.ClosedSurface, parameters);
  const vtkSmartPointer<vtkPolyData> expected = fc::BuildCenterlinePolyData(reference.Centerline);
  std::printf("pipeline: %zu branches, %lld centerline points\n", reference.Centerline.Branches.size(),
    static_cast<long long>(expected->GetNumberOfPoints()));
  FC_CHECK(expected->GetNumberOfPoints() > 50);

  // reader -> mesher -> solver -> centerline -> writer
  const std::string surfacePath = fctest::OutputFile("filters-y-surface.vtp");
  fc::WritePolyDataFile(phantom.ClosedSurface, surfacePath);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(surfacePath.c_str());
  vtkNew<vtkFlowLumenMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->SetEndpoints(fctest::EndpointPoints(phantom.Endpoints));
  mesher->SetCellsAcrossDiameter(6);
  mesher->SetMinimumCellsAcrossDiameter(2);
  mesher->CheckSelfIntersectionsOff();
  vtkNew<vtkSteadyFlowSolver> solver;
  solver->SetInputConnection(mesher->GetOutputPort(0));
  vtkNew<vtkIsobarCenterlineFilter> centerline;
  centerline->SetInputConnection(0, solver->GetOutputPort());
  centerline->SetInputConnection(1, mesher->GetOutputPort(1));
  vtkNew<fctest::EventRecorder> mesherProgress, solverProgress, centerlineProgress;
  mesher->AddObserver(vtkCommand::ProgressEvent, mesherProgress);
  solver->AddObserver(vtkCommand::ProgressEvent, solverProgress);
  centerline->AddObserver(vtkCommand::ProgressEvent, centerlineProgress);
  const std::string centerlinePath = fctest::OutputFile("filters-y-centerline.vtp");
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(centerline->GetOutputPort(0));
  writer->SetFileName(centerlinePath.c_str());
  writer->SetDataModeToBinary();
  FC_CHECK(writer->Write() == 1);
  FC_CHECK(std::string(centerline->GetErrorMessage()).empty());
  FC_CHECK(fctest::SamePolyData(expected, ReadPolyData(centerlinePath), "filters' centerline.vtp"));
  FC_CHECK(fctest::SamePolyData(expected, centerline->GetOutput(0), "filters' centerline"));
  // Each filter's progress: from 0 to 1, never backwards, with steps between.
  for (fctest::EventRecorder* progress : { mesherProgress.Get(), solverProgress.Get(), centerlineProgress.Get() })
  {
    FC_CHECK(progress->Progress.size() >= 3);
    FC_CHECK(progress->Monotonic());
    FC_CHECK(progress->Progress.front() == 0.0 && progress->Progress.back() == 1.0);
  }
  // The intermediate products are the pipeline's.
  FC_CHECK(fctest::SamePolyData(reference.Capped.Surface, vtkPolyData::SafeDownCast(mesher->GetOutputDataObject(1)), "capped surface"));
  vtkSmartPointer<vtkUnstructuredGrid> flowGrid;
  flowGrid.TakeReference(fc::NewFlowFieldGrid(reference.Mesh, &reference.Flow));
  FC_CHECK(solver->GetOutput()->GetNumberOfCells() == flowGrid->GetNumberOfCells());
  FC_CHECK(fctest::SameArrays(flowGrid->GetPointData(), solver->GetOutput()->GetPointData(), "flow grid point data"));
  FC_CHECK(fctest::SameArrays(flowGrid->GetFieldData(), solver->GetOutput()->GetFieldData(), "flow grid field data"));
  FC_CHECK(fctest::SamePolyData(fc::BuildIsobarSurfaces(reference.Mesh, reference.Flow.Pressure),
    vtkPolyData::SafeDownCast(centerline->GetOutputDataObject(1)), "isobars"));
  FC_CHECK(mesher->GetNumberOfExecutions() == 1 && solver->GetNumberOfExecutions() == 1 &&
    centerline->GetNumberOfExecutions() == 1);

  // Only the link factor changes: only the centerline filter runs again.
  centerline->SetLinkRadiusFactor(2.0);
  FC_CHECK(writer->Write() == 1);
  std::printf("after SetLinkRadiusFactor(2): mesher ran %d, solver %d, centerline %d times\n",
    mesher->GetNumberOfExecutions(), solver->GetNumberOfExecutions(), centerline->GetNumberOfExecutions());
  FC_CHECK(mesher->GetNumberOfExecutions() == 1);
  FC_CHECK(solver->GetNumberOfExecutions() == 1);
  FC_CHECK(centerline->GetNumberOfExecutions() == 2);
  fc::CenterlineParameters retuned = parameters.Centerline;
  retuned.Tree.LinkRadiusFactor = 2.0;
  fc::CenterlineResult expectedRetuned = fc::ExtractCenterline(reference.Mesh, reference.Flow.Pressure, retuned);
  fc::ComputeInscribedRadius(expectedRetuned, reference.Capped.Surface);
  FC_CHECK(fctest::SamePolyData(fc::BuildCenterlinePolyData(expectedRetuned), ReadPolyData(centerlinePath), "re-tuned centerline"));
  // Thinning too.
  centerline->SetLinkRadiusFactor(2.5);
  centerline->SetThinningAngleDegrees(60);
  centerline->Update();
  FC_CHECK(mesher->GetNumberOfExecutions() == 1 && solver->GetNumberOfExecutions() == 1);
  FC_CHECK(centerline->GetNumberOfExecutions() == 3);
  FC_CHECK(centerline->GetThinningAngleDegrees() == 60);
  centerline->SetThinningAngleDegrees(75);
  centerline->Update();
  FC_CHECK(fctest::SamePolyData(expected, centerline->GetOutput(0), "centerline with the parameters back"));

  // A saved flow.vtu (as `flowcenterline flow` writes it) is enough: the
  // same centerline, bit for bit with the capped surface beside it, and with
  // the same points from the grid alone (the mesher kept the surface here).
  const std::string flowPath = fctest::OutputFile("filters-y-flow.vtu");
  fc::WriteFlowField(flowPath, reference.Mesh, reference.Flow);
  vtkNew<vtkXMLUnstructuredGridReader> flowReader;
  flowReader->SetFileName(flowPath.c_str());
  vtkNew<vtkIsobarCenterlineFilter> fromFile;
  fromFile->SetInputConnection(flowReader->GetOutputPort());
  fromFile->SetInputData(1, reference.Capped.Surface);
  fromFile->Update();
  FC_CHECK(std::string(fromFile->GetErrorMessage()).empty());
  FC_CHECK(fctest::SamePolyData(expected, fromFile->GetOutput(0), "centerline from flow.vtu and the capped surface"));
  vtkNew<vtkIsobarCenterlineFilter> fromGridAlone;
  fromGridAlone->SetInputConnection(flowReader->GetOutputPort());
  fromGridAlone->Update();
  FC_CHECK(std::string(fromGridAlone->GetErrorMessage()).empty());
  vtkPolyData* alone = fromGridAlone->GetOutput(0);
  FC_CHECK(alone->GetNumberOfPoints() == expected->GetNumberOfPoints());
  double largestRadiusChange = 0;
  for (vtkIdType i = 0; i < expected->GetNumberOfPoints(); ++i)
  {
    double e[3], a[3];
    expected->GetPoint(i, e);
    alone->GetPoint(i, a);
    FC_CHECK(fctest::SameBits(e[0], a[0]) && fctest::SameBits(e[1], a[1]) && fctest::SameBits(e[2], a[2]));
    largestRadiusChange = std::max(largestRadiusChange, std::fabs(expected->GetPointData()->GetArray("Radius")->GetComponent(i, 0) -
      alone->GetPointData()->GetArray("Radius")->GetComponent(i, 0)));
  }
  std::printf("from the grid alone: Radius differs by at most %.3g mm\n", largestRadiusChange);
  FC_CHECK(largestRadiusChange <= 1e-9);

  // A grid without the boundaries' field data (flow.vtu from before it
  // existed) gets them from its caps and still gives a centerline.
  vtkNew<vtkUnstructuredGrid> bare;
  bare->ShallowCopy(flowReader->GetOutput());
  vtkNew<vtkFieldData> noFields;
  bare->SetFieldData(noFields);
  vtkNew<vtkIsobarCenterlineFilter> fromBareGrid;
  fromBareGrid->SetInputData(bare);
  fromBareGrid->Update();
  FC_CHECK(std::string(fromBareGrid->GetErrorMessage()).empty());
  FC_CHECK(fromBareGrid->GetOutput(0)->GetNumberOfCells() == expected->GetNumberOfCells());
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions(Run);
}
