// Acceptance tests of issue 5: endpoints placed and dragged with the mouse on
// a Y phantom, Apply / Cancel in the worker thread, errors shown, the event
// loop kept alive during the solve, and the viewer's --screenshot command.
#include "qFlowCenterlineMainWindow.h"
#include "qFlowCenterlinePanelWidget.h"
#include "qFlowCenterlineParametersWidget.h"
#include "qFlowCenterlineSceneWidget.h"

#include "BranchingPhantoms.h"
#include "CenterlinePolyData.h"
#include "Markups.h"

#include <QApplication>
#include <QCheckBox>
#include <QColor>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace {

const QString OutputDir = QStringLiteral(FLOWCENTERLINE_TEST_OUTPUT_DIR);

void SendMouse(QWidget* widget, QEvent::Type type, const QPoint& position, Qt::MouseButtons buttons)
{
  const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
  QMouseEvent event(type, QPointF(position), QPointF(widget->mapTo(widget->window(), position)),
    QPointF(widget->mapToGlobal(position)), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(widget, &event);
}

// Waits (processing events) for the panel's runFinished; returns its ok flag.
bool WaitForRun(qFlowCenterlinePanelWidget* panel, QSignalSpy& spy, int timeoutMs)
{
  if (spy.isEmpty() && !spy.wait(timeoutMs))
  {
    return false;
  }
  return spy.takeFirst().at(0).toBool();
}

} // namespace

class qFlowCenterlineWidgetsTest : public QObject {
  Q_OBJECT

private slots:
  void initTestCase();
  void cleanupTestCase();
  void clicksPlaceEndpointsOnTheSurface();
  void dragMovesAnEndpoint();
  void deleteRelabelAndPointListRoundTrip();
  void detectEndsFindsThePhantomEnds();
  void badInputShowsItsError();
  void cancelDuringSolveLeavesNoResult();
  void applyProducesTwoPathsAndKeepsTheEventLoopAlive();
  void screenshotCommandShowsTheCenterline();

private:
  QPoint widgetPositionOf(const Eigen::Vector3d& point) const;

  fc::Phantom Y;
  QString SurfacePath, EndpointsPath;
  std::unique_ptr<qFlowCenterlineMainWindow> Window;
  qFlowCenterlinePanelWidget* Panel = nullptr;
  qFlowCenterlineSceneWidget* Scene = nullptr;
};

QPoint qFlowCenterlineWidgetsTest::widgetPositionOf(const Eigen::Vector3d& point) const
{
  return this->Scene->displayToWidget(this->Scene->worldToDisplay(point));
}

void qFlowCenterlineWidgetsTest::initTestCase()
{
  QDir().mkpath(OutputDir);
  this->Y = fc::MakeYBifurcation();
  this->SurfacePath = OutputDir + QStringLiteral("/y-bifurcation.vtp");
  fc::WritePolyDataFile(this->Y.ClosedSurface, this->SurfacePath.toStdString());
  std::vector<fc::MarkupsControlPoint> points;
  for (size_t i = 0; i < this->Y.Endpoints.size(); ++i)
  {
    fc::MarkupsControlPoint point;
    point.Label = i == 0 ? "inlet" : "outlet";
    point.Position = this->Y.Endpoints[i];
    point.Selected = i != 0;
    points.push_back(point);
  }
  this->EndpointsPath = OutputDir + QStringLiteral("/y-endpoints.mrk.json");
  fc::WriteJsonFile(fc::BuildPointListMarkups(points), this->EndpointsPath.toStdString());

  this->Window = std::make_unique<qFlowCenterlineMainWindow>();
  this->Window->resize(1200, 800);
  this->Window->show();
  QVERIFY(QTest::qWaitForWindowExposed(this->Window.get()));
  this->Panel = this->Window->panel();
  this->Scene = this->Window->scene();
  // Coarse mesh: the runs below take seconds.
  this->Panel->parametersWidget()->cellsAcrossSpinBox()->setValue(6);
  QVERIFY(this->Window->openFile(this->SurfacePath));
  QTest::qWait(100);
}

