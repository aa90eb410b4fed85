#include "qFlowCenterlinePipelineRunner.h"

#include "Errors.h"
#include "IsobarLevels.h"
#include "IsobarPolyData.h"
#include "MarchingTetrahedra.h"

#include <QPointer>
#include <QThread>

#include <algorithm>
#include <chrono>
#include <exception>

namespace {

vtkSmartPointer<vtkPolyData> DisplayIsobars(const fc::PipelineResult& result, int levels)
{
  const std::vector<double>& pressure = result.Flow.Pressure;
  if (levels < 2 || pressure.empty() || pressure.size() != result.Mesh.Points.size())
  {
    return nullptr;
  }
  const auto range = std::minmax_element(pressure.begin(), pressure.end());
  if (!(*range.second > *range.first))
  {
    return nullptr;
  }
  const fc::IsobarSet isobars =
    fc::ExtractIsobars(result.Mesh, pressure, fc::UniformPressureLevels(*range.first, *range.second, levels));
  return fc::IsobarsToPolyData(isobars);
}

} // namespace

qFlowCenterlinePipelineRunner::qFlowCenterlinePipelineRunner(QObject* parent)
  : QObject(parent)
{
}

qFlowCenterlinePipelineRunner::~qFlowCenterlinePipelineRunner()
{
  if (this->Thread)
  {
    this->CancelRequested->store(true);
    this->Pipeline->Cancel();
    this->Thread->wait();
    delete this->Thread;
  }
}

bool qFlowCenterlinePipelineRunner::start(vtkPolyData* surface, const fc::PipelineParameters& parameters)
{
  if (this->Thread)
  {
    return false;
  }
  // VTK objects are not thread safe: the worker gets its own copy.
  vtkSmartPointer<vtkPolyData> copy = vtkSmartPointer<vtkPolyData>::New();
  if (surface)
  {
    copy->DeepCopy(surface);
  }
  this->Result.reset();
  auto pipeline = std::make_shared<fc::FlowCenterlinePipeline>();
  this->Pipeline = pipeline;
  auto cancelRequested = std::make_shared<std::atomic<bool>>(false);
  this->CancelRequested = cancelRequested;
  fc::FlowCenterlinePipeline* pipelinePointer = pipeline.get();
  QPointer<qFlowCenterlinePipelineRunner> self(this);
  const int isobarLevels = this->DisplayIsobarLevels;

  // Progress is throttled in the worker: one queued signal per change of
  // stage or detail, or per 0.5 % of the run, at most every 100 ms within a stage.
  auto lastStage = std::make_shared<std::string>();
  auto lastDetail = std::make_shared<std::string>();
  auto lastFraction = std::make_shared<double>(-1.0);
  auto lastTime = std::make_shared<std::chrono::steady_clock::time_point>();
  pipeline->SetProgressCallback([self, lastStage, lastDetail, lastFraction, lastTime, cancelRequested, pipelinePointer](
                                  const std::string& stage, double fraction, const std::string& detail) {
    if (cancelRequested->load())
    {
      pipelinePointer->Cancel();
    }
    const auto now = std::chrono::steady_clock::now();
    const bool changed = stage != *lastStage || detail != *lastDetail || fraction - *lastFraction >= 0.005;
    if (!changed || (stage == *lastStage && now - *lastTime < std::chrono::milliseconds(100)))
    {
      return;
    }
    *lastStage = stage;
    *lastDetail = detail;
    *lastFraction = fraction;
    *lastTime = now;
    const QString qStage = QString::fromStdString(stage);
    const QString qDetail = QString::fromStdString(detail);
    QMetaObject::invokeMethod(
      self.data(),
      [self, qStage, fraction, qDetail]() {
        if (self)
        {
          emit self->progressChanged(qStage, fraction, qDetail);
        }
      },
      Qt::QueuedConnection);
  });

  this->Thread = QThread::create([self, pipeline, copy, parameters, isobarLevels, cancelRequested]() {
    Outcome outcome = Outcome::Succeeded;
    QString message;
    auto result = std::make_shared<qFlowCenterlineRunResult>();
    try
    {
      result->Pipeline = pipeline->Run(copy, parameters);
      if (cancelRequested->load())
      {
        throw fc::Cancelled();
      }
      try
      {
        result->Isobars = DisplayIsobars(result->Pipeline, isobarLevels);
      }
      catch (const std::exception&)
      {
        result->Isobars = nullptr; // display extra only; the centerline stands
      }
    }
    catch (const fc::Cancelled&)
    {
      outcome = Outcome::Cancelled;
    }
    catch (const fc::InputError& e)
    {
      outcome = Outcome::Failed;
      message = QString::fromUtf8(e.what());
    }
    catch (const fc::ComputeError& e)
    {
      outcome = Outcome::Failed;
      message = QObject::tr("The computation failed: %1").arg(QString::fromUtf8(e.what()));
    }
    catch (const std::bad_alloc&)
    {
      outcome = Outcome::Failed;
      message = QObject::tr("Out of memory: lower \"Mesh cells across\" in Advanced and try again.");
    }
    catch (const std::exception& e)
    {
      outcome = Outcome::Failed;
      message = QObject::tr("Unexpected error: %1").arg(QString::fromUtf8(e.what()));
    }
    if (outcome != Outcome::Succeeded)
    {
      result.reset();
    }
    QMetaObject::invokeMethod(
      self.data(),
      [self, outcome, message, result]() {
        if (self)
        {
          self->onWorkerDone(outcome, message, result);
        }
      },
      Qt::QueuedConnection);
  });
  this->Thread->start();
  emit this->started();
  return true;
}

void qFlowCenterlinePipelineRunner::cancel()
{
  if (this->Pipeline && this->Thread)
  {
    this->CancelRequested->store(true);
    this->Pipeline->Cancel();
  }
}

void qFlowCenterlinePipelineRunner::onWorkerDone(
  Outcome outcome, const QString& message, std::shared_ptr<qFlowCenterlineRunResult> result)
{
  if (this->Thread)
  {
    this->Thread->wait(); // the lambda has returned; this is immediate
    delete this->Thread;
    this->Thread = nullptr;
  }
  this->Pipeline.reset();
  this->CancelRequested.reset();
  switch (outcome)
  {
    case Outcome::Succeeded:
      this->Result = std::move(result);
      emit this->succeeded();
      break;
    case Outcome::Failed:
      emit this->failed(message);
      break;
    case Outcome::Cancelled:
      emit this->cancelled();
      break;
  }
  emit this->finished();
}
