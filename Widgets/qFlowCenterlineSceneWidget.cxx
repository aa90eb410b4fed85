#include "qFlowCenterlineSceneWidget.h"

#include "AtomicFile.h"
#include "CenterlinePolyData.h"
#include "Errors.h"

#include <QTimer>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLookupTable.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkCellArray.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>
#include <vtkWindowToImageFilter.h>

#include <vtkObjectFactory.h>

#include <algorithm>
#include <functional>
#include <cmath>

struct qFlowCenterlineSceneWidget::Internals {
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> Window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> Renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkActor> SurfaceActor = vtkSmartPointer<vtkActor>::New();
  vtkSmartPointer<vtkCellPicker> Picker = vtkSmartPointer<vtkCellPicker>::New();
  std::vector<vtkSmartPointer<vtkActor>> EndpointActors;

  fc::CenterlineResult Centerline;
  bool HasCenterline = false;
  vtkSmartPointer<vtkActor> CenterlineActor;
  vtkSmartPointer<vtkActor> HighlightActor;
  vtkSmartPointer<vtkActor> IsobarActor;
  bool IsobarsVisible = false;
  double TubeRadius = 0.1;
  bool ResultShadersReady = false;

  vtkSmartPointer<vtkInteractorStyle> Style;
  int DraggedEndpoint = -1;
  bool ClickPending = false;
  int PressPosition[2] = { 0, 0 };
};

namespace {

// The camera style with endpoint placing and dragging in front of it. The
// style itself must do this: while the camera style holds the mouse focus
// (between press and release) observers of the interactor get no events.
class EndpointInteractorStyle : public vtkInteractorStyleTrackballCamera {
public:
  static EndpointInteractorStyle* New();
  vtkTypeMacro(EndpointInteractorStyle, vtkInteractorStyleTrackballCamera);

  // Returns true when it takes the event (the camera then does nothing).
  std::function<bool(unsigned long eventId, int x, int y)> Handler;

  void OnLeftButtonDown() override
  {
    if (!this->Forward(vtkCommand::LeftButtonPressEvent))
    {
      this->Superclass::OnLeftButtonDown();
    }
  }
  void OnMouseMove() override
  {
    if (!this->Forward(vtkCommand::MouseMoveEvent))
    {
      this->Superclass::OnMouseMove();
    }
  }
  void OnLeftButtonUp() override
  {
    const bool taken = this->Forward(vtkCommand::LeftButtonReleaseEvent);
    if (!taken)
    {
      this->Superclass::OnLeftButtonUp();
    }
  }

private:
  bool Forward(unsigned long eventId)
  {
    if (!this->Handler || !this->Interactor)
    {
      return false;
    }
    const int* position = this->Interactor->GetEventPosition();
    return this->Handler(eventId, position[0], position[1]);
  }
};
vtkStandardNewMacro(EndpointInteractorStyle);

// Finite range of a point array (NaN marks points without a value).
bool FiniteRange(vtkDataArray* array, double range[2])
{
  range[0] = VTK_DOUBLE_MAX;
  range[1] = VTK_DOUBLE_MIN;
  if (!array)
  {
    return false;
  }
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    const double v = array->GetComponent(i, 0);
    if (std::isfinite(v))
    {
      range[0] = std::min(range[0], v);
      range[1] = std::max(range[1], v);
    }
  }
  if (range[0] > range[1])
  {
    return false;
  }
  if (range[1] - range[0] < 1e-12)
  {
    range[1] = range[0] + 1e-12;
  }
  return true;
}

// Tubes around the lines coloured by the point array "Pressure" or "Radius"
// ("EquivalentRadius" when there is no "Radius").
vtkSmartPointer<vtkActor> ColoredTubeActor(vtkPolyData* lines, double radius, bool byPressure);
// Half-transparent surfaces coloured by the cell array "Pressure".
vtkSmartPointer<vtkActor> IsobarActor(vtkPolyData* isobars);

// Blue (low) to red (high), saturated: easy to tell from the grey surface.
vtkSmartPointer<vtkLookupTable> RainbowTable(const double range[2])
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetHueRange(0.667, 0.0);
  table->SetSaturationRange(1, 1);
  table->SetValueRange(1, 1);
  table->SetNanColor(0.6, 0.6, 0.6, 1);
  table->SetTableRange(range[0], range[1]);
  table->Build();
  return table;
}