void qFlowCenterlineWidgetsTest::cleanupTestCase()
{
  this->Window.reset();
}

void qFlowCenterlineWidgetsTest::clicksPlaceEndpointsOnTheSurface()
{
  // Wall points facing the camera (it looks along +y): the parent near the
  // inlet and near the junction, and daughter 1 (toward +x) halfway along.
  const double halfAngle = M_PI / 6;
  const Eigen::Vector3d daughterAxis(std::sin(halfAngle), 0, std::cos(halfAngle));
  const std::vector<Eigen::Vector3d> targets = { Eigen::Vector3d(0, -1.0, 1.0), Eigen::Vector3d(0, -1.0, 4.0),
    Eigen::Vector3d(0, 0, 6.0) + 3.5 * daughterAxis + Eigen::Vector3d(0, -0.8, 0) };
  QWidget* view = this->Scene->vtkWidget();
  for (const Eigen::Vector3d& target : targets)
  {
    const QPoint position = this->widgetPositionOf(target);
    QVERIFY(view->rect().contains(position));
    const Eigen::Vector2d display = this->Scene->worldToDisplay(target);
    Eigen::Vector3d picked;
    const bool hit = this->Scene->pickSurface(display.x(), display.y(), picked);
    qInfo("target (%.2f %.2f %.2f) display (%.1f %.1f) widget (%d %d) direct pick %d (%.3f %.3f %.3f)", target.x(),
      target.y(), target.z(), display.x(), display.y(), position.x(), position.y(), int(hit), picked.x(), picked.y(),
      picked.z());
    SendMouse(view, QEvent::MouseButtonPress, position, Qt::LeftButton);
    SendMouse(view, QEvent::MouseButtonRelease, position, Qt::NoButton);
  }
  QCOMPARE(this->Panel->endpoints().size(), targets.size());
  // The pixel grid puts the pick within a pixel of the target: < 0.1 mm here.
  for (size_t i = 0; i < targets.size(); ++i)
  {
    const double error = (this->Panel->endpoints()[i] - targets[i]).norm();
    qInfo("endpoint %d placed %.4f mm from the clicked surface point", int(i), error);
    QVERIFY2(error < 0.1, qPrintable(QStringLiteral("endpoint %1 is %2 mm off").arg(i).arg(error)));
  }
  QCOMPARE(this->Panel->endpointTable()->rowCount(), 3);
  QCOMPARE(this->Panel->endpointTable()->item(0, 0)->text(), QStringLiteral("Inlet"));
  QCOMPARE(this->Panel->endpointTable()->item(1, 0)->text(), QStringLiteral("Outlet 1"));

  // A click that misses the surface adds nothing.
  SendMouse(view, QEvent::MouseButtonPress, QPoint(3, 3), Qt::LeftButton);
  SendMouse(view, QEvent::MouseButtonRelease, QPoint(3, 3), Qt::NoButton);
  QCOMPARE(this->Panel->endpoints().size(), targets.size());
}

void qFlowCenterlineWidgetsTest::dragMovesAnEndpoint()
{
  QCOMPARE(this->Panel->endpoints().size(), size_t(3));
  vtkCamera* camera = this->Scene->renderer()->GetActiveCamera();
  double cameraBefore[3];
  camera->GetPosition(cameraBefore);

  const Eigen::Vector3d from = this->Panel->endpoints()[1];
  const Eigen::Vector3d to(0, -1.0, 2.5);
  QWidget* view = this->Scene->vtkWidget();
  const QPoint start = this->widgetPositionOf(from);
  const QPoint end = this->widgetPositionOf(to);
  SendMouse(view, QEvent::MouseButtonPress, start, Qt::LeftButton);
  for (int step = 1; step <= 5; ++step)
  {
    SendMouse(view, QEvent::MouseMove, start + (end - start) * step / 5, Qt::LeftButton);
  }
  SendMouse(view, QEvent::MouseButtonRelease, end, Qt::NoButton);

  QCOMPARE(this->Panel->endpoints().size(), size_t(3));
  const double error = (this->Panel->endpoints()[1] - to).norm();
  qInfo("dragged endpoint ends %.4f mm from the target surface point", error);
  QVERIFY(error < 0.1);
  QVERIFY((this->Panel->endpoints()[0] - Eigen::Vector3d(0, -1.0, 1.0)).norm() < 0.1);
  // The camera did not turn while the point was dragged.
  double cameraAfter[3];
  camera->GetPosition(cameraAfter);
  QVERIFY(std::abs(cameraAfter[0] - cameraBefore[0]) + std::abs(cameraAfter[1] - cameraBefore[1]) +
      std::abs(cameraAfter[2] - cameraBefore[2]) < 1e-9);
  QCOMPARE(this->Panel->endpointTable()->item(1, 3)->text(), QString::number(this->Panel->endpoints()[1].z(), 'f', 2));
}

