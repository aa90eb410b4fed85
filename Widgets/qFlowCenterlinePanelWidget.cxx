#include "qFlowCenterlinePanelWidget.h"

#include "qFlowCenterlineParametersWidget.h"
#include "qFlowCenterlineSceneWidget.h"

#include "CenterlineOutputs.h"
#include "CenterlinePolyData.h"
#include "Errors.h"
#include "Markups.h"
#include "MeasurementsCsv.h"
#include "SurfaceReader.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#ifdef FLOWCENTERLINE_HAVE_VESSEL_INPUT
#include "LabelmapReader.h"
#include "VesselInput.h"
#endif

#include <QApplication>
#include <QCursor>

#include <vtkPolyData.h>

#include <cmath>
#include <exception>

namespace {

QTableWidgetItem* ReadOnlyItem(const QString& text)
{
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

QString FormatNumber(double value, int decimals = 2)
{
  return std::isfinite(value) ? QString::number(value, 'f', decimals) : QStringLiteral("-");
}

#ifdef FLOWCENTERLINE_HAVE_VESSEL_INPUT
const bool DetectEndsAvailable = true;
#else
const bool DetectEndsAvailable = false;
#endif
const char* const DetectEndsToolTip =
  "Place the endpoints automatically: the open ends of a surface with holes, the caps of a model with "
  "ModelFaceID faces, or the tips of a closed surface; the widest end is the inlet.";
const char* const DetectEndsUnavailable =
  "Automatic end detection is not available in this build: click on the vessel ends in the 3D view "
  "(first click: inlet, then the outlets) or load a point list.";

} // namespace

qFlowCenterlinePanelWidget::qFlowCenterlinePanelWidget(QWidget* parent)
  : QWidget(parent)
  , Runner(new qFlowCenterlinePipelineRunner(this))
{
  this->buildUi();
  this->setJobRunner(nullptr);
}

void qFlowCenterlinePanelWidget::setJobRunner(qFlowCenterlineRunner* runner)
{
  if (!runner)
  {
    runner = this->Runner;
  }
  if (runner == this->Job || this->isRunning())
  {
    return;
  }
  if (this->Job)
  {
    disconnect(this->Job, nullptr, this, nullptr);
  }
  this->Job = runner;
  connect(this->Job, &qFlowCenterlineRunner::progressChanged, this, &qFlowCenterlinePanelWidget::onProgress);
  connect(this->Job, &qFlowCenterlineRunner::succeeded, this, &qFlowCenterlinePanelWidget::onSucceeded);
  connect(this->Job, &qFlowCenterlineRunner::failed, this, &qFlowCenterlinePanelWidget::onFailed);
  connect(this->Job, &qFlowCenterlineRunner::cancelled, this, &qFlowCenterlinePanelWidget::onCancelled);
  connect(this->Job, &qFlowCenterlineRunner::finished, this, &qFlowCenterlinePanelWidget::onRunnerFinished);
  this->updateButtons();
}

qFlowCenterlinePanelWidget::~qFlowCenterlinePanelWidget() = default;

void qFlowCenterlinePanelWidget::buildUi()
{
  auto* layout = new QVBoxLayout(this);

  // Input
  this->InputBox = new QGroupBox(tr("Input"));
  auto* inputLayout = new QVBoxLayout(this->InputBox);
  this->SurfaceLabel = new QLabel(tr("No surface: File > Open, drop a file here, or pass it on the command line."));
  this->SurfaceLabel->setWordWrap(true);
  inputLayout->addWidget(this->SurfaceLabel);
  layout->addWidget(this->InputBox);

  // Endpoints
  this->EndpointBox = new QGroupBox(tr("Endpoints"));
  this->EndpointBox->setToolTip(tr("Click on the vessel in the 3D view to add a point: the first is the inlet, the "
                        "others outlets. Drag a point to move it."));
  auto* endLayout = new QVBoxLayout(this->EndpointBox);
  this->EndpointTable = new QTableWidget(0, 4);
  this->EndpointTable->setHorizontalHeaderLabels({ tr("Role"), tr("X (mm)"), tr("Y (mm)"), tr("Z (mm)") });
  this->EndpointTable->setSelectionBehavior(QAbstractItemView::SelectRows);
  this->EndpointTable->setSelectionMode(QAbstractItemView::SingleSelection);
  this->EndpointTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  this->EndpointTable->verticalHeader()->hide();
  this->EndpointTable->setMinimumHeight(110);
  endLayout->addWidget(this->EndpointTable);
  auto* endButtons = new QHBoxLayout;
  this->DetectEndsButton = new QPushButton(tr("Detect ends"));
  this->DetectEndsButton->setToolTip(tr(DetectEndsAvailable ? DetectEndsToolTip : DetectEndsUnavailable));
  this->MakeInletButton = new QPushButton(tr("Set as inlet"));
  this->MakeInletButton->setToolTip(tr("Make the selected point the inlet; the former inlet becomes an outlet."));
  this->DeleteButton = new QPushButton(tr("Delete"));
  this->DeleteButton->setToolTip(tr("Remove the selected point."));
  this->LoadEndpointsButton = new QPushButton(tr("Load..."));
  this->LoadEndpointsButton->setToolTip(tr("Read endpoints from a Slicer point list (.mrk.json); an "
                                           "unselected point is taken as the inlet."));
  this->SaveEndpointsButton = new QPushButton(tr("Save..."));
  this->SaveEndpointsButton->setToolTip(tr("Write the endpoints as a Slicer point list (.mrk.json, LPS): the "
                                           "inlet unselected, the outlets selected."));
  for (QPushButton* button : { this->DetectEndsButton, this->MakeInletButton, this->DeleteButton,
         this->LoadEndpointsButton, this->SaveEndpointsButton })
  {
    endButtons->addWidget(button);
  }
  endLayout->addLayout(endButtons);
  layout->addWidget(this->EndpointBox);

  // Advanced (collapsible)
  this->AdvancedToggle = new QToolButton;
  this->AdvancedToggle->setText(tr("Advanced"));
  this->AdvancedToggle->setCheckable(true);
  this->AdvancedToggle->setChecked(false);
  this->AdvancedToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  this->AdvancedToggle->setArrowType(Qt::RightArrow);
  this->AdvancedToggle->setAutoRaise(true);
  layout->addWidget(this->AdvancedToggle);
  this->Parameters = new qFlowCenterlineParametersWidget;
  this->Parameters->setVisible(false);
  layout->addWidget(this->Parameters);
  connect(this->AdvancedToggle, &QToolButton::toggled, this, [this](bool open) {
    this->AdvancedToggle->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
    this->Parameters->setVisible(open);
  });

  // Run
  auto* runLayout = new QHBoxLayout;
  this->ApplyButton = new QPushButton(tr("Apply"));
  this->ApplyButton->setToolTip(tr("Mesh the lumen, solve the flow and extract the centerline."));
  this->CancelButton = new QPushButton(tr("Cancel"));
  this->CancelButton->setToolTip(tr("Stop the run; the previous result is dropped."));
  runLayout->addWidget(this->ApplyButton);
  runLayout->addWidget(this->CancelButton);
  layout->addLayout(runLayout);
  this->Progress = new QProgressBar;
  this->Progress->setRange(0, 1000);
  this->Progress->setValue(0);
  this->Progress->setFormat(tr("%p%"));
  layout->addWidget(this->Progress);
  // One line of fixed height: a label that re-wraps would re-layout the
  // window (and redraw the 3D view) on every progress step.
  this->ProgressLabel = new QLabel;
  this->ProgressLabel->setWordWrap(false);
  this->ProgressLabel->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  layout->addWidget(this->ProgressLabel);
  this->ErrorLabel = new QLabel;
  this->ErrorLabel->setWordWrap(true);
  this->ErrorLabel->setStyleSheet(QStringLiteral("QLabel { color: #c00000; }"));
  this->ErrorLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
  this->ErrorLabel->setVisible(false);
  layout->addWidget(this->ErrorLabel);

  // Display
  this->DisplayBox = new QGroupBox(tr("Display"));
  auto* displayLayout = new QFormLayout(this->DisplayBox);
  this->OpacitySlider = new QSlider(Qt::Horizontal);
  this->OpacitySlider->setRange(0, 100);
  this->OpacitySlider->setValue(100);
  this->OpacitySlider->setToolTip(tr("Surface opacity (percent); 30 % once a centerline is shown."));
  displayLayout->addRow(tr("Surface opacity:"), this->OpacitySlider);
  this->ColorByCombo = new QComboBox;
  this->ColorByCombo->addItem(tr("Radius (mm)"));
  this->ColorByCombo->addItem(tr("Pressure (Pa)"));
  this->ColorByCombo->setToolTip(tr("Centerline colour: inscribed radius or pressure, blue (low) to red (high)."));
  displayLayout->addRow(tr("Colour by:"), this->ColorByCombo);
  this->ShowIsobars = new QCheckBox(tr("Isobaric surfaces"));
  this->ShowIsobars->setToolTip(tr("A few surfaces of equal pressure through the lumen, coloured by pressure."));
  displayLayout->addRow(QString(), this->ShowIsobars);
  layout->addWidget(this->DisplayBox);
  connect(this->OpacitySlider, &QSlider::valueChanged, this, [this](int value) {
    if (this->Scene)
    {
      this->Scene->setSurfaceOpacity(value / 100.0);
    }
  });
  connect(this->ColorByCombo, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int index) {
    if (this->Scene)
    {
      this->Scene->setColorBy(index == 1 ? qFlowCenterlineSceneWidget::ColorBy::Pressure
                                         : qFlowCenterlineSceneWidget::ColorBy::Radius);
    }
  });
  connect(this->ShowIsobars, &QCheckBox::toggled, this, [this](bool on) {
    if (this->Scene)
    {
      this->Scene->setIsobarsVisible(on);
    }
  });

