// flowcenterline-gui-benchmark: how the Qt panel behaves in time, figures the
// tests do not assert (the machines are shared; a test must not fail on a
// slow minute). On the Y phantom in the standalone main window:
// - Apply to result shown: wall time, timer ticks, the largest gap between two
//   ticks of a 10 ms timer and the most GUI-thread CPU time within one gap
//   (work that kept the event loop from turning), with the events that filled
//   gaps over 50 ms;
// - Cancel during the flow solve: the time until the run has stopped.
// Needs a display: xvfb-run -a flowcenterline-gui-benchmark [--runs N]
#include "BranchingPhantoms.h"
#include "Markups.h"
#include "CenterlinePolyData.h"
#include "qFlowCenterlineMainWindow.h"
#include "qFlowCenterlinePanelWidget.h"
#include "qFlowCenterlineParametersWidget.h"
#include "qFlowCenterlinePipelineRunner.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QPushButton>
#include <QDoubleSpinBox>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

namespace {

// CPU time of the calling thread (ms): a GUI thread that worked through a gap
// tells apart from one the system did not schedule.
double ThreadCpuMs()
{
#if defined(__unix__) || defined(__APPLE__)
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
#else
  return 0; // no per-thread CPU clock here: the "CPU in a gap" figure reads 0
#endif
}

// Times the events the GUI thread delivers while Clock is set.
class EventTimingApplication : public QApplication {
public:
  using QApplication::QApplication;
  struct SlowEvent {
    qint64 StartMs;
    qint64 DurationMs;
    int Type;
    QString Receiver;
  };
  bool notify(QObject* receiver, QEvent* event) override
  {
    if (!this->Clock)
    {
      return QApplication::notify(receiver, event);
    }
    const qint64 start = this->Clock->elapsed();
    const bool result = QApplication::notify(receiver, event);
    const qint64 duration = this->Clock->elapsed() - start;
    if (duration >= 10)
    {
      this->Slow.push_back({ start, duration, static_cast<int>(event->type()),
        QString::fromLatin1(receiver->metaObject()->className()) + QLatin1Char(' ') + receiver->objectName() });
    }
    return result;
  }
  const QElapsedTimer* Clock = nullptr;
  std::vector<SlowEvent> Slow;
};

void Wait(int ms)
{
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

bool WaitFor(qFlowCenterlinePanelWidget* panel, int timeoutMs)
{
  QElapsedTimer clock;
  clock.start();
  while (panel->isRunning() && clock.elapsed() < timeoutMs)
  {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  return !panel->isRunning();
}

void MeasureApply(EventTimingApplication& application, qFlowCenterlinePanelWidget* panel)
{
  struct Tick {
    qint64 Ms;
    double CpuMs;
  };
  std::vector<Tick> ticks;
  QElapsedTimer clock;
  QTimer timer;
  timer.setInterval(10);
  QObject::connect(&timer, &QTimer::timeout, [&]() { ticks.push_back({ clock.elapsed(), ThreadCpuMs() }); });
  application.Slow.clear();
  clock.start();
  application.Clock = &clock;
  ticks.push_back({ 0, ThreadCpuMs() });
  timer.start();
  panel->applyButton()->click();
  WaitFor(panel, 600000);
  const qint64 runMs = clock.elapsed();
  Wait(300); // the result's render, queued after the run
  ticks.push_back({ clock.elapsed(), ThreadCpuMs() });
  timer.stop();
  application.Clock = nullptr;
  qint64 maxGap = 0;
  double maxGapWork = 0;
  int longGaps = 0;
  for (size_t i = 1; i < ticks.size(); ++i)
  {
    const qint64 gap = ticks[i].Ms - ticks[i - 1].Ms;
    maxGap = std::max(maxGap, gap);
    maxGapWork = std::max(maxGapWork, ticks[i].CpuMs - ticks[i - 1].CpuMs);
    if (gap > 50)
    {
      ++longGaps;
      for (const EventTimingApplication::SlowEvent& e : application.Slow)
      {
        if (e.StartMs < ticks[i].Ms && e.StartMs + e.DurationMs > ticks[i - 1].Ms)
        {
          std::printf("    gap of %lld ms at %lld ms: event type %d to %s, %lld ms\n", static_cast<long long>(gap),
            static_cast<long long>(ticks[i].Ms), e.Type, qPrintable(e.Receiver), static_cast<long long>(e.DurationMs));
        }
      }
    }
  }
  std::printf("  apply to result shown: %lld ms, %zu timer ticks, largest gap %lld ms, most CPU in a gap %.1f ms, "
              "%d gaps over 50 ms, result %s\n",
    static_cast<long long>(runMs), ticks.size(), static_cast<long long>(maxGap), maxGapWork, longGaps,
    panel->hasResult() ? "shown" : "missing");
}

void MeasureCancel(qFlowCenterlinePanelWidget* panel)
{
  QString stage;
  QObject::connect(panel->runner(), &qFlowCenterlinePipelineRunner::progressChanged,
    [&stage](const QString& s, double, const QString&) { stage = s; });
  panel->applyButton()->click();
  QElapsedTimer wait;
  wait.start();
  while (panel->isRunning() && stage != QStringLiteral("Solving flow") && wait.elapsed() < 300000)
  {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  if (!panel->isRunning())
  {
    std::printf("  cancel: the run ended before the flow solve\n");
    return;
  }
  QElapsedTimer clock;
  clock.start();
  panel->cancelButton()->click();
  WaitFor(panel, 60000);
  std::printf("  cancel during \"%s\": stopped after %lld ms\n", qPrintable(stage), static_cast<long long>(clock.elapsed()));
  QObject::disconnect(panel->runner(), nullptr, nullptr, nullptr);
}

} // namespace

int main(int argc, char* argv[])
{
  int runs = 3;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
    {
      runs = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--help"))
    {
      std::printf("usage: xvfb-run -a flowcenterline-gui-benchmark [--runs N]\n");
      return 0;
    }
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  EventTimingApplication application(argc, argv);
  const QString folder = QDir::temp().filePath(QStringLiteral("flowcenterline-gui-benchmark"));
  QDir().mkpath(folder);
  const fc::Phantom y = fc::MakeYBifurcation();
  const QString surface = folder + QStringLiteral("/y.vtp");
  fc::WritePolyDataFile(y.ClosedSurface, surface.toStdString());
  std::vector<fc::MarkupsControlPoint> points;
  for (size_t i = 0; i < y.Endpoints.size(); ++i)
  {
    fc::MarkupsControlPoint point;
    point.Position = y.Endpoints[i];
    point.Selected = i != 0;
    points.push_back(point);
  }
  const QString endpoints = folder + QStringLiteral("/y-endpoints.mrk.json");
  fc::WriteJsonFile(fc::BuildPointListMarkups(points), endpoints.toStdString());

  qFlowCenterlineMainWindow window;
  window.resize(1200, 800);
  window.show();
  Wait(300);
  qFlowCenterlinePanelWidget* panel = window.panel();
  panel->parametersWidget()->cellsAcrossSpinBox()->setValue(6);
  if (!window.openFile(surface) || !window.openFile(endpoints))
  {
    std::fprintf(stderr, "flowcenterline-gui-benchmark: %s\n", qPrintable(panel->errorText()));
    return 1;
  }
  std::printf("Y phantom, 6 cells across, %d runs\n", runs);
  for (int run = 0; run < runs; ++run)
  {
    std::printf("run %d\n", run + 1);
    MeasureApply(application, panel);
    MeasureCancel(panel);
  }
  return 0;
}
