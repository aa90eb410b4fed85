#pragma once
#include "qFlowCenterlineWidgetsExport.h"
// Runs fc::FlowCenterlinePipeline in a worker thread so the window stays
// responsive. Progress arrives as signals in the owner's thread, coalesced:
// at most one every ProgressIntervalMs, always the latest (each update
// repaints the window, which costs tens of milliseconds with a software
// OpenGL). cancel() stops the run at the pipeline's next check.
#include "Errors.h"
#include "FlowCenterlinePipeline.h"
#include "qFlowCenterlineRunner.h"

#include <QElapsedTimer>
#include <QString>

#include <atomic>
#include <memory>
#include <string>

class QThread;
class QTimer;
struct qFlowCenterlineProgressMailbox;

class FC_WIDGETS_EXPORT qFlowCenterlinePipelineRunner : public qFlowCenterlineRunner {
  Q_OBJECT
public:
  // Shortest time between two progressChanged signals.
  static constexpr int ProgressIntervalMs = 100;

  explicit qFlowCenterlinePipelineRunner(QObject* parent = nullptr);
  ~qFlowCenterlinePipelineRunner() override; // cancels and waits for a running job

  // How error messages name points (inside Slicer: RAS).
  void setMessagePointFrame(fc::MessagePointFrame frame) { this->MessageFrame = frame; }

  // Number of isobaric levels computed for display after the run (0: none).
  void setDisplayIsobarLevels(int levels) { this->DisplayIsobarLevels = levels; }

  // The flowcenterline-tetgen helper for runs whose parameters name none, so
  // that a TetGen crash fails the run instead of ending the application.
  // Default: the helper beside the application (fc::FindTetGenExecutableBeside);
  // empty: TetGen runs in the application's process.
  void setTetGenExecutable(const std::string& path) { this->TetGenExecutable = path; }
  const std::string& tetGenExecutable() const { return this->TetGenExecutable; }

  // Copies the surface and starts; false (and nothing happens) when a run is
  // already going.
  bool start(vtkPolyData* surface, const fc::PipelineParameters& parameters) override;
  bool isRunning() const override { return this->Thread != nullptr; }

  // The last successful run (null before the first or after a failed one).
  std::shared_ptr<const qFlowCenterlineRunResult> result() const override { return this->Result; }

public slots:
  void cancel() override;

private:
  enum class Outcome { Succeeded, Failed, Cancelled };
  void onWorkerDone(Outcome outcome, const QString& message, std::shared_ptr<qFlowCenterlineRunResult> result);
  void onProgressPosted();
  void deliverProgress();

  QThread* Thread = nullptr;
  std::shared_ptr<fc::FlowCenterlinePipeline> Pipeline;
  // Set by cancel(); the pipeline's own flag is reset when Run() starts, so a
  // cancel that comes before is re-applied from the progress callback.
  std::shared_ptr<std::atomic<bool>> CancelRequested;
  std::shared_ptr<const qFlowCenterlineRunResult> Result;
  int DisplayIsobarLevels = 12;
  fc::MessagePointFrame MessageFrame = fc::MessagePointFrame::File;
  std::string TetGenExecutable;
  // The worker's latest progress, taken by the owner's thread.
  std::shared_ptr<qFlowCenterlineProgressMailbox> Mailbox;
  QTimer* ProgressTimer = nullptr; // waits out ProgressIntervalMs
  QElapsedTimer ProgressClock;
  qint64 LastProgressMs = -1; // on ProgressClock, of the last signal
};
