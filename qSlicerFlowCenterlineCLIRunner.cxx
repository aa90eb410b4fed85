#include "qSlicerFlowCenterlineCLIRunner.h"

#include "CenterlineMeasurements.h"
#include "CenterlineReader.h"

#include <qSlicerCLIModule.h>
#include <qSlicerCoreApplication.h>
#include <qSlicerModuleManager.h>
#include <vtkSlicerCLIModuleLogic.h>

#include <vtkMRMLCommandLineModuleNode.h>
#include <vtkMRMLDisplayNode.h>
#include <vtkMRMLDisplayableNode.h>
#include <vtkMRMLMarkupsFiducialNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLStorageNode.h>
#include <vtkMRMLTableNode.h>

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <QDir>
#include <QFileInfo>
#include <QPointer>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>

#include <exception>
#include <vector>

const char* const qSlicerFlowCenterlineCLIRunner::ModuleName = "FlowCenterlineCLI";

struct qSlicerFlowCenterlineCLIRunner::Run {
  vtkSmartPointer<vtkMRMLCommandLineModuleNode> Node;
  unsigned long Observer = 0;
  QTemporaryDir Folder;
  fc::PipelineParameters Parameters;
  // Hidden nodes Slicer writes the CLI's inputs from and reads its outputs into.
  std::vector<vtkWeakPointer<vtkMRMLNode>> TemporaryNodes;
  bool Finishing = false;
};

namespace {

// LPS (the pipeline's file coordinates) <-> RAS (Slicer's world): x and y flip.
vtkSmartPointer<vtkPolyData> FlipXY(vtkPolyData* surface)
{
  vtkNew<vtkTransform> flip;
  flip->Scale(-1, -1, 1); // determinant +1: the orientation of the cells stays
  vtkNew<vtkTransformPolyDataFilter> filter;
  filter->SetTransform(flip);
  filter->SetInputData(surface);
  filter->Update();
  return filter->GetOutput();
}

template <class T>
T* AddHiddenNode(vtkMRMLScene* scene, const char* name)
{
  vtkNew<T> node;
  node->SetName(scene->GetUniqueNameByString(name));
  node->SetHideFromEditors(1);
  node->SetSaveWithScene(false);
  return T::SafeDownCast(scene->AddNode(node));
}

QString Number(double value)
{
  return QString::number(value, 'g', 10);
}

} // namespace

qSlicerFlowCenterlineCLIRunner::qSlicerFlowCenterlineCLIRunner(QObject* parent)
  : qFlowCenterlineRunner(parent)
{
}

qSlicerFlowCenterlineCLIRunner::~qSlicerFlowCenterlineCLIRunner()
{
  if (this->Current)
  {
    this->Current->Node->RemoveObserver(this->Current->Observer);
    if (this->Current->Node->IsBusy())
    {
      this->Current->Node->Cancel();
    }
    this->removeTemporaryNodes();
  }
}

void qSlicerFlowCenterlineCLIRunner::setMRMLScene(vtkMRMLScene* scene)
{
  this->Scene = scene;
  if (this->Logic && this->OwnModule)
  {
    this->OwnModule->setMRMLScene(scene);
  }
}

QString qSlicerFlowCenterlineCLIRunner::findExecutable(const QString& modulePath)
{
  if (modulePath.isEmpty())
  {
    return QString();
  }
  // <lib>/Slicer-X.Y/qt-loadable-modules/<module library> -> <lib>/Slicer-X.Y/cli-modules/
  const QDir modules = QFileInfo(modulePath).absoluteDir();
  for (const QString& name : { QString(ModuleName), QString(ModuleName) + ".exe" })
  {
    const QString candidate = QDir(modules.absoluteFilePath("../cli-modules")).absoluteFilePath(name);
    if (QFileInfo(candidate).isExecutable())
    {
      return QDir::cleanPath(candidate);
    }
  }
  return QString();
}

