#pragma once
#include "qFlowCenterlineWidgetsExport.h"
// What the panel runs a job through: the pipeline in a worker thread of this
// process (qFlowCenterlinePipelineRunner), or, inside a Slicer built with CLI
// support, the FlowCenterlineCLI process through Slicer's CLI logic. The
// panel only starts, cancels and listens; the signals are the same for both.
#include "FlowCenterlinePipeline.h"

#include <QObject>
#include <QString>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <memory>

// What a successful run leaves for display and export.
struct qFlowCenterlineRunResult {
  fc::PipelineResult Pipeline;
  // Isobaric surfaces on a few uniform pressure levels, for display only
  // (cell array "Pressure"); null when they could not be computed.
  vtkSmartPointer<vtkPolyData> Isobars;
};

class FC_WIDGETS_EXPORT qFlowCenterlineRunner : public QObject {
  Q_OBJECT
public:
  explicit qFlowCenterlineRunner(QObject* parent = nullptr);
  ~qFlowCenterlineRunner() override;

  // Starts a run on the surface (file coordinates, LPS) with the parameters
  // (endpoints included); false (and nothing happens) when one is going or
  // it could not start (then failed() was emitted, or nothing at all).
  virtual bool start(vtkPolyData* surface, const fc::PipelineParameters& parameters) = 0;
  virtual bool isRunning() const = 0;
  // The last successful run (null before the first or after a failed one).
  virtual std::shared_ptr<const qFlowCenterlineRunResult> result() const = 0;

public slots:
  virtual void cancel() = 0;

signals:
  void started();
  // overallFraction 0..1 over the whole run.
  void progressChanged(const QString& stage, double overallFraction, const QString& detail);
  void succeeded();
  // message says what went wrong and what to change.
  void failed(const QString& message);
  void cancelled();
  // After succeeded / failed / cancelled, once the job is gone.
  void finished();
};
