#pragma once
// Runs the panel's job as the FlowCenterlineCLI process through Slicer's CLI
// logic (built only when Slicer has CLI support): a crash in any stage,
// TetGen's included, ends that process and fails the run; Slicer and the
// scene stay as they were. Cancel kills the process (Slicer's CLI logic).
//
// The surface and endpoints the panel prepared (LPS) go to the CLI in
// temporary hidden nodes, which Slicer writes to the files the CLI reads; the
// CLI's outputs come back through its output folder (centerline.vtp,
// tree.json) as the result the module logic puts into the scene, exactly as
// an in-process run's. The temporary nodes are removed when the run ends,
// however it ends.
#include "qFlowCenterlineRunner.h"
#include "qSlicerFlowCenterlineModuleExport.h"

#include <QScopedPointer>
#include <QString>

#include <vtkMRMLCommandLineModuleNode.h>
#include <vtkMRMLScene.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

class qSlicerCLIModule;
class QTemporaryDir;

class vtkObject;
class vtkSlicerCLIModuleLogic;

class Q_SLICER_QTMODULES_FLOWCENTERLINE_EXPORT qSlicerFlowCenterlineCLIRunner : public qFlowCenterlineRunner
{
  Q_OBJECT
public:
  // The CLI's module name in Slicer (slicer.modules.flowcenterlinecli).
  static const char* const ModuleName;

  explicit qSlicerFlowCenterlineCLIRunner(QObject* parent = nullptr);
  ~qSlicerFlowCenterlineCLIRunner() override; // cancels a running job

  void setMRMLScene(vtkMRMLScene* scene);
  // The executable to run when Slicer has no FlowCenterlineCLI module
  // registered (a test, or a module path without the extension's cli-modules).
  void setExecutable(const QString& path) { this->Executable = path; }
  QString executable() const { return this->Executable; }
  // FlowCenterlineCLI beside a loadable module's library (.../cli-modules/),
  // empty when there is none.
  static QString findExecutable(const QString& modulePath);
  // The CLI logic runs go through: Slicer's FlowCenterlineCLI module, else
  // one made from executable(); null (and why in the error) when neither.
  vtkSlicerCLIModuleLogic* cliLogic(QString* error = nullptr);

  bool start(vtkPolyData* surface, const fc::PipelineParameters& parameters) override;
  bool isRunning() const override;
  std::shared_ptr<const qFlowCenterlineRunResult> result() const override { return this->Result; }

  // The CLI node of the running or last run (for tests and scripts); it is
  // not in the scene, so a run leaves nothing there but its results.
  vtkMRMLCommandLineModuleNode* cliNode() const;
  // The CLI's output folder of the running run (empty when none).
  QString outputFolder() const;

public slots:
  void cancel() override;

private:
  void onNodeModified(vtkObject* caller, unsigned long event, void* callData);
  void finish();
  void removeTemporaryNodes();

  struct Run;
  QScopedPointer<Run> Current;
  vtkWeakPointer<vtkMRMLScene> Scene;
  QString Executable;
  QScopedPointer<qSlicerCLIModule> OwnModule; // when Slicer has none registered
  vtkSlicerCLIModuleLogic* Logic = nullptr;
  std::shared_ptr<const qFlowCenterlineRunResult> Result;
  vtkSmartPointer<vtkMRMLCommandLineModuleNode> LastNode;
};
