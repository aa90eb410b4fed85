#include "qFlowCenterlinePipelineRunner.h"

#include "Errors.h"
#include "IsobarLevels.h"
#include "IsobarPolyData.h"
#include "MarchingTetrahedra.h"
#include "TetGenExecutable.h"
#include <QCoreApplication>

#include <QPointer>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <exception>
#include <mutex>

// The worker writes its latest progress here and posts one queued call
// until the owner's thread has taken it: a fast stage cannot flood the event
// loop, and the last update is never lost.
struct qFlowCenterlineProgressMailbox {
  std::mutex Mutex;
  std::string Stage;
  std::string Detail;
  double Fraction = 0;
  bool Posted = false; // a queued call is on its way
};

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
  : qFlowCenterlineRunner(parent)
  , ProgressTimer(new QTimer(this))
{
  this->ProgressTimer->setSingleShot(true);
  connect(this->ProgressTimer, &QTimer::timeout, this, &qFlowCenterlinePipelineRunner::deliverProgress);
  this->ProgressClock.start();
  if (QCoreApplication::instance())
  {
    this->TetGenExecutable = fc::FindTetGenExecutableBeside(QCoreApplication::applicationFilePath().toStdString());
  }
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

  auto mailbox = std::make_shared<qFlowCenterlineProgressMailbox>();
  this->Mailbox = mailbox;
  this->LastProgressMs = -1;
  pipeline->SetProgressCallback([self, mailbox, cancelRequested, pipelinePointer](
                                  const std::string& stage, double fraction, const std::string& detail) {
    if (cancelRequested->load())
    {
      pipelinePointer->Cancel();
    }
    {
      std::lock_guard<std::mutex> lock(mailbox->Mutex);
      mailbox->Stage = stage;
      mailbox->Detail = detail;
      mailbox->Fraction = fraction;
      if (mailbox->Posted)
      {
        return;
      }
      mailbox->Posted = true;
    }
    QMetaObject::invokeMethod(
      self.data(),
      [self, mailbox]() {
        if (self && self->Mailbox == mailbox)
        {
          self->onProgressPosted();
        }
      },
      Qt::QueuedConnection);
  });

  fc::PipelineParameters runParameters = parameters;
  if (runParameters.Mesh.TetGenExecutable.empty())
  {
    runParameters.Mesh.TetGenExecutable = this->TetGenExecutable;
  }
  const fc::MessagePointFrame frame = this->MessageFrame;
  this->Thread = QThread::create([self, pipeline, copy, parameters = runParameters, isobarLevels, cancelRequested, frame]() {
    const fc::ScopedMessagePointFrame messageFrame(frame);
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

void qFlowCenterlinePipelineRunner::onProgressPosted()
{
  if (this->ProgressTimer->isActive())
  {
    return; // the timer delivers the latest
  }
  const qint64 since = this->ProgressClock.elapsed() - this->LastProgressMs;
  if (this->LastProgressMs < 0 || since >= ProgressIntervalMs)
  {
    this->deliverProgress();
  }
  else
  {
    this->ProgressTimer->start(static_cast<int>(ProgressIntervalMs - since));
  }
}

void qFlowCenterlinePipelineRunner::deliverProgress()
{
  if (!this->Mailbox || !this->Thread)
  {
    return;
  }
  QString stage, detail;
  double fraction = 0;
  {
    std::lock_guard<std::mutex> lock(this->Mailbox->Mutex);
    stage = QString::fromStdString(this->Mailbox->Stage);
    detail = QString::fromStdString(this->Mailbox->Detail);
    fraction = this->Mailbox->Fraction;
    this->Mailbox->Posted = false;
  }
  this->LastProgressMs = this->ProgressClock.elapsed();
  emit this->progressChanged(stage, fraction, detail);
}

void qFlowCenterlinePipelineRunner::onWorkerDone(
  Outcome outcome, const QString& message, std::shared_ptr<qFlowCenterlineRunResult> result)
{
  this->ProgressTimer->stop(); // progress after the end would be stale
  this->Mailbox.reset();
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
