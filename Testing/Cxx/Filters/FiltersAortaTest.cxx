// Issue 15 on real data: vtkFlowCenterlineFilter on VMTK's aorta at the
// defaults (the surface coarsened before meshing, TetGen refining it) gives
// fc::FlowCenterlinePipeline's centerline bit for bit; a saved flow.vtu with
// the capped surface gives it again through vtkIsobarCenterlineFilter.
#include "FiltersTesting.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"
#include "vtkFlowCenterlineFilter.h"
#include "vtkIsobarCenterlineFilter.h"

#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace {

int Run()
{
  const std::string surfacePath = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  FC_REQUIRE_SHARED_DATA(surfacePath);
  const vtkSmartPointer<vtkPolyData> surface = fc::ReadSurface(surfacePath);
  fc::PipelineParameters parameters;
  parameters.Endpoints = { { 221.48, 181.08, 22.50 }, { 235.55, 98.44, 30.27 }, { 209.18, 100.82, 33.00 } };
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult reference = pipeline.Run(surface, parameters);
  const vtkSmartPointer<vtkPolyData> expected = fc::BuildCenterlinePolyData(reference.Centerline);
  std::printf("pipeline: %d tets, %zu branches, %lld centerline points\n", reference.Mesh.NumberOfTetrahedra(),
    reference.Centerline.Branches.size(), static_cast<long long>(expected->GetNumberOfPoints()));

  vtkNew<vtkFlowCenterlineFilter> filter;
  filter->SetInputData(surface);
  filter->SetEndpoints(fctest::EndpointPoints(parameters.Endpoints));
  filter->Update();
  FC_CHECK(std::string(filter->GetErrorMessage()).empty());
  FC_CHECK(fctest::SamePolyData(expected, filter->GetOutput(0), "aorta centerline (composite)"));
  FC_CHECK(fctest::SamePolyData(reference.Capped.Surface, filter->GetCappedSurfaceOutput(), "aorta capped surface"));

  const std::string flowPath = fctest::OutputFile("filters-aorta-flow.vtu");
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(filter->GetFlowOutput());
  writer->SetFileName(flowPath.c_str());
  FC_CHECK(writer->Write() == 1);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(flowPath.c_str());
  vtkNew<vtkIsobarCenterlineFilter> fromFile;
  fromFile->SetInputConnection(reader->GetOutputPort());
  fromFile->SetInputData(1, filter->GetCappedSurfaceOutput());
  fromFile->Update();
  FC_CHECK(std::string(fromFile->GetErrorMessage()).empty());
  FC_CHECK(fctest::SamePolyData(expected, fromFile->GetOutput(0), "aorta centerline from flow.vtu"));
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions(Run);
}
