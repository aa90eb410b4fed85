#include "FlowCenterlinePipeline.h"
#include "BoundaryCutter.h"
#include "Errors.h"
#include "FlowSolver.h"
#include "InscribedRadius.h"
#include "LumenMesher.h"
#include "MemoryGuard.h"
#include "SurfaceCoarsening.h"

#include <vtkPolyData.h>

#include <chrono>

namespace fc {

namespace {
// Share of the run each stage takes, roughly as measured on the aorta, so the
// progress bar moves at an even pace.
constexpr double BoundariesEnd = 0.03;
constexpr double MeshEnd = 0.35;
constexpr double FlowEnd = 0.85;
constexpr double CenterlineEnd = 0.97;
} // namespace

Progress FlowCenterlinePipeline::StageProgress(double begin, double end)
{
  return Progress(
    [this, begin, end](const std::string& stage, double fraction, const std::string& detail) {
      if (this->Callback)
      {
        this->Callback(stage, begin + (end - begin) * std::min(1.0, std::max(0.0, fraction)), detail);
      }
    },
    &this->CancelFlag);
}

template <class Work>
void FlowCenterlinePipeline::TimeStage(PipelineResult& result, const std::string& name, Work&& work)
{
  const auto start = std::chrono::steady_clock::now();
  work();
  result.StageSeconds.emplace_back(name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

void FlowCenterlinePipeline::CutBoundaries(
  vtkPolyData* surface, const PipelineParameters& parameters, PipelineResult& result, double share)
{
  if (!surface || surface->GetNumberOfPolys() == 0)
  {
    throw InputError("the input surface has no triangles");
  }
  if (parameters.Endpoints.size() < 2)
  {
    throw InputError("give one inlet and at least one outlet (--inlet X,Y,Z --outlet X,Y,Z)");
  }
  CheckFlowParameters(parameters.Flow);
  TimeStage(result, "boundaries", [&] {
    const Progress progress = this->StageProgress(0, BoundariesEnd * share);
    result.Capped = CutAndCapBoundaries(surface, parameters.Endpoints, progress);
    // A surface much finer than the mesh needs is coarsened and cut again.
    if (parameters.Mesh.CoarsenFineSurface)
    {
      if (vtkSmartPointer<vtkPolyData> coarse = CoarsenFineSurface(surface, result.Capped, parameters.Mesh))
      {
        progress.Report("Cutting boundaries", 0.5, "surface coarsened from " + std::to_string(surface->GetNumberOfPolys()) +
          " to " + std::to_string(coarse->GetNumberOfPolys()) + " triangles");
        result.Capped = CutAndCapBoundaries(coarse, parameters.Endpoints, progress);
      }
    }
  });
}

void FlowCenterlinePipeline::RunFlowStages(
  vtkPolyData* surface, const PipelineParameters& parameters, PipelineResult& result, double share)
{
  this->CutBoundaries(surface, parameters, result, share);
  TimeStage(result, "mesh", [&] {
    // Refuse a mesh that would not fit in memory before TetGen allocates it.
    MemoryGuard::CheckOrThrow(result.Capped, parameters.Mesh, MemoryGuard::LimitBytes());
    result.Mesh = MeshLumen(result.Capped, parameters.Mesh, this->StageProgress(BoundariesEnd * share, MeshEnd * share));
  });
  TimeStage(result, "flow", [&] {
    result.Flow = SolveFlow(result.Mesh, parameters.Flow, this->StageProgress(MeshEnd * share, FlowEnd * share));
  });
}

void FlowCenterlinePipeline::RunCenterlineStages(const PipelineParameters& parameters, PipelineResult& result)
{
  TimeStage(result, "centerline", [&] {
    result.Centerline =
      ExtractCenterline(result.Mesh, result.Flow.Pressure, parameters.Centerline, this->StageProgress(FlowEnd, CenterlineEnd));
  });
  TimeStage(result, "measurements", [&] {
    const Progress progress = this->StageProgress(CenterlineEnd, 1.0);
    ComputeInscribedRadius(result.Centerline, result.Capped.Surface, progress);
    result.Measurements = ComputeCenterlineMeasurements(result.Centerline, parameters.Measurements, progress);
  });
}

PipelineResult FlowCenterlinePipeline::RunFlow(vtkPolyData* surface, const PipelineParameters& parameters)
{
  this->CancelFlag = false;
  PipelineResult result;
  this->RunFlowStages(surface, parameters, result, 1.0 / FlowEnd);
  return result;
}

PipelineParameters FlowCenterlinePipeline::StartCenterlineRun(const PipelineParameters& parameters)
{
  this->CancelFlag = false;
  ValidateCenterlineParameters(parameters.Centerline);
  // The mesh serves the centerline here, not the pressure drop: fine only
  // where the cross-section changes (MeshParameters::SizeField).
  PipelineParameters centerline = parameters;
  centerline.Mesh.Purpose = MeshParameters::SizeField::Centerline;
  return centerline;
}

PipelineResult FlowCenterlinePipeline::Run(vtkPolyData* surface, const PipelineParameters& parameters)
{
  const PipelineParameters centerline = this->StartCenterlineRun(parameters);
  PipelineResult result;
  this->RunFlowStages(surface, centerline, result, 1.0);
  this->RunCenterlineStages(centerline, result);
  this->StageProgress(0, 1).Report("Done", 1.0);
  return result;
}

MemoryEstimate FlowCenterlinePipeline::EstimateRun(vtkPolyData* surface, const PipelineParameters& parameters)
{
  const PipelineParameters centerline = this->StartCenterlineRun(parameters);
  PipelineResult result;
  this->CutBoundaries(surface, centerline, result, 1.0);
  return MemoryGuard::Estimate(result.Capped, centerline.Mesh);
}

} // namespace fc