vtkSlicerCLIModuleLogic* qSlicerFlowCenterlineCLIRunner::cliLogic(QString* error)
{
  if (this->Logic)
  {
    return this->Logic;
  }
  qSlicerCoreApplication* application = qSlicerCoreApplication::application();
  // The module Slicer found on its CLI module paths: what slicer.cli.run uses.
  if (application && application->moduleManager())
  {
    if (auto* module = qobject_cast<qSlicerCLIModule*>(application->moduleManager()->module(ModuleName)))
    {
      this->Logic = module->cliModuleLogic();
      return this->Logic;
    }
  }
  if (this->Executable.isEmpty() || !application)
  {
    if (error)
    {
      *error = tr("The %1 program was not found (it belongs in the extension's cli-modules folder).").arg(ModuleName);
    }
    return nullptr;
  }
  // Not registered: a module of our own, as Slicer's CLI factory makes one.
  QProcess describe;
  describe.start(this->Executable, { "--xml" });
  const bool described = describe.waitForFinished(60000) && describe.exitStatus() == QProcess::NormalExit &&
    describe.exitCode() == 0;
  const QString xml = QString::fromUtf8(describe.readAllStandardOutput());
  if (!described || xml.isEmpty())
  {
    if (error)
    {
      *error = tr("%1 --xml did not describe the module: %2").arg(this->Executable, describe.errorString());
    }
    return nullptr;
  }
  this->OwnModule.reset(new qSlicerCLIModule);
  this->OwnModule->setModuleType("CommandLineModule");
  this->OwnModule->setEntryPoint(this->Executable);
  this->OwnModule->setXmlModuleDescription(xml);
  // The parser stops at the first element it rejects and keeps what it read.
  ModuleDescription& description = this->OwnModule->moduleDescription();
  for (const char* parameter : { "inputSurface", "endpoints", "centerlineModel", "measurementsTable", "outputFolder",
         "inletSpeed" })
  {
    if (!description.HasParameter(parameter))
    {
      if (error)
      {
        *error = tr("Slicer could not read the description %1 --xml gives (no parameter %2).")
                   .arg(this->Executable, parameter);
      }
      this->OwnModule.reset();
      return nullptr;
    }
  }
  this->OwnModule->setTempDirectory(application->temporaryPath());
  this->OwnModule->setPath(this->Executable);
  this->OwnModule->initialize(application->applicationLogic());
  this->OwnModule->setMRMLScene(this->Scene);
  this->Logic = this->OwnModule->cliModuleLogic();
  return this->Logic;
}

bool qSlicerFlowCenterlineCLIRunner::isRunning() const
{
  return this->Current != nullptr;
}

vtkMRMLCommandLineModuleNode* qSlicerFlowCenterlineCLIRunner::cliNode() const
{
  return this->LastNode;
}

QString qSlicerFlowCenterlineCLIRunner::outputFolder() const
{
  return this->Current ? this->Current->Folder.path() : QString();
}

