#include "ReportRendering.h"
#include "AtomicFile.h"
#include "CenterlinePolyData.h"
#include "CurveGeometry.h"
#include "Errors.h"

#include <vtkActor.h>
#include <vtkAutoInit.h>
#include <vtkAxis.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

// The factories that make vtkRenderWindow & co. concrete (OpenGL through X),
// and that render text.
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);
VTK_MODULE_INIT(vtkRenderingContextOpenGL2);
VTK_MODULE_INIT(vtkInteractionStyle);

namespace fc {

namespace {
void WritePng(vtkRenderWindow* window, const std::string& pngPath)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  AtomicFile file(pngPath);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(file.TemporaryPath().c_str());
  writer->Write();
  file.Commit();
}

vtkSmartPointer<vtkRenderWindow> OffScreenWindow(vtkRenderer* renderer, const PictureSize& size)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(size.Width, size.Height);
  window->AddRenderer(renderer);
  return window;
}

vtkSmartPointer<vtkLookupTable> BlueToRed(double minimum, double maximum)
{
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetHueRange(0.667, 0.0);
  table->SetTableRange(minimum, maximum < minimum + 1e-9 ? minimum + 1e-9 : maximum);
  table->Build();
  return table;
}

vtkSmartPointer<vtkScalarBarActor> ScalarBar(vtkLookupTable* table, const char* title)
{
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(table);
  bar->SetTitle(title);
  bar->SetNumberOfLabels(5);
  bar->SetWidth(0.08);
  bar->SetHeight(0.5);
  bar->SetPosition(0.9, 0.25);
  bar->GetTitleTextProperty()->SetColor(0, 0, 0);
  bar->GetLabelTextProperty()->SetColor(0, 0, 0);
  return bar;
}

vtkSmartPointer<vtkActor> SurfaceActor(vtkPolyData* surface, double opacity)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.86, 0.72, 0.66);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

// Looks along the axis in which the scene is thinnest, so a planar vessel
// tree is seen face on.
void FrameScene(vtkRenderer* renderer)
{
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  int thinnest = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (bounds[2 * k + 1] - bounds[2 * k] < bounds[2 * thinnest + 1] - bounds[2 * thinnest]) { thinnest = k; }
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  double direction[3] = { 0, 0, 0 }, up[3] = { 0, 0, 0 };
  direction[thinnest] = 1;
  up[thinnest == 1 ? 2 : 1] = 1;
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(direction);
  camera->SetViewUp(up);
  renderer->ResetCamera();
  camera->Zoom(1.1);
}

double MedianRadius(const CenterlineResult& result)
{
  std::vector<double> values;
  for (const CenterlineBranch& b : result.Branches)
  {
    for (const std::vector<double>* r : { &b.Radius, &b.EquivalentRadius })
    {
      if (r->size() == b.Points.size())
      {
        for (double v : *r) { if (std::isfinite(v) && v > 0) { values.push_back(v); } }
        break;
      }
    }
  }
  if (values.empty())
  {
    return 1.0;
  }
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}
} // namespace

bool RenderingAvailable()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

void RequireRendering()
{
  if (!RenderingAvailable())
  {
    throw ComputeError("report: rendering needs an X display (this VTK has no EGL or OSMesa); on a machine without "
                       "a screen run the command under xvfb-run -a");
  }
}

void RenderCenterlineView(vtkPolyData* surface, const CenterlineResult& result, const std::string& pngPath,
  const PictureSize& size)
{
  RequireRendering();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  renderer->SetUseDepthPeeling(1);
  if (surface && surface->GetNumberOfPoints() > 0)
  {
    renderer->AddActor(SurfaceActor(surface, 0.25));
  }
  const double radius = MedianRadius(result);
  vtkSmartPointer<vtkPolyData> centerline = BuildCenterlinePolyData(result);
  const char* arrayName = centerline->GetPointData()->GetArray("Radius") ? "Radius" : "EquivalentRadius";
  vtkDataArray* values = centerline->GetPointData()->GetArray(arrayName);
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(centerline);
  tube->SetRadius(0.18 * radius);
  tube->SetNumberOfSides(16);
  tube->CappingOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(tube->GetOutputPort());
  if (values)
  {
    double range[2];
    values->GetRange(range);
    vtkSmartPointer<vtkLookupTable> table = BlueToRed(range[0], range[1]);
    mapper->SetLookupTable(table);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(arrayName);
    mapper->SetScalarRange(table->GetTableRange());
    mapper->ScalarVisibilityOn();
    renderer->AddActor2D(ScalarBar(table, "Radius (mm)"));
  }
  else
  {
    mapper->ScalarVisibilityOff();
  }
  vtkNew<vtkActor> tubes;
  tubes->SetMapper(mapper);
  renderer->AddActor(tubes);

  for (const Boundary& b : result.Boundaries)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(b.Center.data());
    sphere->SetRadius(0.35 * radius);
    vtkNew<vtkPolyDataMapper> sphereMapper;
    sphereMapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> marker;
    marker->SetMapper(sphereMapper);
    marker->GetProperty()->SetColor(b.Id == InletId ? 0.1 : 0.0, b.Id == InletId ? 0.6 : 0.2, b.Id == InletId ? 0.1 : 0.8);
    renderer->AddActor(marker);
    vtkNew<vtkBillboardTextActor3D> label;
    label->SetInput(b.Name.c_str());
    double position[3] = { b.Center.x(), b.Center.y(), b.Center.z() };
    label->SetPosition(position);
    label->GetTextProperty()->SetColor(0, 0, 0);
    label->GetTextProperty()->SetFontSize(22);
    label->GetTextProperty()->SetBold(1);
    label->SetDisplayOffset(12, 12);
    renderer->AddActor(label);
  }
  FrameScene(renderer);
  WritePng(OffScreenWindow(renderer, size), pngPath);
}