  // Branches
  auto* branchBox = new QGroupBox(tr("Branches"));
  auto* branchLayout = new QVBoxLayout(branchBox);
  this->BranchTable = new QTableWidget(0, 6);
  this->BranchTable->setHorizontalHeaderLabels({ tr("Branch"), tr("Ends at"), tr("Length (mm)"),
    tr("Min radius (mm)"), tr("Mean radius (mm)"), tr("Tortuosity") });
  this->BranchTable->horizontalHeaderItem(5)->setToolTip(tr("Length / chord - 1 (VMTK); 0 for a straight branch."));
  this->BranchTable->setSelectionBehavior(QAbstractItemView::SelectRows);
  this->BranchTable->setSelectionMode(QAbstractItemView::SingleSelection);
  this->BranchTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  this->BranchTable->verticalHeader()->hide();
  this->BranchTable->setMinimumHeight(110);
  branchLayout->addWidget(this->BranchTable);
  layout->addWidget(branchBox);

  // Export
  auto* exportBox = new QGroupBox(tr("Export"));
  // Three a row: the panel must fit Slicer's module panel (500 px).
  auto* exportLayout = new QGridLayout(exportBox);
  struct ExportButton {
    QString Text, ToolTip;
    std::function<void()> Action;
  };
  const QList<ExportButton> exports = {
    { tr("All..."), tr("Every output into one folder: centerline.vtp, paths.vtp, curves/, endpoints.mrk.json, "
                       "tree.json, measurements.csv."),
      [this]() {
        const QString folder = QFileDialog::getExistingDirectory(this, tr("Export all outputs to"));
        if (!folder.isEmpty())
          this->exportAll(folder);
      } },
    { tr("Curves..."), tr("One Slicer curve (.mrk.json) per branch into a folder."),
      [this]() {
        const QString folder = QFileDialog::getExistingDirectory(this, tr("Write branch curves to"));
        if (!folder.isEmpty())
          this->exportCurves(folder);
      } },
    { tr("centerline.vtp..."), tr("One polyline per branch with Radius, Pressure and Abscissa (VMTK names too)."),
      [this]() {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save centerline"), QStringLiteral("centerline.vtp"),
          tr("VTK polydata (*.vtp)"));
        if (!path.isEmpty())
          this->exportCenterline(path);
      } },
    { tr("paths.vtp..."), tr("One polyline per outlet, from the inlet."),
      [this]() {
        const QString path =
          QFileDialog::getSaveFileName(this, tr("Save paths"), QStringLiteral("paths.vtp"), tr("VTK polydata (*.vtp)"));
        if (!path.isEmpty())
          this->exportPaths(path);
      } },
    { tr("CSV..."), tr("Per-branch length, tortuosity, curvature and radii."),
      [this]() {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save measurements"),
          QStringLiteral("measurements.csv"), tr("CSV (*.csv)"));
        if (!path.isEmpty())
          this->exportMeasurements(path);
      } },
  };
  for (const ExportButton& e : exports)
  {
    auto* button = new QPushButton(e.Text);
    button->setToolTip(e.ToolTip);
    connect(button, &QPushButton::clicked, this, e.Action);
    exportLayout->addWidget(button, this->ExportButtons.size() / 3, this->ExportButtons.size() % 3);
    this->ExportButtons.append(button);
  }
  layout->addWidget(exportBox);
  layout->addStretch(1);

  connect(this->ApplyButton, &QPushButton::clicked, this, [this]() { this->apply(); });
  connect(this->DetectEndsButton, &QPushButton::clicked, this, [this]() { this->detectEnds(); });
  connect(this->CancelButton, &QPushButton::clicked, this, &qFlowCenterlinePanelWidget::cancel);
  connect(this->DeleteButton, &QPushButton::clicked, this, [this]() { this->removeEndpoint(this->selectedEndpointRow()); });
  connect(this->MakeInletButton, &QPushButton::clicked, this, [this]() { this->makeInlet(this->selectedEndpointRow()); });
  connect(this->LoadEndpointsButton, &QPushButton::clicked, this, [this]() {
    const QString path =
      QFileDialog::getOpenFileName(this, tr("Load endpoints"), QString(), tr("Slicer point list (*.mrk.json *.json)"));
    if (!path.isEmpty())
      this->loadEndpoints(path);
  });
  connect(this->SaveEndpointsButton, &QPushButton::clicked, this, [this]() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save endpoints"), QStringLiteral("endpoints.mrk.json"),
      tr("Slicer point list (*.mrk.json)"));
    if (!path.isEmpty())
      this->saveEndpoints(path);
  });
  connect(this->EndpointTable, &QTableWidget::itemSelectionChanged, this,
    &qFlowCenterlinePanelWidget::onEndpointSelectionChanged);
  connect(this->BranchTable, &QTableWidget::itemSelectionChanged, this,
    &qFlowCenterlinePanelWidget::onBranchSelectionChanged);
}

