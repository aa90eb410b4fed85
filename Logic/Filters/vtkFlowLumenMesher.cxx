#include "vtkFlowLumenMesher.h"

#include "BoundaryCutter.h"
#include "Errors.h"
#include "FilterExecution.h"
#include "FlowFieldReader.h"
#include "FlowFieldWriter.h"
#include "LumenMesher.h"
#include "MemoryGuard.h"
#include "SurfaceCoarsening.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointSet.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkFlowLumenMesher);

namespace {
// Share of the mesher's run the cutting takes (the pipeline's 0.03 of 0.35).
constexpr double BoundariesShare = 0.03 / 0.35;
} // namespace

vtkFlowLumenMesher::vtkFlowLumenMesher()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  // As `flowcenterline extract` meshes: for the centerline (fc::FlowCenterlinePipeline::Run).
  this->Parameters.Purpose = fc::MeshParameters::SizeField::Centerline;
}

vtkFlowLumenMesher::~vtkFlowLumenMesher() = default;

void vtkFlowLumenMesher::SetEndpoints(vtkPoints* endpoints)
{
  if (this->Endpoints != endpoints)
  {
    this->Endpoints = endpoints;
    this->Modified();
  }
}

void vtkFlowLumenMesher::SetParameters(const fc::MeshParameters& parameters)
{
  // The purpose stays the filter's (SetMeshForCenterline): a whole struct
  // taken from fc::PipelineParameters would otherwise turn it to flow's mesh.
  const fc::MeshParameters::SizeField purpose = this->Parameters.Purpose;
  this->Parameters = parameters;
  this->Parameters.Purpose = purpose;
  this->Modified();
}

void vtkFlowLumenMesher::SetAbortExecute(vtkTypeBool abort)
{
  this->CancelFlag = abort != 0;
  this->Superclass::SetAbortExecute(abort);
}

vtkMTimeType vtkFlowLumenMesher::GetMTime()
{
  const vtkMTimeType own = this->Superclass::GetMTime();
  return this->Endpoints ? std::max(own, this->Endpoints->GetMTime()) : own;
}

int vtkFlowLumenMesher::FillInputPortInformation(int port, vtkInformation* info)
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

int vtkFlowLumenMesher::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkFlowLumenMesher::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  ++this->NumberOfExecutions;
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[0], 0);
  vtkPointSet* endpointSet = vtkPointSet::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* capped = vtkPolyData::GetData(outputVector, 1);

  vtkPoints* endpointPoints = endpointSet ? endpointSet->GetPoints() : this->Endpoints.Get();
  std::vector<Eigen::Vector3d> endpoints;
  for (vtkIdType i = 0; endpointPoints && i < endpointPoints->GetNumberOfPoints(); ++i)
  {
    double p[3];
    endpointPoints->GetPoint(i, p);
    endpoints.emplace_back(p[0], p[1], p[2]);
  }

  fc::FilterExecution execution(this, &this->CancelFlag);
  const int status = execution.Run(
    [&] {
      if (!surface || surface->GetNumberOfPolys() == 0)
      {
        throw fc::InputError("vtkFlowLumenMesher: the input surface has no triangles");
      }
      if (endpoints.size() < 2)
      {
        throw fc::InputError("vtkFlowLumenMesher: give one inlet and at least one outlet (SetEndpoints or input "
                             "port 1, inlet first); got " + std::to_string(endpoints.size()) + " endpoints");
      }
      const fc::Progress cutting = execution.StageProgress(0, BoundariesShare);
      fc::CappedSurface cut = fc::CutAndCapBoundaries(surface, endpoints, cutting);
      // As the pipeline does: a surface much finer than the mesh needs is coarsened and cut again.
      if (this->Parameters.CoarsenFineSurface)
      {
        if (vtkSmartPointer<vtkPolyData> coarse = fc::CoarsenFineSurface(surface, cut, this->Parameters))
        {
          cut = fc::CutAndCapBoundaries(coarse, endpoints, cutting);
        }
      }
      fc::MemoryGuard::CheckOrThrow(cut, this->Parameters, fc::MemoryGuard::LimitBytes());
      const fc::TetMesh mesh = fc::MeshLumen(cut, this->Parameters, execution.StageProgress(BoundariesShare, 1.0));
      vtkSmartPointer<vtkUnstructuredGrid> meshGrid;
      meshGrid.TakeReference(fc::NewFlowFieldGrid(mesh, nullptr));
      grid->ShallowCopy(meshGrid);
      capped->ShallowCopy(cut.Surface);
      capped->GetFieldData()->Initialize();
      fc::AddBoundaryFieldData(capped->GetFieldData(), cut.Boundaries);
    },
    this->ErrorMessage);
  this->Cancelled = execution.WasCancelled();
  this->ErrorKind = execution.ErrorKind();
  if (status == 0 || this->Cancelled)
  {
    grid->Initialize();
    capped->Initialize();
  }
  return status;
}

void vtkFlowLumenMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Endpoints: " << (this->Endpoints ? this->Endpoints->GetNumberOfPoints() : 0) << " points\n";
  os << indent << "CellsAcrossDiameter: " << this->GetCellsAcrossDiameter() << "\n";
  os << indent << "MinimumCellsAcrossDiameter: " << this->GetMinimumCellsAcrossDiameter() << "\n";
  os << indent << "RadiusEdgeRatio: " << this->GetRadiusEdgeRatio() << "\n";
  os << indent << "MinDihedralAngle: " << this->GetMinDihedralAngle() << "\n";
  os << indent << "MaxEdgeLength: " << this->GetMaxEdgeLength() << "\n";
  os << indent << "WallRefinement: " << this->GetWallRefinement() << "\n";
  os << indent << "CoarsenFineSurface: " << this->GetCoarsenFineSurface() << "\n";
  os << indent << "RemeshCoarseWall: " << this->GetRemeshCoarseWall() << "\n";
  os << indent << "CheckSelfIntersections: " << this->GetCheckSelfIntersections() << "\n";
  os << indent << "NumberOfExecutions: " << this->NumberOfExecutions << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
  os << indent << "ErrorKind: " << this->ErrorKind << "\n";
}