void RenderIsobarView(vtkPolyData* isobars, vtkPolyData* surface, const std::string& pngPath, const PictureSize& size)
{
  RequireRendering();
  if (!isobars || isobars->GetNumberOfCells() == 0)
  {
    throw InputError("report: the isobaric surfaces are empty");
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  renderer->SetUseDepthPeeling(1);
  if (surface && surface->GetNumberOfPoints() > 0)
  {
    renderer->AddActor(SurfaceActor(surface, 0.15));
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(isobars);
  vtkDataArray* pressure = isobars->GetCellData()->GetArray("Pressure");
  if (pressure)
  {
    double range[2];
    pressure->GetRange(range);
    vtkSmartPointer<vtkLookupTable> table = BlueToRed(range[0], range[1]);
    mapper->SetLookupTable(table);
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray("Pressure");
    mapper->SetScalarRange(table->GetTableRange());
    mapper->ScalarVisibilityOn();
    renderer->AddActor2D(ScalarBar(table, "Pressure (Pa)"));
  }
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  FrameScene(renderer);
  WritePng(OffScreenWindow(renderer, size), pngPath);
}

void RenderRadiusPlot(const PathProfile& path, const StenosisMeasurement& stenosis, const std::string& pngPath,
  const PictureSize& size)
{
  RequireRendering();
  const size_t n = path.Points.size();
  if (n < 2)
  {
    throw InputError("report: the path to " + path.OutletName + " has no points");
  }
  std::vector<double> s = path.Abscissa.size() == n ? path.Abscissa : CumulativeArcLength(path.Points);
  vtkNew<vtkTable> table;
  const auto column = [&](const char* name) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    table->AddColumn(array);
  };
  column("Arc length (mm)");
  const bool inscribed = path.Radius.size() == n, equivalent = path.EquivalentRadius.size() == n;
  if (inscribed) { column("Inscribed radius"); }
  if (equivalent) { column("Equivalent radius"); }
  table->SetNumberOfRows(static_cast<vtkIdType>(n));
  for (size_t i = 0; i < n; ++i)
  {
    int c = 0;
    table->SetValue(i, c++, s[i]);
    if (inscribed) { table->SetValue(i, c++, std::isfinite(path.Radius[i]) ? path.Radius[i] : 0.0); }
    if (equivalent) { table->SetValue(i, c++, std::isfinite(path.EquivalentRadius[i]) ? path.EquivalentRadius[i] : 0.0); }
  }

  vtkNew<vtkContextView> view;
  // The view comes with an interactor, whose first render initialises it on
  // the X display: under xvfb with several runs at once that crashed in
  // XSync (2 of 16 concurrent reports, measured). Off screen, none is needed.
  view->GetRenderWindow()->SetInteractor(nullptr);
  view->GetRenderer()->SetBackground(1, 1, 1);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(size.Width, size.Height);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetShowLegend(true);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("Arc length from the inlet (mm)");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("Radius (mm)");
  char title[256];
  if (stenosis.Valid)
  {
    std::snprintf(title, sizeof(title), "Path to %s: %.0f %% diameter reduction at %.1f mm", path.OutletName.c_str(),
      stenosis.PercentDiameterReduction, stenosis.Abscissa);
  }
  else
  {
    std::snprintf(title, sizeof(title), "Path to %s", path.OutletName.c_str());
  }
  chart->SetTitle(title);
  int c = 1;
  if (inscribed)
  {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, c++);
    line->SetColor(30, 90, 200, 255);
    line->SetWidth(2.0);
  }
  if (equivalent)
  {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, c++);
    line->SetColor(40, 160, 60, 255);
    line->SetWidth(2.0);
  }
  // The stenosis: a vertical bar from the narrowest radius up to the reference.
  vtkNew<vtkTable> marker;
  if (stenosis.Valid && std::isfinite(stenosis.ReferenceRadius))
  {
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("Stenosis position");
    y->SetName("Narrowest point and reference");
    marker->AddColumn(x);
    marker->AddColumn(y);
    marker->SetNumberOfRows(2);
    marker->SetValue(0, 0, stenosis.Abscissa);
    marker->SetValue(0, 1, stenosis.MinimumRadius);
    marker->SetValue(1, 0, stenosis.Abscissa);
    marker->SetValue(1, 1, stenosis.ReferenceRadius);
    vtkPlot* bar = chart->AddPlot(vtkChart::LINE);
    bar->SetInputData(marker, 0, 1);
    bar->SetColor(220, 30, 30, 255);
    bar->SetWidth(4.0);
    bar->SetLabel("Stenosis: narrowest radius up to the reference");
    vtkPlot* points = chart->AddPlot(vtkChart::POINTS);
    points->SetInputData(marker, 0, 1);
    points->SetColor(220, 30, 30, 255);
    points->SetWidth(8.0);
    points->SetLegendVisibility(false);
  }
  WritePng(view->GetRenderWindow(), pngPath);
}

} // namespace fc