void qFlowCenterlinePanelWidget::setInputFromHost(bool fromHost)
{
  this->InputFromHost = fromHost;
  this->InputBox->setVisible(!fromHost);
  this->EndpointBox->setVisible(!fromHost);
  this->DisplayBox->setVisible(!fromHost);
  this->updateButtons();
}

void qFlowCenterlinePanelWidget::setSceneWidget(qFlowCenterlineSceneWidget* scene)
{
  if (this->Scene)
  {
    disconnect(this->Scene, nullptr, this, nullptr);
  }
  this->Scene = scene;
  if (!scene)
  {
    return;
  }
  connect(scene, &qFlowCenterlineSceneWidget::endpointPlaced, this,
    [this](double x, double y, double z) { this->addEndpoint(Eigen::Vector3d(x, y, z)); });
  connect(scene, &qFlowCenterlineSceneWidget::endpointMoved, this,
    [this](int index, double x, double y, double z) { this->moveEndpoint(index, Eigen::Vector3d(x, y, z)); });
  connect(scene, &qFlowCenterlineSceneWidget::endpointPicked, this,
    [this](int index) { this->EndpointTable->selectRow(index); });
  scene->setSurface(this->Surface);
  scene->setEndpoints(this->Endpoints);
  this->showResult();
}

bool qFlowCenterlinePanelWidget::loadSurface(const QString& path)
{
  try
  {
#ifdef FLOWCENTERLINE_HAVE_VESSEL_INPUT
    if (fc::IsLabelmapFile(path.toStdString()))
    {
      // A segmentation: its surface, with the ends found on it.
      QApplication::setOverrideCursor(Qt::WaitCursor);
      fc::VesselInputOptions options;
      options.AutoEndpoints = true;
      fc::VesselInput input;
      try
      {
        input = fc::ReadVesselInput(path.toStdString(), options);
      }
      catch (...)
      {
        QApplication::restoreOverrideCursor();
        throw;
      }
      QApplication::restoreOverrideCursor();
      this->setSurface(input.Surface, QFileInfo(path).fileName());
      this->setEndpoints(input.Endpoints);
      return true;
    }
#endif
    vtkSmartPointer<vtkPolyData> surface = fc::ReadSurface(path.toStdString());
    this->setSurface(surface, QFileInfo(path).fileName());
    return true;
  }
  catch (const std::exception& e)
  {
    this->showError(tr("Cannot open the surface: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
}

void qFlowCenterlinePanelWidget::setSurface(vtkPolyData* surface, const QString& name)
{
  if (this->isRunning())
  {
    this->Job->cancel();
  }
  this->Surface = surface;
  this->SurfaceName = name;
  this->Endpoints.clear();
  this->setResult(nullptr);
  this->clearError();
  if (surface)
  {
    this->SurfaceLabel->setText(tr("%1: %2 triangles. Click on the vessel ends in the 3D view: first the inlet, "
                                   "then the outlets.")
                                  .arg(name)
                                  .arg(surface->GetNumberOfPolys()));
  }
  if (this->Scene)
  {
    this->Scene->setSurface(surface);
    this->Scene->setEndpoints(this->Endpoints);
  }
  this->OpacitySlider->setValue(100);
  this->updateEndpointTable();
  emit this->endpointsChanged();
}

void qFlowCenterlinePanelWidget::setEndpoints(const std::vector<Eigen::Vector3d>& endpoints)
{
  this->Endpoints = endpoints;
  if (this->Scene)
  {
    this->Scene->setEndpoints(this->Endpoints);
  }
  this->updateEndpointTable();
  emit this->endpointsChanged();
}

void qFlowCenterlinePanelWidget::addEndpoint(const Eigen::Vector3d& point)
{
  std::vector<Eigen::Vector3d> points = this->Endpoints;
  points.push_back(point);
  this->setEndpoints(points);
  this->EndpointTable->selectRow(static_cast<int>(points.size()) - 1);
}

void qFlowCenterlinePanelWidget::moveEndpoint(int index, const Eigen::Vector3d& point)
{
  if (index < 0 || index >= static_cast<int>(this->Endpoints.size()))
  {
    return;
  }
  std::vector<Eigen::Vector3d> points = this->Endpoints;
  points[index] = point;
  this->setEndpoints(points);
  this->EndpointTable->selectRow(index);
}

void qFlowCenterlinePanelWidget::removeEndpoint(int index)
{
  if (index < 0 || index >= static_cast<int>(this->Endpoints.size()))
  {
    return;
  }
  std::vector<Eigen::Vector3d> points = this->Endpoints;
  points.erase(points.begin() + index);
  this->setEndpoints(points);
}

void qFlowCenterlinePanelWidget::makeInlet(int index)
{
  if (index <= 0 || index >= static_cast<int>(this->Endpoints.size()))
  {
    return;
  }
  std::vector<Eigen::Vector3d> points = this->Endpoints;
  std::swap(points[0], points[index]);
  this->setEndpoints(points);
  this->EndpointTable->selectRow(0);
}

bool qFlowCenterlinePanelWidget::detectEnds()
{
  if (!this->Surface || this->isRunning())
  {
    this->showError(tr("Open a vessel surface first."));
    return false;
  }
#ifdef FLOWCENTERLINE_HAVE_VESSEL_INPUT
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try
  {
    fc::VesselInputOptions options;
    options.AutoEndpoints = true;
    const fc::VesselInput input = fc::ResolveEndpoints(this->Surface, options, this->SurfaceName.toStdString());
    QApplication::restoreOverrideCursor();
    if (input.Surface && input.Surface != this->Surface)
    {
      // Caps of a ModelFaceID model are removed: the pipeline cuts its own.
      const QString name = this->SurfaceName;
      this->setSurface(input.Surface, name);
    }
    this->setEndpoints(input.Endpoints);
    this->clearError();
    QStringList notes;
    for (const std::string& note : input.Notes)
    {
      notes << QString::fromStdString(note);
    }
    this->ProgressLabel->setText(notes.isEmpty() ? tr("%1 ends detected").arg(input.Endpoints.size()) : notes.join(QStringLiteral("; ")));
    return true;
  }
  catch (const std::exception& e)
  {
    QApplication::restoreOverrideCursor();
    this->showError(tr("Cannot detect the ends: %1 Place them with the mouse instead.").arg(QString::fromUtf8(e.what())));
    return false;
  }
#else
  this->showError(tr(DetectEndsUnavailable));
  return false;
#endif
}

bool qFlowCenterlinePanelWidget::loadEndpoints(const QString& path)
{
  try
  {
    const std::vector<fc::MarkupsControlPoint> controlPoints = fc::ReadPointListMarkups(path.toStdString());
    if (controlPoints.size() < 2)
    {
      throw fc::InputError(path.toStdString() + " holds " + std::to_string(controlPoints.size()) +
        " point(s): an inlet and at least one outlet are needed");
    }
    // SlicerVMTK's convention: the unselected point is the source (inlet).
    std::vector<Eigen::Vector3d> points;
    int inlet = 0;
    int unselected = 0;
    for (size_t i = 0; i < controlPoints.size(); ++i)
    {
      if (!controlPoints[i].Selected)
      {
        ++unselected;
        inlet = static_cast<int>(i);
      }
    }
    if (unselected != 1)
    {
      inlet = 0;
    }
    points.push_back(controlPoints[inlet].Position);
    for (size_t i = 0; i < controlPoints.size(); ++i)
    {
      if (static_cast<int>(i) != inlet)
      {
        points.push_back(controlPoints[i].Position);
      }
    }
    this->setEndpoints(points);
    this->clearError();
    return true;
  }
  catch (const std::exception& e)
  {
    this->showError(tr("Cannot load the endpoints: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
}

bool qFlowCenterlinePanelWidget::saveEndpoints(const QString& path)
{
  try
  {
    std::vector<fc::MarkupsControlPoint> points;
    for (size_t i = 0; i < this->Endpoints.size(); ++i)
    {
      fc::MarkupsControlPoint point;
      point.Label = i == 0 ? "inlet" : "outlet " + std::to_string(i);
      point.Position = this->Endpoints[i];
      point.Selected = i != 0;
      points.push_back(point);
    }
    fc::WriteJsonFile(fc::BuildPointListMarkups(points), path.toStdString());
    this->clearError();
    return true;
  }
  catch (const std::exception& e)
  {
    this->showError(tr("Cannot save the endpoints: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
}

fc::PipelineParameters qFlowCenterlinePanelWidget::parameters() const
{
  fc::PipelineParameters parameters = this->Parameters->parameters();
  parameters.Endpoints = this->Endpoints;
  return parameters;
}

bool qFlowCenterlinePanelWidget::apply()
{
  if (this->isRunning())
  {
    return false;
  }
  this->clearError();
  emit this->aboutToApply();
  if (!this->errorText().isEmpty())
  {
    return false; // the host could not provide the input and said why
  }
  if (!this->Surface)
  {
    this->showError(this->InputFromHost ? tr("Select the input model or segmentation.")
                                        : tr("Open a vessel surface first (File > Open, or drop a file on the window)."));
    return false;
  }
  if (this->Endpoints.size() < 2)
  {
    this->showError(this->InputFromHost
        ? tr("Place the inlet and at least one outlet in the endpoint list (unselected point: inlet, "
             "selected points: outlets).")
        : tr("Place the inlet and at least one outlet: click on the vessel ends in the 3D view "
             "(the first point is the inlet), or load a point list."));
    return false;
  }
  this->clearError();
  this->setResult(nullptr);
  this->Progress->setValue(0);
  this->ProgressLabel->setText(tr("Starting"));
  if (!this->Job->start(this->Surface, this->parameters()))
  {
    return false;
  }
  this->updateButtons();
  emit this->runStarted();
  return true;
}

void qFlowCenterlinePanelWidget::cancel()
{
  if (this->isRunning())
  {
    this->ProgressLabel->setText(tr("Cancelling..."));
    this->Job->cancel();
  }
}

bool qFlowCenterlinePanelWidget::isRunning() const
{
  return this->Job && this->Job->isRunning();
}

void qFlowCenterlinePanelWidget::clearResult()
{
  this->clearError();
  this->Progress->setValue(0);
  this->Progress->setFormat(tr("%p%"));
  this->ProgressLabel->clear();
  this->setResult(nullptr);
}

void qFlowCenterlinePanelWidget::onProgress(const QString& stage, double fraction, const QString& detail)
{
  if (this->Job->isRunning())
  {
    // QProgressBar::setValue repaints at once, which redraws a window with
    // OpenGL views in it synchronously; deferred, bar and label repaint in one pass.
    this->Progress->setUpdatesEnabled(false);
    this->Progress->setValue(static_cast<int>(std::lround(1000 * fraction)));
    this->Progress->setFormat(tr("%p% %1").arg(stage));
    this->Progress->setUpdatesEnabled(true);
    this->ProgressLabel->setText(detail.isEmpty() ? stage : stage + QStringLiteral(": ") + detail);
  }
}

void qFlowCenterlinePanelWidget::onSucceeded()
{
  this->Progress->setValue(1000);
  this->Progress->setFormat(tr("%p% Done"));
  this->ProgressLabel->setText(tr("Done"));
  this->setResult(this->Job->result());
  emit this->runFinished(true);
}

void qFlowCenterlinePanelWidget::onFailed(const QString& message)
{
  this->Progress->setValue(0);
  this->Progress->setFormat(tr("%p%"));
  this->ProgressLabel->setText(tr("Failed"));
  this->showError(message);
  emit this->runFinished(false);
}

void qFlowCenterlinePanelWidget::onCancelled()
{
  this->Progress->setValue(0);
  this->Progress->setFormat(tr("%p%"));
  this->ProgressLabel->setText(tr("Cancelled"));
  emit this->runFinished(false);
}

void qFlowCenterlinePanelWidget::onRunnerFinished()
{
  this->updateButtons();
}

void qFlowCenterlinePanelWidget::setResult(std::shared_ptr<const qFlowCenterlineRunResult> result)
{
  this->Result = std::move(result);
  this->showResult();
  this->updateBranchTable();
  this->updateButtons();
}

void qFlowCenterlinePanelWidget::showResult()
{
  if (!this->Scene)
  {
    return;
  }
  if (!this->Result)
  {
    this->Scene->clearResult();
    return;
  }
  this->Scene->setCenterline(&this->Result->Pipeline.Centerline);
  this->Scene->setIsobars(this->Result->Isobars);
  this->Scene->setIsobarsVisible(this->ShowIsobars->isChecked());
  this->OpacitySlider->setValue(30);
}

void qFlowCenterlinePanelWidget::updateEndpointTable()
{
  QSignalBlocker blocker(this->EndpointTable);
  this->EndpointTable->setRowCount(static_cast<int>(this->Endpoints.size()));
  for (size_t i = 0; i < this->Endpoints.size(); ++i)
  {
    const int row = static_cast<int>(i);
    this->EndpointTable->setItem(row, 0, ReadOnlyItem(i == 0 ? tr("Inlet") : tr("Outlet %1").arg(i)));
    for (int c = 0; c < 3; ++c)
    {
      this->EndpointTable->setItem(row, c + 1, ReadOnlyItem(FormatNumber(this->Endpoints[i][c])));
    }
  }
  this->updateButtons();
}

void qFlowCenterlinePanelWidget::updateBranchTable()
{
  QSignalBlocker blocker(this->BranchTable);
  this->BranchTable->clearSelection();
  if (!this->Result)
  {
    this->BranchTable->setRowCount(0);
    return;
  }
  const fc::CenterlineResult& centerline = this->Result->Pipeline.Centerline;
  const std::vector<fc::BranchMeasurements>& measures = this->Result->Pipeline.Measurements.Branches;
  this->BranchTable->setRowCount(static_cast<int>(centerline.Branches.size()));
  for (size_t i = 0; i < centerline.Branches.size(); ++i)
  {
    const int row = static_cast<int>(i);
    const fc::CenterlineBranch& branch = centerline.Branches[i];
    auto* idItem = ReadOnlyItem(QString::number(branch.Id));
    idItem->setData(Qt::UserRole, branch.Id);
    this->BranchTable->setItem(row, 0, idItem);
    if (i < measures.size())
    {
      const fc::BranchMeasurements& m = measures[i];
      const QString end = m.EndBoundaryId >= 0 ? QString::fromStdString(m.EndBoundaryName) : tr("bifurcation");
      this->BranchTable->setItem(row, 1, ReadOnlyItem(end));
      this->BranchTable->setItem(row, 2, ReadOnlyItem(FormatNumber(m.Length)));
      this->BranchTable->setItem(row, 3, ReadOnlyItem(FormatNumber(m.MinRadius)));
      this->BranchTable->setItem(row, 4, ReadOnlyItem(FormatNumber(m.MeanRadius)));
      this->BranchTable->setItem(row, 5, ReadOnlyItem(FormatNumber(m.Tortuosity, 3)));
    }
    else
    {
      this->BranchTable->setItem(row, 2, ReadOnlyItem(FormatNumber(branch.Length())));
    }
  }
}

int qFlowCenterlinePanelWidget::selectedEndpointRow() const
{
  const QList<QTableWidgetItem*> items = this->EndpointTable->selectedItems();
  return items.isEmpty() ? -1 : items.first()->row();
}

void qFlowCenterlinePanelWidget::onEndpointSelectionChanged()
{
  if (this->Scene)
  {
    this->Scene->setSelectedEndpoint(this->selectedEndpointRow());
  }
  this->updateButtons();
}

void qFlowCenterlinePanelWidget::onBranchSelectionChanged()
{
  const QList<QTableWidgetItem*> items = this->BranchTable->selectedItems();
  int branchId = -1;
  if (!items.isEmpty())
  {
    if (QTableWidgetItem* idItem = this->BranchTable->item(items.first()->row(), 0))
    {
      branchId = idItem->data(Qt::UserRole).toInt();
    }
  }
  if (this->Scene)
  {
    this->Scene->setHighlightedBranch(branchId);
  }
}

void qFlowCenterlinePanelWidget::updateButtons()
{
  const bool running = this->isRunning();
  const int selected = this->selectedEndpointRow();
  // Hosted, the input arrives when Apply is pressed (aboutToApply).
  const bool inputReady = this->InputFromHost || (this->Surface && this->Endpoints.size() >= 2);
  this->ApplyButton->setEnabled(!running && inputReady);
  this->ApplyButton->setToolTip(inputReady
      ? tr("Mesh the lumen, solve the flow and extract the centerline.")
      : tr("Open a surface and place the inlet and at least one outlet first."));
  this->CancelButton->setEnabled(running);
  this->DetectEndsButton->setEnabled(DetectEndsAvailable && !running && this->Surface);
  this->MakeInletButton->setEnabled(!running && selected > 0);
  this->DeleteButton->setEnabled(!running && selected >= 0);
  this->LoadEndpointsButton->setEnabled(!running && this->Surface);
  this->SaveEndpointsButton->setEnabled(!this->Endpoints.empty());
  this->Parameters->setEnabled(!running);
  for (QPushButton* button : this->ExportButtons)
  {
    button->setEnabled(this->Result != nullptr);
  }
  const bool haveIsobars = this->Result && this->Result->Isobars && this->Result->Isobars->GetNumberOfCells() > 0;
  this->ShowIsobars->setEnabled(haveIsobars);
  this->ShowIsobars->setToolTip(haveIsobars
      ? tr("A few surfaces of equal pressure through the lumen, coloured by pressure.")
      : tr("Available after a successful run."));
}

QString qFlowCenterlinePanelWidget::errorText() const
{
  return this->ErrorLabel->isVisible() || !this->ErrorLabel->text().isEmpty() ? this->ErrorLabel->text() : QString();
}

void qFlowCenterlinePanelWidget::showError(const QString& message)
{
  this->ErrorLabel->setText(message);
  this->ErrorLabel->setVisible(true);
  emit this->errorShown(message);
}

void qFlowCenterlinePanelWidget::clearError()
{
  this->ErrorLabel->clear();
  this->ErrorLabel->setVisible(false);
}

bool qFlowCenterlinePanelWidget::requireResult()
{
  if (!this->Result)
  {
    this->showError(tr("Nothing to export yet: press Apply first."));
    return false;
  }
  return true;
}

template <class Write>
bool qFlowCenterlinePanelWidget::runExport(const QString& what, Write&& write)
{
  if (!this->requireResult())
  {
    return false;
  }
  try
  {
    write(*this->Result);
    this->clearError();
    this->ProgressLabel->setText(tr("Exported %1").arg(what));
    return true;
  }
  catch (const std::exception& e)
  {
    this->showError(tr("Export failed: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
}

bool qFlowCenterlinePanelWidget::exportAll(const QString& folder)
{
  return this->runExport(folder, [&folder](const qFlowCenterlineRunResult& r) {
    fc::WriteCenterlineOutputs(r.Pipeline.Centerline, r.Pipeline.Measurements, folder.toStdString());
  });
}

bool qFlowCenterlinePanelWidget::exportCurves(const QString& folder)
{
  return this->runExport(folder, [&folder](const qFlowCenterlineRunResult& r) {
    fc::WriteBranchCurveMarkups(r.Pipeline.Centerline, folder.toStdString());
  });
}

bool qFlowCenterlinePanelWidget::exportCenterline(const QString& path)
{
  return this->runExport(path, [&path](const qFlowCenterlineRunResult& r) {
    fc::WriteCenterlinePolyData(r.Pipeline.Centerline, path.toStdString());
  });
}

bool qFlowCenterlinePanelWidget::exportPaths(const QString& path)
{
  return this->runExport(path, [&path](const qFlowCenterlineRunResult& r) {
    fc::WritePathsPolyData(r.Pipeline.Centerline, path.toStdString());
  });
}

bool qFlowCenterlinePanelWidget::exportMeasurements(const QString& path)
{
  return this->runExport(path, [&path](const qFlowCenterlineRunResult& r) {
    fc::WriteMeasurementsCsv(r.Pipeline.Measurements, path.toStdString());
  });
}
