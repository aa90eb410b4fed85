#pragma once
#include "qFlowCenterlineWidgetsExport.h"
// The module panel: endpoints (placed in the 3D view, listed in a table,
// loaded from and saved to a Slicer point list), the Advanced parameters,
// Apply / Cancel with progress, the branch table and the exports.
//
// Standalone, it drives a qFlowCenterlineSceneWidget given with
// setSceneWidget(). Inside Slicer the module widget hosts it with
// setInputFromHost(true): MRML selectors and Slicer's views take the input,
// endpoint and display sections, and the host fills in the surface and the
// endpoints when aboutToApply() is emitted.
#include "FlowCenterlinePipeline.h"
#include "qFlowCenterlinePipelineRunner.h"

#include <QWidget>

#include <Eigen/Core>
#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QTableWidget;
class QToolButton;
class qFlowCenterlineParametersWidget;
class qFlowCenterlineSceneWidget;
class vtkPolyData;

class FC_WIDGETS_EXPORT qFlowCenterlinePanelWidget : public QWidget {
  Q_OBJECT
public:
  explicit qFlowCenterlinePanelWidget(QWidget* parent = nullptr);
  ~qFlowCenterlinePanelWidget() override;

  void setSceneWidget(qFlowCenterlineSceneWidget* scene);

  // Hides the input, endpoint and display sections: the host provides them.
  void setInputFromHost(bool fromHost);
  bool inputFromHost() const { return this->InputFromHost; }
  qFlowCenterlineSceneWidget* sceneWidget() const { return this->Scene; }

  // Surface: read with fc::ReadSurface, or a labelmap / segmentation turned
  // into a surface with its ends detected; false and the error shown on failure.
  bool loadSurface(const QString& path);
  void setSurface(vtkPolyData* surface, const QString& name);
  vtkPolyData* surface() const { return this->Surface; }

  // Endpoints: inlet first, then outlets (mm, file coordinates).
  const std::vector<Eigen::Vector3d>& endpoints() const { return this->Endpoints; }
  void setEndpoints(const std::vector<Eigen::Vector3d>& endpoints);
  void addEndpoint(const Eigen::Vector3d& point);
  void moveEndpoint(int index, const Eigen::Vector3d& point);
  void removeEndpoint(int index);
  // Makes the endpoint the inlet (the former inlet becomes an outlet).
  void makeInlet(int index);
  // Endpoints found on the surface (open rims, ModelFaceID caps or the tips of
  // a closed surface); false and the error shown when unavailable or failed.
  bool detectEnds();
  // Slicer point list .mrk.json; false and the error shown on failure.
  bool loadEndpoints(const QString& path);
  bool saveEndpoints(const QString& path);

  fc::PipelineParameters parameters() const; // Advanced values + endpoints
  qFlowCenterlineParametersWidget* parametersWidget() const { return this->Parameters; }

  // Starts the run; false (error shown) when the input is incomplete or a run is going.
  bool apply();
  void cancel();
  bool isRunning() const;
  std::shared_ptr<const qFlowCenterlineRunResult> result() const { return this->Result; }
  bool hasResult() const { return this->Result != nullptr; }
  // Forgets the result, the error and the progress (a host's scene was closed).
  void clearResult();

  // Exports of the current result; false and the error shown on failure.
  bool exportAll(const QString& folder);        // fc::WriteCenterlineOutputs
  bool exportCurves(const QString& folder);     // curves/branch-N.mrk.json
  bool exportCenterline(const QString& path);   // centerline.vtp
  bool exportPaths(const QString& path);        // paths.vtp
  bool exportMeasurements(const QString& path); // measurements.csv

  QString errorText() const;
  void showError(const QString& message);
  void clearError();

  // For tests and the viewer.
  QTableWidget* endpointTable() const { return this->EndpointTable; }
  QTableWidget* branchTable() const { return this->BranchTable; }
  QPushButton* applyButton() const { return this->ApplyButton; }
  QPushButton* cancelButton() const { return this->CancelButton; }
  QPushButton* detectEndsButton() const { return this->DetectEndsButton; }
  QProgressBar* progressBar() const { return this->Progress; }
  QLabel* progressLabel() const { return this->ProgressLabel; }
  QCheckBox* isobarsCheckBox() const { return this->ShowIsobars; }
  // The in-process runner (its settings apply whenever it is the job runner).
  qFlowCenterlinePipelineRunner* runner() const { return this->Runner; }
  // What Apply runs the job through: runner() unless a host sets another
  // (Slicer: the CLI process); null restores runner(). Ignored while running.
  void setJobRunner(qFlowCenterlineRunner* runner);
  qFlowCenterlineRunner* jobRunner() const { return this->Job; }

signals:
  // Emitted by apply() before it looks at the surface and endpoints: a host
  // sets them here, or calls showError() to stop the run.
  void aboutToApply();
  void endpointsChanged();
  void runStarted();
  // ok: a new result is shown; otherwise cancelled or failed (error shown).
  void runFinished(bool ok);
  void errorShown(const QString& message);

private slots:
  void onProgress(const QString& stage, double fraction, const QString& detail);
  void onSucceeded();
  void onFailed(const QString& message);
  void onCancelled();
  void onRunnerFinished();
  void onEndpointSelectionChanged();
  void onBranchSelectionChanged();
  void updateButtons();

private:
  void buildUi();
  void updateEndpointTable();
  void updateBranchTable();
  void showResult();
  void setResult(std::shared_ptr<const qFlowCenterlineRunResult> result);
  int selectedEndpointRow() const;
  bool requireResult();
  template <class Write>
  bool runExport(const QString& what, Write&& write);

  qFlowCenterlineSceneWidget* Scene = nullptr;
  vtkSmartPointer<vtkPolyData> Surface;
  QString SurfaceName;
  std::vector<Eigen::Vector3d> Endpoints;
  qFlowCenterlinePipelineRunner* Runner = nullptr;
  qFlowCenterlineRunner* Job = nullptr; // Runner or the host's
  std::shared_ptr<const qFlowCenterlineRunResult> Result;

  bool InputFromHost = false;
  QGroupBox* InputBox = nullptr;
  QGroupBox* EndpointBox = nullptr;
  QGroupBox* DisplayBox = nullptr;
  QLabel* SurfaceLabel = nullptr;
  QTableWidget* EndpointTable = nullptr;
  QPushButton* DetectEndsButton = nullptr;
  QPushButton* MakeInletButton = nullptr;
  QPushButton* DeleteButton = nullptr;
  QPushButton* LoadEndpointsButton = nullptr;
  QPushButton* SaveEndpointsButton = nullptr;
  QToolButton* AdvancedToggle = nullptr;
  qFlowCenterlineParametersWidget* Parameters = nullptr;
  QPushButton* ApplyButton = nullptr;
  QPushButton* CancelButton = nullptr;
  QProgressBar* Progress = nullptr;
  QLabel* ProgressLabel = nullptr;
  QLabel* ErrorLabel = nullptr;
  QSlider* OpacitySlider = nullptr;
  QComboBox* ColorByCombo = nullptr;
  QCheckBox* ShowIsobars = nullptr;
  QTableWidget* BranchTable = nullptr;
  QList<QPushButton*> ExportButtons;
};