bool qSlicerFlowCenterlineCLIRunner::start(vtkPolyData* surface, const fc::PipelineParameters& parameters)
{
  if (this->Current)
  {
    return false;
  }
  this->Result.reset();
  QString error;
  vtkSlicerCLIModuleLogic* logic = this->cliLogic(&error);
  if (!logic || !this->Scene || !surface || parameters.Endpoints.size() < 2)
  {
    emit this->failed(error.isEmpty() ? tr("The computation could not be started.") : error);
    return false;
  }
  if (logic->GetMRMLScene() != this->Scene)
  {
    logic->SetMRMLScene(this->Scene);
  }
  if (!this->Scene->IsNodeClassRegistered("vtkMRMLCommandLineModuleNode"))
  {
    vtkNew<vtkMRMLCommandLineModuleNode> nodeClass; // Slicer's own scenes have it
    this->Scene->RegisterNodeClass(nodeClass);
  }
  QScopedPointer<Run> run(new Run);
  if (!run->Folder.isValid())
  {
    emit this->failed(tr("No temporary folder for the computation: %1").arg(run->Folder.errorString()));
    return false;
  }
  run->Parameters = parameters;

  // The inputs, in Slicer's world coordinates; Slicer writes them in LPS.
  auto* input = AddHiddenNode<vtkMRMLModelNode>(this->Scene, "FlowCenterline input");
  input->SetAndObservePolyData(FlipXY(surface));
  auto* endpoints = AddHiddenNode<vtkMRMLMarkupsFiducialNode>(this->Scene, "FlowCenterline endpoints");
  for (size_t i = 0; i < parameters.Endpoints.size(); ++i)
  {
    const Eigen::Vector3d& p = parameters.Endpoints[i];
    const int index = endpoints->AddControlPoint(vtkVector3d(-p.x(), -p.y(), p.z()));
    endpoints->SetNthControlPointSelected(index, i != 0); // unselected: the inlet
  }
  auto* centerline = AddHiddenNode<vtkMRMLModelNode>(this->Scene, "FlowCenterline centerline");
  auto* table = AddHiddenNode<vtkMRMLTableNode>(this->Scene, "FlowCenterline measurements");
  run->TemporaryNodes = { input, endpoints, centerline, table };
  // Not shown: Slicer's markups logic gives a new point list a visible display
  // node, and reading the output model would give it one.
  for (vtkMRMLDisplayableNode* displayable : { static_cast<vtkMRMLDisplayableNode*>(input),
         static_cast<vtkMRMLDisplayableNode*>(endpoints), static_cast<vtkMRMLDisplayableNode*>(centerline) })
  {
    if (!displayable->GetDisplayNode())
    {
      displayable->CreateDefaultDisplayNodes();
    }
    for (int i = 0; i < displayable->GetNumberOfDisplayNodes(); ++i)
    {
      if (vtkMRMLDisplayNode* display = displayable->GetNthDisplayNode(i))
      {
        display->SetVisibility(false);
        display->SetHideFromEditors(1);
      }
    }
  }

  run->Node = vtkSmartPointer<vtkMRMLCommandLineModuleNode>::Take(logic->CreateNode());
  vtkMRMLCommandLineModuleNode* node = run->Node;
  this->LastNode = node;
  node->SetParameterAsString("inputSurface", input->GetID());
  node->SetParameterAsString("endpoints", endpoints->GetID());
  node->SetParameterAsString("centerlineModel", centerline->GetID());
  node->SetParameterAsString("measurementsTable", table->GetID());
  node->SetParameterAsString("outputFolder", run->Folder.path().toStdString());
  node->SetParameterAsInt("levels", parameters.Centerline.NumberOfLevels);
  node->SetParameterAsString("linkFactor", Number(parameters.Centerline.Tree.LinkRadiusFactor).toStdString());
  node->SetParameterAsString("thinningAngle", Number(parameters.Centerline.Tree.ThinningAngleDegrees).toStdString());
  node->SetParameterAsString(
    "thinningDistance", Number(parameters.Centerline.Tree.ThinningDistanceFactor).toStdString());
  node->SetParameterAsString("cellsAcross", Number(parameters.Mesh.CellsAcrossDiameter).toStdString());
  node->SetParameterAsBool("noIntersectionCheck", !parameters.Mesh.CheckSelfIntersections);
  node->SetParameterAsBool("navierStokes", parameters.Flow.FlowModel == fc::FlowParameters::Model::NavierStokes);
  node->SetParameterAsString("viscosity", Number(parameters.Flow.Viscosity).toStdString());
  node->SetParameterAsString("density", Number(parameters.Flow.Density).toStdString());
  node->SetParameterAsString("inletSpeed", Number(parameters.Flow.InletSpeed).toStdString());
  run->Observer = node->AddObserver(vtkCommand::ModifiedEvent, this, &qSlicerFlowCenterlineCLIRunner::onNodeModified);

  this->Current.reset(run.take());
  logic->Apply(node, false);
  if (node->GetStatus() != vtkMRMLCommandLineModuleNode::Scheduled && !node->IsBusy())
  {
    this->finish(); // could not be scheduled: failed
    return false;
  }
  emit this->started();
  return true;
}

void qSlicerFlowCenterlineCLIRunner::cancel()
{
  if (this->Current && this->Current->Node->IsBusy())
  {
    // Slicer's CLI logic kills the process at its next look (every 0.1 s).
    this->Current->Node->Cancel();
  }
}

