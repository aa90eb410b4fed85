#pragma once
// The module panel inside Slicer: MRML selectors for the input (model, or
// segmentation and segment), the endpoint point list with Slicer's place
// widget, and the output nodes, above the Widgets/ panel that holds the
// parameters, Apply / Cancel with progress, the branch table and the exports.
// The pipeline runs in the panel's worker thread; the result is written into
// the scene by vtkSlicerFlowCenterlineLogic in the GUI thread.
#include "qSlicerAbstractModuleWidget.h"
#include "qSlicerFlowCenterlineModuleExport.h"

class qSlicerFlowCenterlineModuleWidgetPrivate;
class qFlowCenterlinePanelWidget;
class vtkMRMLFlowCenterlineParametersNode;
class vtkMRMLNode;

class Q_SLICER_QTMODULES_FLOWCENTERLINE_EXPORT qSlicerFlowCenterlineModuleWidget : public qSlicerAbstractModuleWidget
{
  Q_OBJECT

public:
  typedef qSlicerAbstractModuleWidget Superclass;
  explicit qSlicerFlowCenterlineModuleWidget(QWidget* parent = nullptr);
  ~qSlicerFlowCenterlineModuleWidget() override;

  void enter() override;
  void setMRMLScene(vtkMRMLScene* scene) override;

  vtkMRMLFlowCenterlineParametersNode* parameterNode() const;
  qFlowCenterlinePanelWidget* panel() const;

public slots:
  void setParameterNode(vtkMRMLNode* node);

protected:
  void setup() override;
  QScopedPointer<qSlicerFlowCenterlineModuleWidgetPrivate> d_ptr;

protected slots:
  void onInputNodeChanged(vtkMRMLNode* node);
  void onSegmentChanged(const QString& segmentId);
  void onEndpointsNodeChanged(vtkMRMLNode* node);
  void onOutputNodeChanged();
  void onParametersChanged();
  void onAboutToApply();
  void onRunFinished(bool ok);
  void updateWidgetFromMRML();

private:
  Q_DECLARE_PRIVATE(qSlicerFlowCenterlineModuleWidget);
  Q_DISABLE_COPY(qSlicerFlowCenterlineModuleWidget);
};
