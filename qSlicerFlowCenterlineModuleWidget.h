#pragma once
// The module panel inside Slicer: MRML selectors for the input (model, or
// segmentation and segment), the endpoint point list with Slicer's place
// widget, and the output nodes, above the Widgets/ panel that holds the
// parameters, Apply / Cancel with progress, the branch table and the exports.
// With Slicer's CLI support the pipeline runs as the FlowCenterlineCLI
// process through Slicer's CLI logic (a crash there leaves Slicer running);
// without it, and for runs that keep the flow field, in the panel's worker
// thread. Either way the result is written into the scene by
// vtkSlicerFlowCenterlineLogic in the GUI thread.
#include "qSlicerAbstractModuleWidget.h"
#include "qSlicerFlowCenterlineModuleExport.h"

class qSlicerFlowCenterlineModuleWidgetPrivate;
class qFlowCenterlinePanelWidget;
class qFlowCenterlineRunner;
class vtkMRMLFlowCenterlineParametersNode;
class vtkMRMLNode;

class Q_SLICER_QTMODULES_FLOWCENTERLINE_EXPORT qSlicerFlowCenterlineModuleWidget : public qSlicerAbstractModuleWidget
{
  Q_OBJECT

public:
  typedef qSlicerAbstractModuleWidget Superclass;
  explicit qSlicerFlowCenterlineModuleWidget(QWidget* parent = nullptr);
  ~qSlicerFlowCenterlineModuleWidget() override;

  // The panel always shows the scene's parameter node: entering the module
  // makes one when the scene has none, a closed scene gets a new one (when
  // the module is shown), an imported scene brings its own.
  void enter() override;
  void exit() override;
  void setMRMLScene(vtkMRMLScene* scene) override;

  vtkMRMLFlowCenterlineParametersNode* parameterNode() const;
  qFlowCenterlinePanelWidget* panel() const;
  // The runner Apply uses for the FlowCenterlineCLI process (a
  // qSlicerFlowCenterlineCLIRunner); null when Slicer has no CLI support, and
  // then the panel computes in Slicer's process.
  qFlowCenterlineRunner* cliRunner() const;

public slots:
  void setParameterNode(vtkMRMLNode* node);

protected:
  void setup() override;
  // The scene's parameter node (its last one: after an import, the imported
  // one), made when there is none and `create` is on.
  void selectSceneParameterNode(bool create);
  QScopedPointer<qSlicerFlowCenterlineModuleWidgetPrivate> d_ptr;

protected slots:
  void onSceneStartClose();
  void onSceneEndClose();
  void onSceneEndImport();
  void onNodeRemoved(vtkObject* scene, vtkObject* node);
  void onInputNodeChanged(vtkMRMLNode* node);
  void onSegmentChanged(const QString& segmentId);
  void onEndpointsNodeChanged(vtkMRMLNode* node);
  void onOutputNodeChanged();
  void onParametersChanged();
  void onAboutToApply();
  void onRunStarted();
  void onRunFinished(bool ok);
  void updateWidgetFromMRML();

private:
  Q_DECLARE_PRIVATE(qSlicerFlowCenterlineModuleWidget);
  Q_DISABLE_COPY(qSlicerFlowCenterlineModuleWidget);
};