vtkSmartPointer<vtkActor> ColoredTubeActor(vtkPolyData* lines, double radius, bool byPressure)
{
  auto tubes = vtkSmartPointer<vtkTubeFilter>::New();
  tubes->SetInputData(lines);
  tubes->SetRadius(radius);
  tubes->SetNumberOfSides(16);
  tubes->CappingOn();

  const char* arrayName = byPressure ? "Pressure" : "Radius";
  vtkDataArray* array = lines->GetPointData()->GetArray(arrayName);
  if (!array && !byPressure)
  {
    arrayName = "EquivalentRadius";
    array = lines->GetPointData()->GetArray(arrayName);
  }
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(tubes->GetOutputPort());
  double range[2];
  if (array && FiniteRange(array, range))
  {
    mapper->SetLookupTable(RainbowTable(range));
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(arrayName);
    mapper->SetScalarRange(range);
    mapper->UseLookupTableScalarRangeOn();
    mapper->ScalarVisibilityOn();
  }
  else
  {
    mapper->ScalarVisibilityOff();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 0.8, 0.0);
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkActor> IsobarActor(vtkPolyData* isobars)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(isobars);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(copy);
  double range[2];
  if (FiniteRange(copy->GetCellData()->GetArray("Pressure"), range))
  {
    mapper->SetLookupTable(RainbowTable(range));
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray("Pressure");
    mapper->SetScalarRange(range);
    mapper->UseLookupTableScalarRangeOn();
    mapper->ScalarVisibilityOn();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetOpacity(0.5);
  actor->GetProperty()->BackfaceCullingOff();
  actor->PickableOff();
  return actor;
}

} // namespace

qFlowCenterlineSceneWidget::qFlowCenterlineSceneWidget(QWidget* parent)
  : QWidget(parent)
  , Internal(new Internals)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  this->View = new QVTKOpenGLNativeWidget(this);
  layout->addWidget(this->View);
  this->setMinimumSize(320, 240);
  this->RenderTimer = new QTimer(this);
  this->RenderTimer->setSingleShot(true);
  this->RenderTimer->setInterval(0);
  connect(this->RenderTimer, &QTimer::timeout, this, &qFlowCenterlineSceneWidget::renderNow);

  Internals& d = *this->Internal;
  this->View->setRenderWindow(d.Window);
  d.Window->AddRenderer(d.Renderer);
  d.Window->SetAlphaBitPlanes(1);
  d.Window->SetMultiSamples(0);
  d.Renderer->SetBackground(0.10, 0.10, 0.12);
  // Plain alpha blending, no depth peeling: with a software OpenGL, 8 peels
  // made every frame with the see-through surface cost ~100 ms (20-30 ms
  // now), and one see-through surface over opaque tubes needs no sorting.
  d.Renderer->SetUseDepthPeeling(0);

  vtkRenderWindowInteractor* interactor = d.Window->GetInteractor();
  auto style = vtkSmartPointer<EndpointInteractorStyle>::New();
  style->Handler = [this](unsigned long eventId, int x, int y) { return this->handleMouseEvent(eventId, x, y); };
  interactor->SetInteractorStyle(style);
  d.Style = style;

  d.SurfaceActor->GetProperty()->SetColor(0.85, 0.82, 0.78);
  d.SurfaceActor->GetProperty()->SetOpacity(1.0);
  d.SurfaceActor->SetVisibility(false);
  d.Renderer->AddActor(d.SurfaceActor);

  d.Picker->SetTolerance(0.0005);
  d.Picker->PickFromListOn();
  d.Picker->AddPickList(d.SurfaceActor);
}

qFlowCenterlineSceneWidget::~qFlowCenterlineSceneWidget()
{
  static_cast<EndpointInteractorStyle*>(this->Internal->Style.Get())->Handler = nullptr;
  delete this->Internal;
}

vtkRenderer* qFlowCenterlineSceneWidget::renderer() const
{
  return this->Internal->Renderer;
}

vtkRenderWindow* qFlowCenterlineSceneWidget::renderWindow() const
{
  return this->Internal->Window;
}

