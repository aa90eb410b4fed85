#include "vtkIsobarCenterlineFilter.h"

#include "CenterlinePolyData.h"
#include "Errors.h"
#include "FilterExecution.h"
#include "FlowFieldReader.h"
#include "InscribedRadius.h"
#include "IsobarOutput.h"
#include "IsobarPolyData.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkIsobarCenterlineFilter);

namespace {
// The centerline takes 0.12 of the pipeline's last 0.15, the inscribed radius the rest.
constexpr double CenterlineShare = 0.12 / 0.15;

// The grid's boundary triangles with their BoundaryId, as a surface to
// measure the inscribed radius on when no capped surface is connected.
vtkSmartPointer<vtkPolyData> BoundaryTriangles(const fc::TetMesh& mesh, vtkUnstructuredGrid* grid)
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(grid->GetPoints());
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIntArray> ids;
  ids->SetName("BoundaryId");
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    const vtkIdType points[3] = { mesh.Faces[f][0], mesh.Faces[f][1], mesh.Faces[f][2] };
    triangles->InsertNextCell(3, points);
    ids->InsertNextValue(mesh.FaceBoundaryIds[f]);
  }
  surface->SetPolys(triangles);
  surface->GetCellData()->AddArray(ids);
  return surface;
}
} // namespace

vtkIsobarCenterlineFilter::vtkIsobarCenterlineFilter()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkIsobarCenterlineFilter::~vtkIsobarCenterlineFilter() = default;

void vtkIsobarCenterlineFilter::SetParameters(const fc::CenterlineParameters& parameters)
{
  this->Parameters = parameters;
  this->Modified();
}

void vtkIsobarCenterlineFilter::SetAbortExecute(vtkTypeBool abort)
{
  this->CancelFlag = abort != 0;
  this->Superclass::SetAbortExecute(abort);
}

int vtkIsobarCenterlineFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkIsobarCenterlineFilter::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
  return 1;
}

int vtkIsobarCenterlineFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  ++this->NumberOfExecutions;
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkPolyData* cappedSurface = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* centerline = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* isobars = vtkPolyData::GetData(outputVector, 1);
  this->Centerline = fc::CenterlineResult();
  fc::FilterExecution execution(this, &this->CancelFlag);
  const int status = execution.Run(
    [&] {
      fc::ValidateCenterlineParameters(this->Parameters);
      const std::string what = "vtkIsobarCenterlineFilter input";
      const fc::TetMesh mesh = fc::TetMeshFromFlowFieldGrid(grid, what);
      const std::vector<double> pressure = fc::PressureFromFlowFieldGrid(grid, what);
      fc::CenterlineExtractionDetails details =
        fc::ExtractCenterlineDetails(mesh, pressure, this->Parameters, execution.StageProgress(0, CenterlineShare));
      vtkSmartPointer<vtkPolyData> wall = cappedSurface ? vtkSmartPointer<vtkPolyData>(cappedSurface) : BoundaryTriangles(mesh, grid);
      fc::ComputeInscribedRadius(details.Centerline, wall, execution.StageProgress(CenterlineShare, 1.0));
      vtkSmartPointer<vtkPolyData> shown = this->NumberOfDisplayIsobars > 0
        ? fc::BuildIsobarSurfaces(mesh, pressure, this->NumberOfDisplayIsobars)
        : fc::IsobarsToPolyData(details.Isobars);
      centerline->ShallowCopy(fc::BuildCenterlinePolyData(details.Centerline));
      isobars->ShallowCopy(shown);
      this->Centerline = std::move(details.Centerline);
    },
    this->ErrorMessage);
  this->Cancelled = execution.WasCancelled();
  this->ErrorKind = execution.ErrorKind();
  if (status == 0 || this->Cancelled)
  {
    this->Centerline = fc::CenterlineResult();
    centerline->Initialize();
    isobars->Initialize();
  }
  return status;
}

void vtkIsobarCenterlineFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLevels: " << this->GetNumberOfLevels() << "\n";
  os << indent << "LevelPlacement: " << this->GetLevelPlacement() << "\n";
  os << indent << "ArcLengthStepFactor: " << this->GetArcLengthStepFactor() << "\n";
  os << indent << "RetetrahedralizeSamples: " << this->GetRetetrahedralizeSamples() << "\n";
  os << indent << "MinimumTetrahedronQuality: " << this->GetMinimumTetrahedronQuality() << "\n";
  os << indent << "IsobarCenter: " << this->GetIsobarCenter() << "\n";
  os << indent << "LinkRule: " << this->GetLinkRule() << "\n";
  os << indent << "LinkRadiusFactor: " << this->GetLinkRadiusFactor() << "\n";
  os << indent << "OutletReachFactor: " << this->GetOutletReachFactor() << "\n";
  os << indent << "ConnectCaps: " << this->GetConnectCaps() << "\n";
  os << indent << "ThinningAngleDegrees: " << this->GetThinningAngleDegrees() << "\n";
  os << indent << "ThinningDistanceFactor: " << this->GetThinningDistanceFactor() << "\n";
  os << indent << "SmoothingIterations: " << this->GetSmoothingIterations() << "\n";
  os << indent << "IgnoreClosedPieces: " << this->GetIgnoreClosedPieces() << "\n";
  os << indent << "IgnoreNonCrossSections: " << this->GetIgnoreNonCrossSections() << "\n";
  os << indent << "JunctionBackoffFactor: " << this->GetJunctionBackoffFactor() << "\n";
  os << indent << "JunctionMergeFactor: " << this->GetJunctionMergeFactor() << "\n";
  os << indent << "SplineVariant: " << this->GetSplineVariant() << "\n";
  os << indent << "SplineSampling: " << this->GetSplineSampling() << "\n";
  os << indent << "SplineSamples: " << this->GetSplineSamples() << "\n";
  os << indent << "NumberOfDisplayIsobars: " << this->NumberOfDisplayIsobars << "\n";
  os << indent << "NumberOfExecutions: " << this->NumberOfExecutions << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
  os << indent << "ErrorKind: " << this->ErrorKind << "\n";
}
