// FlowCenterlineViewer: the panel in a window of its own.
//
//   FlowCenterlineViewer [SURFACE] [--endpoints FILE.mrk.json]
//   FlowCenterlineViewer --screenshot OUT.png SURFACE --endpoints FILE.mrk.json [--cells-across N]
//
// With --screenshot the viewer runs the pipeline, writes the window to a PNG
// and exits: 0 on success, 1 when the run or the file failed (message on stderr).
#include "qFlowCenterlineMainWindow.h"
#include "qFlowCenterlinePanelWidget.h"
#include "qFlowCenterlineParametersWidget.h"
#include "qFlowCenterlineSceneWidget.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace {

void PrintUsage()
{
  std::fprintf(stderr,
    "usage: FlowCenterlineViewer [SURFACE] [--endpoints FILE.mrk.json] [--cells-across N]\n"
    "       FlowCenterlineViewer --screenshot OUT.png SURFACE --endpoints FILE.mrk.json [--cells-across N]\n"
    "SURFACE: STL, VTP, OBJ or PLY. --screenshot runs the pipeline, writes the window to OUT.png and exits.\n");
}

} // namespace

int main(int argc, char* argv[])
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  QApplication::setApplicationName(QStringLiteral("FlowCenterlineViewer"));

  QString input, endpoints, screenshot;
  double cellsAcross = 0;
  const QStringList arguments = QApplication::arguments();
  for (int i = 1; i < arguments.size(); ++i)
  {
    const QString& a = arguments[i];
    auto value = [&](QString& target) {
      if (i + 1 >= arguments.size())
      {
        std::fprintf(stderr, "FlowCenterlineViewer: %s needs a value\n", qPrintable(a));
        return false;
      }
      target = arguments[++i];
      return true;
    };
    if (a == QLatin1String("--help") || a == QLatin1String("-h"))
    {
      PrintUsage();
      return 0;
    }
    else if (a == QLatin1String("--endpoints"))
    {
      if (!value(endpoints))
        return 2;
    }
    else if (a == QLatin1String("--screenshot"))
    {
      if (!value(screenshot))
        return 2;
    }
    else if (a == QLatin1String("--cells-across"))
    {
      QString text;
      bool ok = false;
      if (!value(text) || (cellsAcross = text.toDouble(&ok), !ok) || cellsAcross < 2)
      {
        std::fprintf(stderr, "FlowCenterlineViewer: --cells-across needs a number >= 2\n");
        return 2;
      }
    }
    else if (a.startsWith(QLatin1String("--")))
    {
      std::fprintf(stderr, "FlowCenterlineViewer: unknown option %s\n", qPrintable(a));
      PrintUsage();
      return 2;
    }
    else if (input.isEmpty())
    {
      input = a;
    }
    else
    {
      std::fprintf(stderr, "FlowCenterlineViewer: more than one input (%s)\n", qPrintable(a));
      return 2;
    }
  }

  qFlowCenterlineMainWindow window;
  qFlowCenterlinePanelWidget* panel = window.panel();
  if (cellsAcross > 0)
  {
    panel->parametersWidget()->cellsAcrossSpinBox()->setValue(cellsAcross);
  }
  window.show();
  QApplication::processEvents();

  const bool batch = !screenshot.isEmpty();
  bool ok = true;
  if (!input.isEmpty())
  {
    ok = window.openFile(input);
  }
  if (ok && !endpoints.isEmpty())
  {
    ok = panel->loadEndpoints(endpoints);
  }
  if (!batch)
  {
    return application.exec();
  }

  if (input.isEmpty())
  {
    std::fprintf(stderr, "FlowCenterlineViewer: --screenshot needs an input surface\n");
    return 2;
  }
  if (ok)
  {
    QEventLoop loop;
    bool succeeded = false;
    QObject::connect(panel, &qFlowCenterlinePanelWidget::runFinished, &loop, [&](bool runOk) {
      succeeded = runOk;
      loop.quit();
    });
    ok = panel->apply();
    if (ok)
    {
      loop.exec();
      ok = succeeded;
    }
  }
  if (!ok)
  {
    std::fprintf(stderr, "FlowCenterlineViewer: %s\n", qPrintable(panel->errorText()));
    return 1;
  }
  // Let the layout settle and the view draw before grabbing.
  QEventLoop settle;
  QTimer::singleShot(200, &settle, &QEventLoop::quit);
  settle.exec();
  try
  {
    window.saveWindowScreenshot(screenshot);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "FlowCenterlineViewer: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "FlowCenterlineViewer: wrote %s\n", qPrintable(screenshot));
  return 0;
}
