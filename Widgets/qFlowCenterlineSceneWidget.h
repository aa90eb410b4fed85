#pragma once
#include "qFlowCenterlineWidgetsExport.h"
// The 3D view: the vessel surface, the endpoints the user places on it, and
// the result (centerline tubes coloured by radius or pressure, isobaric
// surfaces, one highlighted branch).
//
// Mouse: a left click on the surface (press and release without moving)
// places an endpoint there; pressing on an endpoint and dragging slides it
// over the surface; any other drag turns the camera as usual.
#include "CenterlineResult.h"

#include <QWidget>

#include <Eigen/Core>
#include <vtkSmartPointer.h>

#include <vector>

class QTimer;
class QVTKOpenGLNativeWidget;
class vtkActor;
class vtkCellPicker;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;

class FC_WIDGETS_EXPORT qFlowCenterlineSceneWidget : public QWidget {
  Q_OBJECT
public:
  enum class ColorBy { Radius, Pressure };

  explicit qFlowCenterlineSceneWidget(QWidget* parent = nullptr);
  ~qFlowCenterlineSceneWidget() override;

  // Shows the surface and points the camera across it (along the axis of
  // least extent, largest extent up). Null clears the scene.
  void setSurface(vtkPolyData* surface);
  vtkPolyData* surface() const;
  void setSurfaceOpacity(double opacity);

  // Inlet first (drawn pink), then outlets (purple); selected one larger.
  void setEndpoints(const std::vector<Eigen::Vector3d>& endpoints);
  void setSelectedEndpoint(int index);

  // Copies what it draws; null clears the result.
  void setCenterline(const fc::CenterlineResult* centerline);
  void setColorBy(ColorBy colorBy);
  void setIsobars(vtkPolyData* isobars);
  void setIsobarsVisible(bool visible);
  void setHighlightedBranch(int branchId); // -1: none
  void clearResult();

  // Surface point under a display position (VTK display coordinates: pixels,
  // origin bottom left). False when the position misses the surface.
  bool pickSurface(double displayX, double displayY, Eigen::Vector3d& point) const;
  // World point -> VTK display coordinates (for tests and overlays).
  Eigen::Vector2d worldToDisplay(const Eigen::Vector3d& point) const;
  // Display coordinates -> the widget's Qt coordinates (logical pixels, origin top left).
  QPoint displayToWidget(const Eigen::Vector2d& display) const;
  // Index of the endpoint drawn within `pixels` of a display position, or -1.
  int endpointNear(double displayX, double displayY, double pixels = 8) const;

  // Schedules one render for the next pass of the event loop: the many
  // changes of one step (showing a result sets tubes, isobars, opacity...)
  // cost a single render, and never inside a progress or result slot.
  void render();
  // Renders at once (before grabbing the window, for example).
  void renderNow();
  // Writes what the view shows to a PNG (vtkWindowToImageFilter). Throws
  // fc::InputError naming the file when it cannot be written.
  void saveScreenshot(const QString& path);

  QVTKOpenGLNativeWidget* vtkWidget() const { return this->View; }
  vtkRenderer* renderer() const;
  vtkRenderWindow* renderWindow() const;
  int highlightedBranch() const { return this->HighlightedBranch; }

signals:
  void endpointPlaced(double x, double y, double z);
  void endpointMoved(int index, double x, double y, double z);
  void endpointPicked(int index); // pressed on an existing endpoint

private:
  // Mouse events from the interactor style; true when an endpoint took it.
  bool handleMouseEvent(unsigned long eventId, int x, int y);
  void prepareResultShaders();
  void updateEndpointActors();
  void updateCenterlineActor();
  void updateHighlightActor();
  double sceneScale() const;

  QVTKOpenGLNativeWidget* View = nullptr;
  QTimer* RenderTimer = nullptr;
  struct Internals;
  Internals* Internal = nullptr;
  std::vector<Eigen::Vector3d> Endpoints;
  int SelectedEndpoint = -1;
  int HighlightedBranch = -1;
  ColorBy Coloring = ColorBy::Radius;
};
