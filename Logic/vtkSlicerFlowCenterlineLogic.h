#pragma once
// The Slicer module logic (built only with -DSlicer_DIR): MRML nodes in,
// fc::FlowCenterlinePipeline in the middle, MRML nodes out. It computes
// nothing itself; every stage lives in Logic/<Stage>/ and is tested without
// Slicer.
//
// Coordinates: Slicer's world (RAS) on both sides. The pipeline runs in LPS,
// the file coordinates of everything it writes (Slicer saves models and
// markups in LPS too), so its exports from inside Slicer match the files
// Slicer would save.
#include "vtkSlicerModuleLogic.h"
#include "vtkSlicerFlowCenterlineModuleLogicExport.h"

#include <string>

#ifndef __VTK_WRAP__
#include "FlowCenterlinePipeline.h"
#include <vtkSmartPointer.h>
#include <atomic>
#include <memory>
#endif

class vtkMRMLFlowCenterlineParametersNode;
class vtkPolyData;

class VTK_SLICER_FLOWCENTERLINE_MODULE_LOGIC_EXPORT vtkSlicerFlowCenterlineLogic : public vtkSlicerModuleLogic
{
public:
  static vtkSlicerFlowCenterlineLogic* New();
  vtkTypeMacro(vtkSlicerFlowCenterlineLogic, vtkSlicerModuleLogic);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The whole job, synchronously (scripts, tests): input and endpoints from
  // the node, results into the output nodes it references (created when
  // missing). Invokes vtkCommand::ProgressEvent with a double* (0..1) as it
  // goes. Returns false on bad input, failure or Cancel(), with the reason in
  // GetErrorMessage(); the output nodes are then left as they were.
  bool Run(vtkMRMLFlowCenterlineParametersNode* parameterNode);
  // Safe from any thread: the running Run() stops within a second.
  void Cancel();
  std::string GetErrorMessage() const { return this->ErrorMessage; }
  // The stage the last progress event came from ("mesh", "flow", ...).
  std::string GetProgressStage() const { return this->ProgressStage; }
  // The flowcenterline-tetgen helper that Run() meshes through, so that a
  // TetGen crash fails the run instead of ending Slicer (the module sets the
  // one beside its library); empty: TetGen runs in Slicer's process.
  void SetTetGenExecutable(const std::string& path) { this->TetGenExecutable = path; }
  std::string GetTetGenExecutable() const { return this->TetGenExecutable; }

#ifndef __VTK_WRAP__
  // The parts of Run(), for a GUI that runs the pipeline in a worker thread.
  struct PipelineInput {
    vtkSmartPointer<vtkPolyData> Surface; // LPS, cleaned (fc::PrepareSurface)
    fc::PipelineParameters Parameters;    // endpoints filled in, LPS
  };
  // Throws fc::InputError naming the node and what to fix.
  static PipelineInput PrepareInput(vtkMRMLFlowCenterlineParametersNode* parameterNode);
  static fc::PipelineParameters GetPipelineParameters(vtkMRMLFlowCenterlineParametersNode* parameterNode);
  static void SetPipelineParameters(vtkMRMLFlowCenterlineParametersNode* parameterNode,
    const fc::PipelineParameters& parameters);
  // Writes a result (LPS, as the pipeline gives it) into the output nodes:
  // centerline model (point data Radius, Pressure, Abscissa...), one curve per
  // branch in a subject-hierarchy folder tree mirroring the branch tree, the
  // measurement table, and the flow model when the node asks for it.
  // The input is then shown see-through (opacity InputOpacityAfterRun) when
  // it was opaque, so the centerline inside it can be seen.
  void ApplyResult(vtkMRMLFlowCenterlineParametersNode* parameterNode, const fc::PipelineResult& result);
#endif
  static const double InputOpacityAfterRun;

protected:
  vtkSlicerFlowCenterlineLogic();
  ~vtkSlicerFlowCenterlineLogic() override;
  void RegisterNodes() override;

private:
  vtkSlicerFlowCenterlineLogic(const vtkSlicerFlowCenterlineLogic&) = delete;
  void operator=(const vtkSlicerFlowCenterlineLogic&) = delete;

  std::string ErrorMessage;
  std::string ProgressStage;
  std::string TetGenExecutable;
#ifndef __VTK_WRAP__
  std::shared_ptr<fc::FlowCenterlinePipeline> Running;
  std::atomic<bool> CancelRequested{ false };
#endif
};
