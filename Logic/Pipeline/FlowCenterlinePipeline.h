#pragma once
// The whole job, stage by stage, as the folders of Logic/ lay it out:
//
//   surface -> Boundaries (cut, cap) -> Mesh (TetGen) -> Flow (pressure)
//           -> Isobars -> Tree -> Spline -> Measurements (radius, geometry)
//
// One object for the command-line tool, the Qt panel and the Slicer logic:
// it reports overall progress through one callback, can be cancelled from
// another thread, and records how long each stage took.
#include "BranchMeasurements.h"
#include "CappedSurface.h"
#include "CenterlineExtraction.h"
#include "CenterlineMeasurements.h"
#include "CenterlineResult.h"
#include "FlowField.h"
#include "FlowParameters.h"
#include "MemoryGuard.h"
#include "MeshParameters.h"
#include "Progress.h"
#include "TetMesh.h"

#include <atomic>
#include <functional>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;

namespace fc {

struct PipelineParameters {
  // Inlet first, then one or more outlets, in file coordinates (mm).
  std::vector<Eigen::Vector3d> Endpoints;
  MeshParameters Mesh;
  FlowParameters Flow;
  CenterlineParameters Centerline;
  MeasurementOptions Measurements;
};

struct PipelineResult {
  CappedSurface Capped;
  TetMesh Mesh;
  FlowField Flow;
  CenterlineResult Centerline;
  CenterlineMeasurements Measurements;
  std::vector<std::pair<std::string, double>> StageSeconds; // in run order
};

class FlowCenterlinePipeline {
public:
  // overallFraction runs 0..1 over the whole run; stage and detail as the
  // stages report them.
  using ProgressCallback = std::function<void(const std::string& stage, double overallFraction, const std::string& detail)>;

  FlowCenterlinePipeline() = default;
  void SetProgressCallback(ProgressCallback callback) { this->Callback = std::move(callback); }

  // Safe to call from any thread; the running stage stops at its next check
  // (well under a second) and Run* throws fc::Cancelled.
  void Cancel() { this->CancelFlag = true; }
  bool CancelRequested() const { return this->CancelFlag.load(); }

  // Boundaries, mesh and flow only (`flowcenterline flow`).
  PipelineResult RunFlow(vtkPolyData* surface, const PipelineParameters& parameters);
  // Everything (`flowcenterline extract`).
  PipelineResult Run(vtkPolyData* surface, const PipelineParameters& parameters);
  // The memory and mesh size Run would meet, from the boundary stage alone
  // (cut, cap, coarsen), before anything large is allocated: what a scheduler
  // asks a cluster for (`flowcenterline extract --estimate-memory`).
  MemoryEstimate EstimateRun(vtkPolyData* surface, const PipelineParameters& parameters);

private:
  // Clears a past Cancel, checks the centerline parameters, and returns the
  // parameters with the mesh sized for the centerline.
  PipelineParameters StartCenterlineRun(const PipelineParameters& parameters);
  void CutBoundaries(vtkPolyData* surface, const PipelineParameters& parameters, PipelineResult& result, double share);
  void RunFlowStages(vtkPolyData* surface, const PipelineParameters& parameters, PipelineResult& result, double share);
  void RunCenterlineStages(const PipelineParameters& parameters, PipelineResult& result);
  Progress StageProgress(double begin, double end);
  template <class Work>
  void TimeStage(PipelineResult& result, const std::string& name, Work&& work);

  ProgressCallback Callback;
  std::atomic<bool> CancelFlag{ false };
};

} // namespace fc