void qFlowCenterlineWidgetsTest::deleteRelabelAndPointListRoundTrip()
{
  const std::vector<Eigen::Vector3d> before = this->Panel->endpoints();
  QCOMPARE(before.size(), size_t(3));
  this->Panel->makeInlet(2);
  QVERIFY((this->Panel->endpoints()[0] - before[2]).norm() < 1e-12);
  QVERIFY((this->Panel->endpoints()[2] - before[0]).norm() < 1e-12);
  this->Panel->removeEndpoint(1);
  QCOMPARE(this->Panel->endpoints().size(), size_t(2));
  QCOMPARE(this->Panel->endpointTable()->rowCount(), 2);

  const QString path = OutputDir + QStringLiteral("/round-trip.mrk.json");
  QVERIFY(this->Panel->saveEndpoints(path));
  const std::vector<Eigen::Vector3d> saved = this->Panel->endpoints();
  this->Panel->setEndpoints({});
  QVERIFY(this->Panel->loadEndpoints(path));
  QCOMPARE(this->Panel->endpoints().size(), saved.size());
  for (size_t i = 0; i < saved.size(); ++i)
  {
    QVERIFY((this->Panel->endpoints()[i] - saved[i]).norm() < 1e-6);
  }
}

void qFlowCenterlineWidgetsTest::detectEndsFindsThePhantomEnds()
{
#ifdef FLOWCENTERLINE_HAVE_VESSEL_INPUT
  QVERIFY(this->Panel->detectEndsButton()->isEnabled());
  QTest::mouseClick(this->Panel->detectEndsButton(), Qt::LeftButton);
  const std::vector<Eigen::Vector3d> found = this->Panel->endpoints();
  QCOMPARE(found.size(), this->Y.Endpoints.size());
  // Each true end (cap center) has a detected end within a parent radius;
  // the widest, the parent, is the inlet.
  for (const Eigen::Vector3d& end : this->Y.Endpoints)
  {
    double nearest = 1e9;
    for (const Eigen::Vector3d& p : found)
    {
      nearest = std::min(nearest, (p - end).norm());
    }
    qInfo("detected end %.2f mm from the cap center (%.1f %.1f %.1f)", nearest, end.x(), end.y(), end.z());
    QVERIFY(nearest < 1.0);
  }
  QVERIFY((found[0] - this->Y.Endpoints[0]).norm() < 1.0);
  this->Panel->setEndpoints({});
#else
  QVERIFY(!this->Panel->detectEndsButton()->isEnabled());
  QSKIP("the auto-endpoint logic is not in this build");
#endif
}

void qFlowCenterlineWidgetsTest::badInputShowsItsError()
{
  // A missing file: the message names it, the current surface stays.
  const QString missing = OutputDir + QStringLiteral("/no-such-vessel.vtp");
  QVERIFY(!this->Window->openFile(missing));
  QVERIFY(this->Panel->errorText().contains(QStringLiteral("no-such-vessel.vtp")));
  QVERIFY(this->Panel->surface() != nullptr);

  // Endpoints nowhere near the vessel: the run fails with the pipeline's
  // message and the panel is ready again.
  this->Panel->setEndpoints({ Eigen::Vector3d(50, 50, 50), Eigen::Vector3d(60, 50, 50) });
  QSignalSpy finished(this->Panel, &qFlowCenterlinePanelWidget::runFinished);
  QVERIFY(this->Panel->apply());
  QVERIFY(!WaitForRun(this->Panel, finished, 120000));
  qInfo("error shown: %s", qPrintable(this->Panel->errorText()));
  QVERIFY(this->Panel->errorText().contains(QStringLiteral("surface")));
  QVERIFY(!this->Panel->hasResult());
  QVERIFY(!this->Panel->isRunning());
  QVERIFY(this->Panel->applyButton()->isEnabled());
}