void qSlicerFlowCenterlineCLIRunner::onNodeModified(vtkObject*, unsigned long, void*)
{
  if (!this->Current || this->Current->Finishing)
  {
    return;
  }
  vtkMRMLCommandLineModuleNode* node = this->Current->Node;
  const int status = node->GetStatus();
  if (status == vtkMRMLCommandLineModuleNode::Running)
  {
    const ModuleProcessInformation* info = node->GetModuleDescription().GetProcessInformation();
    emit this->progressChanged(tr("compute"), info->Progress, QString::fromUtf8(info->ProgressMessage));
    return;
  }
  if (!node->IsBusy() && status != vtkMRMLCommandLineModuleNode::Idle)
  {
    // Completed, CompletedWithErrors or Cancelled. The CLI logic is still in
    // the call that set the status: finish once it has returned.
    this->Current->Finishing = true;
    QPointer<qSlicerFlowCenterlineCLIRunner> self(this);
    QTimer::singleShot(0, this, [self]() {
      if (self)
      {
        self->finish();
      }
    });
  }
}

void qSlicerFlowCenterlineCLIRunner::finish()
{
  if (!this->Current)
  {
    return;
  }
  vtkMRMLCommandLineModuleNode* node = this->Current->Node;
  node->RemoveObserver(this->Current->Observer);
  const int status = node->GetStatus();
  QString message;
  if (status == vtkMRMLCommandLineModuleNode::Completed)
  {
    try
    {
      auto result = std::make_shared<qFlowCenterlineRunResult>();
      result->Pipeline.Centerline = fc::ReadCenterlineFolder(this->Current->Folder.path().toStdString());
      result->Pipeline.Measurements =
        fc::ComputeCenterlineMeasurements(result->Pipeline.Centerline, this->Current->Parameters.Measurements);
      this->Result = result;
    }
    catch (const std::exception& e)
    {
      message = tr("The computation ended but its result could not be read: %1").arg(QString::fromUtf8(e.what()));
    }
  }
  else if (status != vtkMRMLCommandLineModuleNode::Cancelled)
  {
    // What the CLI said on stderr (a bad input names the problem there);
    // a crash leaves little or nothing.
    QString said = QString::fromStdString(node->GetErrorText()).trimmed();
    // Slicer's CLI logic heads the text with "<title> standard error:".
    const QString heading = QString::fromStdString(node->GetModuleDescription().GetTitle()) + " standard error:";
    if (said.startsWith(heading))
    {
      said = said.mid(heading.size()).trimmed();
    }
    message = tr("The computation failed (%1 ended with an error; the scene was not changed).").arg(ModuleName);
    if (!said.isEmpty())
    {
      message += "\n" + said.right(2000);
    }
  }
  this->removeTemporaryNodes();
  this->Current.reset();
  if (status == vtkMRMLCommandLineModuleNode::Cancelled)
  {
    emit this->cancelled();
  }
  else if (message.isEmpty())
  {
    emit this->succeeded();
  }
  else
  {
    emit this->failed(message);
  }
  emit this->finished();
}

void qSlicerFlowCenterlineCLIRunner::removeTemporaryNodes()
{
  if (!this->Current)
  {
    return;
  }
  const std::vector<vtkWeakPointer<vtkMRMLNode>> nodes = this->Current->TemporaryNodes;
  this->Current->TemporaryNodes.clear();
  for (vtkMRMLNode* node : nodes)
  {
    vtkMRMLScene* scene = node ? node->GetScene() : nullptr;
    if (!scene)
    {
      continue; // gone with a closed scene
    }
    // The display and storage nodes Slicer made for it go too.
    std::vector<vtkWeakPointer<vtkMRMLNode>> helpers;
    if (auto* displayable = vtkMRMLDisplayableNode::SafeDownCast(node))
    {
      for (int i = 0; i < displayable->GetNumberOfDisplayNodes(); ++i)
      {
        helpers.push_back(displayable->GetNthDisplayNode(i));
      }
    }
    if (auto* storable = vtkMRMLStorableNode::SafeDownCast(node))
    {
      for (int i = 0; i < storable->GetNumberOfStorageNodes(); ++i)
      {
        helpers.push_back(storable->GetNthStorageNode(i));
      }
    }
    for (vtkMRMLNode* helper : helpers)
    {
      if (helper && helper->GetScene() == scene)
      {
        scene->RemoveNode(helper);
      }
    }
    scene->RemoveNode(node);
  }
}
