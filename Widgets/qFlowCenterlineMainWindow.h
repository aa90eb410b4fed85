#pragma once
#include "qFlowCenterlineWidgetsExport.h"
// The standalone viewer's window: the 3D view beside the panel, a File menu,
// and drag and drop of surfaces (.stl .vtp .obj .ply) and point lists (.mrk.json).
#include <QElapsedTimer>
#include <QMainWindow>

class QTimer;
class qFlowCenterlinePanelWidget;
class qFlowCenterlineSceneWidget;

class FC_WIDGETS_EXPORT qFlowCenterlineMainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit qFlowCenterlineMainWindow(QWidget* parent = nullptr);

  qFlowCenterlinePanelWidget* panel() const { return this->Panel; }
  qFlowCenterlineSceneWidget* scene() const { return this->Scene; }

  // A surface, or a point list (.mrk.json / .json) for the current surface.
  bool openFile(const QString& path);
  // The whole window (view and panel) as a PNG. Throws fc::InputError on failure.
  void saveWindowScreenshot(const QString& path);

  // Shortest time between two repaints of the window (see event()).
  static constexpr int MinRepaintIntervalMs = 40;

protected:
  bool event(QEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

private:
  qFlowCenterlinePanelWidget* Panel = nullptr;
  qFlowCenterlineSceneWidget* Scene = nullptr;
  QElapsedTimer SinceRepaint; // since the end of the last repaint
  QTimer* RepaintTimer = nullptr;
};