void qFlowCenterlineWidgetsTest::cancelDuringSolveLeavesNoResult()
{
  QVERIFY(this->Window->openFile(this->EndpointsPath));
  QCOMPARE(this->Panel->endpoints().size(), size_t(3));
  QSignalSpy finished(this->Panel, &qFlowCenterlinePanelWidget::runFinished);
  QString stage;
  connect(this->Panel->runner(), &qFlowCenterlinePipelineRunner::progressChanged, this,
    [&stage](const QString& s, double, const QString&) { stage = s; });
  QVERIFY(this->Panel->apply());
  QVERIFY(this->Panel->cancelButton()->isEnabled());
  QVERIFY(!this->Panel->applyButton()->isEnabled());
  QTRY_VERIFY_WITH_TIMEOUT(stage == QStringLiteral("Solving flow") || !this->Panel->isRunning(), 300000);
  QVERIFY2(this->Panel->isRunning(), "the run ended before the flow solve");

  // How soon the run stops is a figure for the benchmark, not a test.
  QTest::mouseClick(this->Panel->cancelButton(), Qt::LeftButton);
  QVERIFY(!WaitForRun(this->Panel, finished, 60000));
  qInfo("cancelled during \"%s\"", qPrintable(stage));
  QVERIFY(!this->Panel->hasResult());
  QVERIFY(!this->Panel->isRunning());
  QCOMPARE(this->Panel->branchTable()->rowCount(), 0);
  QVERIFY(this->Panel->applyButton()->isEnabled());
  QVERIFY(!this->Panel->cancelButton()->isEnabled());
  QVERIFY(this->Panel->progressLabel()->text().contains(QStringLiteral("Cancelled")));
  disconnect(this->Panel->runner(), nullptr, this, nullptr);
}

