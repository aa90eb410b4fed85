#include "qFlowCenterlineMainWindow.h"

#include "qFlowCenterlinePanelWidget.h"
#include "qFlowCenterlineSceneWidget.h"

#include "AtomicFile.h"
#include "Errors.h"

#include <QAction>
#include <QCoreApplication>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QImage>
#include <QMenuBar>
#include <QMimeData>
#include <QPixmap>
#include <QScrollArea>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>

namespace {

bool IsPointList(const QString& path)
{
  return path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive);
}

} // namespace

qFlowCenterlineMainWindow::qFlowCenterlineMainWindow(QWidget* parent)
  : QMainWindow(parent)
{
  this->setWindowTitle(tr("Flow Centerline"));
  this->RepaintTimer = new QTimer(this);
  this->RepaintTimer->setSingleShot(true);
  connect(this->RepaintTimer, &QTimer::timeout, this, [this]() {
    QCoreApplication::postEvent(this, new QEvent(QEvent::UpdateRequest), Qt::LowEventPriority);
  });
  this->setAcceptDrops(true);

  auto* splitter = new QSplitter(Qt::Horizontal);
  this->Scene = new qFlowCenterlineSceneWidget;
  this->Panel = new qFlowCenterlinePanelWidget;
  this->Panel->setSceneWidget(this->Scene);
  auto* scroll = new QScrollArea;
  scroll->setWidget(this->Panel);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(380);
  splitter->addWidget(this->Scene);
  splitter->addWidget(scroll);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 0);
  splitter->setCollapsible(0, false);
  this->setCentralWidget(splitter);
  this->resize(1280, 800);
  splitter->setSizes({ 760, 520 });

  QMenu* file = this->menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open surface..."), this, [this]() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open vessel surface"), QString(),
      tr("Surfaces (*.vtp *.stl *.obj *.ply);;All files (*)"));
    if (!path.isEmpty())
      this->openFile(path);
  });
  open->setShortcut(QKeySequence::Open);
  file->addAction(tr("&Load endpoints..."), this, [this]() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load endpoints"), QString(),
      tr("Slicer point list (*.mrk.json *.json)"));
    if (!path.isEmpty())
      this->Panel->loadEndpoints(path);
  });
  file->addAction(tr("&Save endpoints..."), this, [this]() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save endpoints"), QStringLiteral("endpoints.mrk.json"),
      tr("Slicer point list (*.mrk.json)"));
    if (!path.isEmpty())
      this->Panel->saveEndpoints(path);
  });
  file->addAction(tr("&Export results..."), this, [this]() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Export all outputs to"));
    if (!folder.isEmpty())
      this->Panel->exportAll(folder);
  });
  file->addAction(tr("Save s&creenshot..."), this, [this]() {
    const QString path =
      QFileDialog::getSaveFileName(this, tr("Save screenshot"), QStringLiteral("screenshot.png"), tr("PNG (*.png)"));
    if (path.isEmpty())
      return;
    try
    {
      this->saveWindowScreenshot(path);
    }
    catch (const std::exception& e)
    {
      this->Panel->showError(QString::fromUtf8(e.what()));
    }
  });
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  connect(this->Panel, &qFlowCenterlinePanelWidget::errorShown, this,
    [this](const QString& message) { this->statusBar()->showMessage(message, 10000); });
}

bool qFlowCenterlineMainWindow::openFile(const QString& path)
{
  const bool ok = IsPointList(path) ? this->Panel->loadEndpoints(path) : this->Panel->loadSurface(path);
  if (ok)
  {
    this->statusBar()->showMessage(tr("Opened %1").arg(path), 5000);
  }
  return ok;
}

void qFlowCenterlineMainWindow::saveWindowScreenshot(const QString& path)
{
  this->Scene->renderNow();
  const QImage image = this->grab().toImage();
  fc::AtomicFile output(path.toStdString());
  if (image.isNull() || !image.save(QString::fromStdString(output.TemporaryPath()), "PNG"))
  {
    throw fc::InputError("cannot write the screenshot " + path.toStdString() +
      ": check the folder exists and is writable");
  }
  output.Commit();
}

bool qFlowCenterlineMainWindow::event(QEvent* event)
{
  if (event->type() != QEvent::UpdateRequest)
  {
    return QMainWindow::event(event);
  }
  // With the 3D view inside, every repaint composes the whole window through
  // OpenGL: 20-90 ms with a software OpenGL on a loaded machine. Some widgets
  // repaint at once (a progress bar whose value moves, a pressed button), so
  // one progress update could chain two or three of them and hold the event
  // loop for 100 ms or more. Repaints closer than MinRepaintIntervalMs are
  // folded into one a little later; the dirty regions wait for it.
  const qint64 since = this->SinceRepaint.isValid() ? this->SinceRepaint.elapsed() : MinRepaintIntervalMs;
  if (since < MinRepaintIntervalMs)
  {
    if (!this->RepaintTimer->isActive())
    {
      this->RepaintTimer->start(static_cast<int>(MinRepaintIntervalMs - since));
    }
    return true;
  }
  this->RepaintTimer->stop();
  const bool handled = QMainWindow::event(event);
  this->SinceRepaint.start();
  return handled;
}

void qFlowCenterlineMainWindow::dragEnterEvent(QDragEnterEvent* event)
{
  if (event->mimeData()->hasUrls())
  {
    event->acceptProposedAction();
  }
}

void qFlowCenterlineMainWindow::dropEvent(QDropEvent* event)
{
  // Surfaces first, so a surface and its point list dropped together both load.
  QStringList surfaces, pointLists;
  for (const QUrl& url : event->mimeData()->urls())
  {
    if (url.isLocalFile())
    {
      (IsPointList(url.toLocalFile()) ? pointLists : surfaces).append(url.toLocalFile());
    }
  }
  for (const QString& path : surfaces + pointLists)
  {
    this->openFile(path);
  }
  event->acceptProposedAction();
}

void qFlowCenterlineMainWindow::closeEvent(QCloseEvent* event)
{
  this->Panel->cancel();
  QMainWindow::closeEvent(event);
}