vtkPolyData* qFlowCenterlineSceneWidget::surface() const
{
  return this->Internal->Surface;
}

double qFlowCenterlineSceneWidget::sceneScale() const
{
  const Internals& d = *this->Internal;
  if (!d.Surface || d.Surface->GetNumberOfPoints() == 0)
  {
    return 1.0;
  }
  return std::max(d.Surface->GetLength(), 1e-6);
}

void qFlowCenterlineSceneWidget::setSurface(vtkPolyData* surface)
{
  Internals& d = *this->Internal;
  this->clearResult();
  this->Endpoints.clear();
  this->SelectedEndpoint = -1;
  this->updateEndpointActors();
  if (!surface)
  {
    d.Surface = nullptr;
    d.SurfaceActor->SetVisibility(false);
    this->render();
    return;
  }
  d.Surface = vtkSmartPointer<vtkPolyData>::New();
  d.Surface->ShallowCopy(surface);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(d.Surface);
  mapper->ScalarVisibilityOff();
  d.SurfaceActor->SetMapper(mapper);
  d.SurfaceActor->SetVisibility(true);

  // Look across the vessel: along the axis of least extent of its bounding
  // box, from the negative side, with the axis of largest extent up (a Y in
  // the xz-plane is seen from -y with z up: the anterior view of LPS data).
  double bounds[6];
  d.Surface->GetBounds(bounds);
  const double center[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  int smallest = 0, largest = 0;
  for (int axis = 1; axis < 3; ++axis)
  {
    const double extent = bounds[2 * axis + 1] - bounds[2 * axis];
    if (extent < bounds[2 * smallest + 1] - bounds[2 * smallest])
      smallest = axis;
    if (extent > bounds[2 * largest + 1] - bounds[2 * largest])
      largest = axis;
  }
  if (smallest == largest)
  {
    smallest = 1;
    largest = 2;
  }
  double position[3] = { center[0], center[1], center[2] };
  position[smallest] -= 3 * this->sceneScale();
  double up[3] = { 0, 0, 0 };
  up[largest] = 1;
  vtkCamera* camera = d.Renderer->GetActiveCamera();
  camera->SetFocalPoint(center);
  camera->SetPosition(position);
  camera->SetViewUp(up);
  d.Renderer->ResetCamera();
  this->render();
}

void qFlowCenterlineSceneWidget::setSurfaceOpacity(double opacity)
{
  this->Internal->SurfaceActor->GetProperty()->SetOpacity(opacity);
  this->render();
}

void qFlowCenterlineSceneWidget::setEndpoints(const std::vector<Eigen::Vector3d>& endpoints)
{
  this->Endpoints = endpoints;
  if (this->SelectedEndpoint >= static_cast<int>(endpoints.size()))
  {
    this->SelectedEndpoint = -1;
  }
  this->updateEndpointActors();
  this->render();
}

void qFlowCenterlineSceneWidget::setSelectedEndpoint(int index)
{
  this->SelectedEndpoint = index;
  this->updateEndpointActors();
  this->render();
}

void qFlowCenterlineSceneWidget::updateEndpointActors()
{
  Internals& d = *this->Internal;
  for (auto& actor : d.EndpointActors)
  {
    d.Renderer->RemoveActor(actor);
  }
  d.EndpointActors.clear();
  const double radius = 0.012 * this->sceneScale();
  for (size_t i = 0; i < this->Endpoints.size(); ++i)
  {
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetCenter(this->Endpoints[i].data());
    sphere->SetRadius(static_cast<int>(i) == this->SelectedEndpoint ? 1.5 * radius : radius);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(12);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    // Hues outside the blue-to-red range of the centerline colours.
    if (i == 0)
    {
      actor->GetProperty()->SetColor(1.0, 0.3, 0.7); // inlet: pink
    }
    else
    {
      actor->GetProperty()->SetColor(0.6, 0.25, 1.0); // outlets: purple
    }
    actor->PickableOff();
    d.Renderer->AddActor(actor);
    d.EndpointActors.push_back(actor);
  }
}

void qFlowCenterlineSceneWidget::setCenterline(const fc::CenterlineResult* centerline)
{
  Internals& d = *this->Internal;
  d.HasCenterline = centerline != nullptr;
  d.Centerline = centerline ? *centerline : fc::CenterlineResult();
  this->HighlightedBranch = -1;
  this->updateCenterlineActor();
  this->updateHighlightActor();
  this->render();
}

void qFlowCenterlineSceneWidget::setColorBy(ColorBy colorBy)
{
  this->Coloring = colorBy;
  this->updateCenterlineActor();
  this->render();
}

void qFlowCenterlineSceneWidget::updateCenterlineActor()
{
  Internals& d = *this->Internal;
  if (d.CenterlineActor)
  {
    d.Renderer->RemoveActor(d.CenterlineActor);
    d.CenterlineActor = nullptr;
  }
  if (!d.HasCenterline || d.Centerline.Branches.empty())
  {
    return;
  }
  vtkSmartPointer<vtkPolyData> lines = fc::BuildCenterlinePolyData(d.Centerline);

  // Thin tubes inside the lumen: a fifth of the median radius.
  std::vector<double> radii;
  for (const fc::CenterlineBranch& branch : d.Centerline.Branches)
  {
    for (double r : (branch.Radius.empty() ? branch.EquivalentRadius : branch.Radius))
    {
      if (std::isfinite(r) && r > 0)
      {
        radii.push_back(r);
      }
    }
  }
  d.TubeRadius = 0.004 * this->sceneScale();
  if (!radii.empty())
  {
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    d.TubeRadius = 0.2 * radii[radii.size() / 2];
  }
  d.CenterlineActor = ColoredTubeActor(lines, d.TubeRadius, this->Coloring == ColorBy::Pressure);
  d.Renderer->AddActor(d.CenterlineActor);
}

void qFlowCenterlineSceneWidget::setHighlightedBranch(int branchId)
{
  this->HighlightedBranch = branchId;
  this->updateHighlightActor();
  this->render();
}

void qFlowCenterlineSceneWidget::updateHighlightActor()
{
  Internals& d = *this->Internal;
  if (d.HighlightActor)
  {
    d.Renderer->RemoveActor(d.HighlightActor);
    d.HighlightActor = nullptr;
  }
  const int id = this->HighlightedBranch;
  if (!d.HasCenterline || id < 0 || id >= static_cast<int>(d.Centerline.Branches.size()))
  {
    return;
  }
  const std::vector<Eigen::Vector3d>& points = d.Centerline.Branches[id].Points;
  if (points.size() < 2)
  {
    return;
  }
  auto polyPoints = vtkSmartPointer<vtkPoints>::New();
  auto line = vtkSmartPointer<vtkCellArray>::New();
  line->InsertNextCell(static_cast<vtkIdType>(points.size()));
  for (const Eigen::Vector3d& p : points)
  {
    line->InsertCellPoint(polyPoints->InsertNextPoint(p.data()));
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(polyPoints);
  polyData->SetLines(line);
  auto tubes = vtkSmartPointer<vtkTubeFilter>::New();
  tubes->SetInputData(polyData);
  tubes->SetRadius(2.0 * d.TubeRadius);
  tubes->SetNumberOfSides(16);
  tubes->CappingOn();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(tubes->GetOutputPort());
  mapper->ScalarVisibilityOff();
  d.HighlightActor = vtkSmartPointer<vtkActor>::New();
  d.HighlightActor->SetMapper(mapper);
  d.HighlightActor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  d.HighlightActor->GetProperty()->SetOpacity(0.6);
  d.HighlightActor->PickableOff();
  d.Renderer->AddActor(d.HighlightActor);
}

void qFlowCenterlineSceneWidget::setIsobars(vtkPolyData* isobars)
{
  Internals& d = *this->Internal;
  if (d.IsobarActor)
  {
    d.Renderer->RemoveActor(d.IsobarActor);
    d.IsobarActor = nullptr;
  }
  if (isobars && isobars->GetNumberOfCells() > 0)
  {
    d.IsobarActor = IsobarActor(isobars);
    d.IsobarActor->SetVisibility(d.IsobarsVisible);
    d.Renderer->AddActor(d.IsobarActor);
  }
  this->render();
}

void qFlowCenterlineSceneWidget::setIsobarsVisible(bool visible)
{
  Internals& d = *this->Internal;
  d.IsobarsVisible = visible;
  if (d.IsobarActor)
  {
    d.IsobarActor->SetVisibility(visible);
  }
  this->render();
}

void qFlowCenterlineSceneWidget::clearResult()
{
  Internals& d = *this->Internal;
  if (!d.HasCenterline && !d.CenterlineActor && !d.HighlightActor && !d.IsobarActor)
  {
    return; // nothing shown: no frame to draw (Apply calls this every time)
  }
  d.HasCenterline = false;
  d.Centerline = fc::CenterlineResult();
  this->HighlightedBranch = -1;
  this->updateCenterlineActor();
  this->updateHighlightActor();
  this->setIsobars(nullptr);
}

bool qFlowCenterlineSceneWidget::pickSurface(double displayX, double displayY, Eigen::Vector3d& point) const
{
  const Internals& d = *this->Internal;
  if (!d.Surface || !d.SurfaceActor->GetVisibility())
  {
    return false;
  }
  if (!d.Picker->Pick(displayX, displayY, 0, d.Renderer) || d.Picker->GetCellId() < 0)
  {
    return false;
  }
  double p[3];
  d.Picker->GetPickPosition(p);
  point = Eigen::Vector3d(p[0], p[1], p[2]);
  return true;
}

Eigen::Vector2d qFlowCenterlineSceneWidget::worldToDisplay(const Eigen::Vector3d& point) const
{
  vtkRenderer* renderer = this->Internal->Renderer;
  renderer->SetWorldPoint(point.x(), point.y(), point.z(), 1.0);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  return Eigen::Vector2d(display[0], display[1]);
}

QPoint qFlowCenterlineSceneWidget::displayToWidget(const Eigen::Vector2d& display) const
{
  // QVTKOpenGLNativeWidget works in device pixels with y up.
  const double ratio = this->View->devicePixelRatioF();
  const int heightPixels = this->Internal->Window->GetSize()[1];
  return QPoint(static_cast<int>(std::lround(display.x() / ratio)),
    static_cast<int>(std::lround((heightPixels - 1 - display.y()) / ratio)));
}

int qFlowCenterlineSceneWidget::endpointNear(double displayX, double displayY, double pixels) const
{
  int best = -1;
  double bestDistance = pixels;
  for (size_t i = 0; i < this->Endpoints.size(); ++i)
  {
    const Eigen::Vector2d p = this->worldToDisplay(this->Endpoints[i]);
    const double distance = std::hypot(p.x() - displayX, p.y() - displayY);
    if (distance <= bestDistance)
    {
      best = static_cast<int>(i);
      bestDistance = distance;
    }
  }
  return best;
}

bool qFlowCenterlineSceneWidget::handleMouseEvent(unsigned long eventId, int x, int y)
{
  Internals& d = *this->Internal;
  switch (eventId)
  {
    case vtkCommand::LeftButtonPressEvent:
    {
      d.ClickPending = false;
      const int index = this->endpointNear(x, y);
      if (index >= 0)
      {
        d.DraggedEndpoint = index; // the camera stays put while a point is dragged
        emit this->endpointPicked(index);
        return true;
      }
      d.ClickPending = d.Surface != nullptr;
      d.PressPosition[0] = x;
      d.PressPosition[1] = y;
      return false;
    }
    case vtkCommand::MouseMoveEvent:
    {
      if (d.DraggedEndpoint >= 0)
      {
        Eigen::Vector3d p;
        if (this->pickSurface(x, y, p))
        {
          emit this->endpointMoved(d.DraggedEndpoint, p.x(), p.y(), p.z());
        }
        return true;
      }
      if (d.ClickPending && std::abs(x - d.PressPosition[0]) + std::abs(y - d.PressPosition[1]) > 3)
      {
        d.ClickPending = false; // a drag: the camera turns, no point is placed
      }
      return false;
    }
    case vtkCommand::LeftButtonReleaseEvent:
    {
      if (d.DraggedEndpoint >= 0)
      {
        d.DraggedEndpoint = -1;
        return true;
      }
      if (d.ClickPending)
      {
        d.ClickPending = false;
        Eigen::Vector3d p;
        if (this->pickSurface(x, y, p))
        {
          emit this->endpointPlaced(p.x(), p.y(), p.z());
        }
      }
      return false;
    }
    default:
      return false;
  }
}

void qFlowCenterlineSceneWidget::render()
{
  if (!this->RenderTimer->isActive())
  {
    this->RenderTimer->start();
  }
}

void qFlowCenterlineSceneWidget::renderNow()
{
  this->RenderTimer->stop();
  if (!this->View->isVisible())
  {
    return;
  }
  this->View->renderWindow()->Render();
  if (!this->Internal->ResultShadersReady && this->Internal->Surface)
  {
    QTimer::singleShot(0, this, &qFlowCenterlineSceneWidget::prepareResultShaders);
  }
}

void qFlowCenterlineSceneWidget::prepareResultShaders()
{
  // The first frame with coloured tubes, isobars and a see-through surface
  // compiles their shaders: 150-300 ms with a software OpenGL on a loaded
  // machine. Done once here, in a pass of its own after the surface is first
  // shown, the frame that shows a result costs what any frame costs.
  Internals& d = *this->Internal;
  if (d.ResultShadersReady || !d.Surface || !this->View->isVisible())
  {
    return;
  }
  d.ResultShadersReady = true;
  // Stand-ins too small to cover a pixel, at the focal point, drawn the way
  // the result is.
  double focal[3];
  d.Renderer->GetActiveCamera()->GetFocalPoint(focal);
  const double tiny = 1e-7 * this->sceneScale();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(focal);
  points->InsertNextPoint(focal[0], focal[1], focal[2] + tiny);
  points->InsertNextPoint(focal[0] + tiny, focal[1], focal[2]);
  auto line = vtkSmartPointer<vtkCellArray>::New();
  line->InsertNextCell(2);
  line->InsertCellPoint(0);
  line->InsertCellPoint(1);
  auto radius = vtkSmartPointer<vtkDoubleArray>::New();
  radius->SetName("Radius");
  radius->InsertNextValue(1.0);
  radius->InsertNextValue(2.0);
  radius->InsertNextValue(2.0);
  auto lines = vtkSmartPointer<vtkPolyData>::New();
  lines->SetPoints(points);
  lines->SetLines(line);
  lines->GetPointData()->AddArray(radius);
  auto triangle = vtkSmartPointer<vtkCellArray>::New();
  triangle->InsertNextCell({ 0, 1, 2 });
  auto pressure = vtkSmartPointer<vtkDoubleArray>::New();
  pressure->SetName("Pressure");
  pressure->InsertNextValue(1.0);
  auto isobar = vtkSmartPointer<vtkPolyData>::New();
  isobar->SetPoints(points);
  isobar->SetPolys(triangle);
  isobar->GetCellData()->AddArray(pressure);

  vtkSmartPointer<vtkActor> tubes = ColoredTubeActor(lines, 0.1 * tiny, false);
  vtkSmartPointer<vtkActor> isobars = IsobarActor(isobar);
  d.Renderer->AddActor(tubes);
  d.Renderer->AddActor(isobars);
  const double opacity = d.SurfaceActor->GetProperty()->GetOpacity();
  d.SurfaceActor->GetProperty()->SetOpacity(0.3);
  d.Window->Render();
  // The same pass draws the scene as it was: the stand-in frame is never shown.
  d.SurfaceActor->GetProperty()->SetOpacity(opacity);
  d.Renderer->RemoveActor(tubes);
  d.Renderer->RemoveActor(isobars);
  d.Window->Render();
}

void qFlowCenterlineSceneWidget::saveScreenshot(const QString& path)
{
  const std::string file = path.toStdString();
  Internals& d = *this->Internal;
  this->RenderTimer->stop();
  d.Window->Render();
  auto grabber = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grabber->SetInput(d.Window);
  grabber->SetInputBufferTypeToRGB();
  grabber->ReadFrontBufferOff();
  grabber->Update();
  fc::AtomicFile output(file);
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetFileName(output.TemporaryPath().c_str());
  writer->SetInputConnection(grabber->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw fc::InputError("cannot write the screenshot " + file + ": check the folder exists and is writable");
  }
  output.Commit();
}