void qFlowCenterlineWidgetsTest::applyProducesTwoPathsAndKeepsTheEventLoopAlive()
{
  QCOMPARE(this->Panel->endpoints().size(), size_t(3));
  QSignalSpy finished(this->Panel, &qFlowCenterlinePanelWidget::runFinished);

  // The GUI thread keeps serving its event loop while the pipeline runs in
  // the worker: work queued after the click is done before the run ends.
  // (How long the GUI thread is ever busy is a benchmark figure, not a test.)
  int progressSignals = 0;
  connect(this->Panel->runner(), &qFlowCenterlinePipelineRunner::progressChanged, this,
    [&progressSignals](const QString&, double, const QString&) { ++progressSignals; });
  bool servedWhileRunning = false;
  QTest::mouseClick(this->Panel->applyButton(), Qt::LeftButton);
  QVERIFY(this->Panel->isRunning());
  QMetaObject::invokeMethod(
    this, [this, &servedWhileRunning]() { servedWhileRunning = this->Panel->isRunning(); }, Qt::QueuedConnection);
  const bool ok = WaitForRun(this->Panel, finished, 600000);
  {
    // The result's render, queued after runFinished.
    QEventLoop settle;
    QTimer::singleShot(300, &settle, &QEventLoop::quit);
    settle.exec();
  }
  QVERIFY2(ok, qPrintable(this->Panel->errorText()));
  QVERIFY(servedWhileRunning);
  QVERIFY(progressSignals > 5);

  QVERIFY(this->Panel->hasResult());
  const fc::CenterlineResult& centerline = this->Panel->result()->Pipeline.Centerline;
  int paths = 0;
  for (const fc::Boundary& boundary : centerline.Boundaries)
  {
    if (boundary.Id != fc::InletId && !centerline.PathToOutlet(boundary.Id).empty())
    {
      ++paths;
    }
  }
  QCOMPARE(paths, 2);
  QCOMPARE(fc::BuildPathsPolyData(centerline)->GetNumberOfCells(), vtkIdType(2));

  QTableWidget* table = this->Panel->branchTable();
  QCOMPARE(table->rowCount(), static_cast<int>(centerline.Branches.size()));
  QVERIFY(table->rowCount() >= 3);
  for (int row = 0; row < table->rowCount(); ++row)
  {
    bool numeric = false;
    const double length = table->item(row, 2)->text().toDouble(&numeric);
    QVERIFY(numeric && length > 1.0);
    const double meanRadius = table->item(row, 4)->text().toDouble(&numeric);
    QVERIFY(numeric && meanRadius > 0.5 && meanRadius < 1.1);
  }
  table->selectRow(1);
  QCOMPARE(this->Scene->highlightedBranch(), table->item(1, 0)->data(Qt::UserRole).toInt());
  QVERIFY(this->Panel->isobarsCheckBox()->isEnabled());

  const QString folder = OutputDir + QStringLiteral("/export");
  QVERIFY2(this->Panel->exportAll(folder), qPrintable(this->Panel->errorText()));
  for (const char* name : { "centerline.vtp", "paths.vtp", "measurements.csv", "endpoints.mrk.json" })
  {
    QVERIFY2(QFileInfo(folder + QLatin1Char('/') + QLatin1String(name)).size() > 0, name);
  }
  QVERIFY(this->Panel->exportCenterline(OutputDir + QStringLiteral("/single-centerline.vtp")));
  QVERIFY(this->Panel->exportMeasurements(OutputDir + QStringLiteral("/single-measurements.csv")));
  QVERIFY(QFileInfo(OutputDir + QStringLiteral("/single-measurements.csv")).size() > 0);
  this->Scene->saveScreenshot(OutputDir + QStringLiteral("/panel-view.png"));
}

void qFlowCenterlineWidgetsTest::screenshotCommandShowsTheCenterline()
{
  const QString png = OutputDir + QStringLiteral("/viewer-screenshot.png");
  QFile::remove(png);
  QProcess viewer;
  viewer.setProcessChannelMode(QProcess::ForwardedChannels);
  viewer.start(QStringLiteral(FLOWCENTERLINE_VIEWER_EXECUTABLE),
    { QStringLiteral("--screenshot"), png, this->SurfacePath, QStringLiteral("--endpoints"), this->EndpointsPath,
      QStringLiteral("--cells-across"), QStringLiteral("6") });
  QVERIFY(viewer.waitForStarted());
  QVERIFY(viewer.waitForFinished(600000));
  QCOMPARE(viewer.exitStatus(), QProcess::NormalExit);
  QCOMPARE(viewer.exitCode(), 0);
  QVERIFY(QFileInfo(png).size() > 0);

  const QImage image(png);
  QVERIFY(!image.isNull());
  // The 3D view is the left part of the window. Centerline pixels: saturated
  // colours of the blue-to-red radius scale (hue 0..240 degrees); the surface
  // is grey, the background dark, the endpoints pink and purple (hue > 260).
  int centerlinePixels = 0;
  const int viewWidth = image.width() * 45 / 100;
  for (int y = 0; y < image.height(); ++y)
  {
    for (int x = 0; x < viewWidth; ++x)
    {
      const QColor c = image.pixelColor(x, y);
      const int hue = c.hsvHue();
      if (hue >= 0 && hue <= 240 && c.hsvSaturationF() > 0.5 && c.valueF() > 0.3)
      {
        ++centerlinePixels;
      }
    }
  }
  qInfo("screenshot %dx%d, %d centerline-coloured pixels in the view", image.width(), image.height(),
    centerlinePixels);
  QVERIFY(centerlinePixels > 200);
}

int main(int argc, char* argv[])
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  qFlowCenterlineWidgetsTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "qFlowCenterlineWidgetsTest.moc"
