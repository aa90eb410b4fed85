#include "qSlicerFlowCenterlineModule.h"
#include "qSlicerFlowCenterlineModuleWidget.h"

#include "vtkSlicerFlowCenterlineLogic.h"

#include "TetGenExecutable.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace {
// The folder, beside the module's library, that holds flowcenterline-tetgen
// (Logic/Mesh/CMakeLists.txt puts it there).
const char* const TetGenHelperFolder = "FlowCenterlineTools";
} // namespace

qSlicerFlowCenterlineModule::qSlicerFlowCenterlineModule(QObject* parent)
  : Superclass(parent)
{
}

qSlicerFlowCenterlineModule::~qSlicerFlowCenterlineModule() = default;

QString qSlicerFlowCenterlineModule::helpText() const
{
  return tr("Extracts the centerline of a vessel by simulating steady flow through it: the lumen is meshed "
            "with tetrahedra, the Stokes (or Navier-Stokes) flow from the inlet to the outlets is solved, and "
            "the centers of the surfaces of equal pressure are joined into a branch tree and fitted with "
            "Catmull-Rom splines.<br>"
            "Input: a vessel model or a segmentation segment, and a point list with one unselected point at "
            "the inlet and selected points at the outlets.<br>"
            "Output: a centerline model (Radius, Pressure, Abscissa per point), one curve per branch in a "
            "folder tree that mirrors the branch tree, and a measurement table.<br>"
            "Documentation: <a href=\"https://github.com/SlicerFlowCenterline/SlicerFlowCenterline#readme\">"
            "SlicerFlowCenterline</a>.<br>"
            "The method is described in: <i>A 3D Tube-Object Centerline Extraction Algorithm Based on Steady "
            "Fluid Dynamics</i>. Cite that paper when you publish results obtained with this module.");
}

QString qSlicerFlowCenterlineModule::acknowledgementText() const
{
  return tr("Method: <i>A 3D Tube-Object Centerline Extraction Algorithm Based on Steady Fluid Dynamics</i> "
            "(finite volume method, marching tetrahedra, Catmull-Rom splines). Tetrahedral meshes by TetGen "
            "(Hang Si, WIAS Berlin; AGPL-3.0-or-later). SlicerFlowCenterline project.");
}

QStringList qSlicerFlowCenterlineModule::contributors() const
{
  return QStringList() << QString("SlicerFlowCenterline developers (SlicerFlowCenterline project)");
}

QIcon qSlicerFlowCenterlineModule::icon() const
{
  return QIcon(":/Icons/FlowCenterline.png");
}

QStringList qSlicerFlowCenterlineModule::categories() const
{
  return QStringList() << qSlicerAbstractCoreModule::tr("Vascular Modeling");
}

QStringList qSlicerFlowCenterlineModule::dependencies() const
{
  // Markups: the endpoint list and the branch curves. Segmentations: the
  // closed-surface representation of a segment.
  return QStringList() << "Markups" << "Segmentations";
}

void qSlicerFlowCenterlineModule::setup()
{
  this->Superclass::setup();
  // TetGen runs in flowcenterline-tetgen, installed in a folder beside the
  // module's library, so that a TetGen crash cannot end the Slicer session.
  if (auto* logic = vtkSlicerFlowCenterlineLogic::SafeDownCast(this->logic()))
  {
    logic->SetTetGenExecutable(FindTetGenExecutable(this->path()));
  }
}

std::string qSlicerFlowCenterlineModule::FindTetGenExecutable(const QString& modulePath)
{
  // In a folder of its own: Slicer takes every executable in a module folder
  // for a CLI module (on Linux and macOS, any file without a "."), and
  // reported this one as a module it failed to instantiate.
  const QString moduleFolder = QFileInfo(modulePath).absolutePath();
  const std::string beside = fc::FindTetGenExecutable(
    { (moduleFolder + "/" + TetGenHelperFolder).toStdString(), moduleFolder.toStdString() });
  return beside.empty() ? fc::FindTetGenExecutableBeside(QCoreApplication::applicationFilePath().toStdString())
                        : beside;
}

qSlicerAbstractModuleRepresentation* qSlicerFlowCenterlineModule::createWidgetRepresentation()
{
  return new qSlicerFlowCenterlineModuleWidget;
}

vtkMRMLAbstractLogic* qSlicerFlowCenterlineModule::createLogic()
{
  return vtkSlicerFlowCenterlineLogic::New();
}
