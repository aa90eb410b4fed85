#include "qSlicerFlowCenterlineModuleWidget.h"
#include "qSlicerFlowCenterlineModule.h"

#include "qFlowCenterlinePanelWidget.h"
#include "qFlowCenterlineParametersWidget.h"
#include "vtkMRMLFlowCenterlineParametersNode.h"
#include "vtkSlicerFlowCenterlineLogic.h"

#include "Errors.h"

#include <vtkSlicerConfigure.h> // Slicer_BUILD_CLI_SUPPORT
#ifdef Slicer_BUILD_CLI_SUPPORT
#include "qSlicerFlowCenterlineCLIRunner.h"
#endif

#include <qMRMLNodeComboBox.h>
#include <qMRMLSegmentSelectorWidget.h>
#include <qSlicerMarkupsPlaceWidget.h>

#include <ctkCollapsibleButton.h>

#include <vtkMRMLMarkupsFiducialNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLSegmentationNode.h>
#include <vtkMRMLTableNode.h>

#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkWeakPointer.h>

#include <QCheckBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

class qSlicerFlowCenterlineModuleWidgetPrivate
{
public:
  vtkSlicerFlowCenterlineLogic* logic(qSlicerFlowCenterlineModuleWidget* q) const
  {
    return vtkSlicerFlowCenterlineLogic::SafeDownCast(q->logic());
  }

  // Weak: the scene owns the node and may delete it (Close Scene) before
  // the selectors tell us their nodes are gone.
  vtkWeakPointer<vtkMRMLFlowCenterlineParametersNode> ParameterNode;
  // The node the running job was started from; its result goes there only.
  vtkWeakPointer<vtkMRMLFlowCenterlineParametersNode> RunParameterNode;
  qMRMLNodeComboBox* InputSelector = nullptr;
  QLabel* SegmentLabel = nullptr;
  qMRMLSegmentSelectorWidget* SegmentSelector = nullptr;
  qMRMLNodeComboBox* EndpointsSelector = nullptr;
  qSlicerMarkupsPlaceWidget* PlaceWidget = nullptr;
  qMRMLNodeComboBox* CenterlineModelSelector = nullptr;
  qMRMLNodeComboBox* TableSelector = nullptr;
  QCheckBox* FlowModelCheckBox = nullptr;
  qMRMLNodeComboBox* FlowModelSelector = nullptr;
  qFlowCenterlinePanelWidget* Panel = nullptr;
#ifdef Slicer_BUILD_CLI_SUPPORT
  // Apply runs the FlowCenterlineCLI process through Slicer's CLI logic.
  qSlicerFlowCenterlineCLIRunner* CLIRunner = nullptr;
#endif
  bool Updating = false;
};

namespace {
qMRMLNodeComboBox* NodeSelector(const QStringList& types, const QString& toolTip, bool addEnabled)
{
  auto* selector = new qMRMLNodeComboBox;
  selector->setNodeTypes(types);
  selector->setNoneEnabled(true);
  selector->setAddEnabled(addEnabled);
  selector->setRemoveEnabled(false);
  selector->setRenameEnabled(addEnabled);
  selector->setShowChildNodeTypes(false);
  selector->setToolTip(toolTip);
  return selector;
}
} // namespace

qSlicerFlowCenterlineModuleWidget::qSlicerFlowCenterlineModuleWidget(QWidget* parent)
  : Superclass(parent)
  , d_ptr(new qSlicerFlowCenterlineModuleWidgetPrivate)
{
}

qSlicerFlowCenterlineModuleWidget::~qSlicerFlowCenterlineModuleWidget() = default;

void qSlicerFlowCenterlineModuleWidget::setup()
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  auto* layout = new QVBoxLayout(this);

  auto* inputs = new ctkCollapsibleButton(tr("Inputs"));
  auto* inputForm = new QFormLayout(inputs);
  d->InputSelector = NodeSelector({ "vtkMRMLModelNode", "vtkMRMLSegmentationNode" },
    tr("The vessel: a closed or open-ended surface model, or a segmentation (then choose the segment)."), false);
  inputForm->addRow(tr("Vessel:"), d->InputSelector);
  d->SegmentSelector = new qMRMLSegmentSelectorWidget;
  d->SegmentSelector->setSegmentationNodeSelectorVisible(false);
  d->SegmentSelector->setNoneEnabled(false);
  d->SegmentSelector->setToolTip(tr("The segment that is the vessel lumen; its closed surface is used."));
  d->SegmentLabel = new QLabel(tr("Segment:"));
  inputForm->addRow(d->SegmentLabel, d->SegmentSelector);
  d->EndpointsSelector = NodeSelector({ "vtkMRMLMarkupsFiducialNode" },
    tr("Points at the vessel ends: the unselected point is the inlet, the selected points are the outlets "
       "(as in SlicerVMTK's Extract Centerline)."),
    true);
  d->EndpointsSelector->setBaseName(tr("Endpoints"));
  inputForm->addRow(tr("Endpoints:"), d->EndpointsSelector);
  d->PlaceWidget = new qSlicerMarkupsPlaceWidget;
  d->PlaceWidget->setPlaceMultipleMarkups(qSlicerMarkupsPlaceWidget::ForcePlaceMultipleMarkups);
  d->PlaceWidget->setToolTip(tr("Click to place points on the vessel ends. Unselect the inlet point "
                                "(right-click > Unselect, or in the Markups module)."));
  inputForm->addRow(QString(), d->PlaceWidget);
  layout->addWidget(inputs);

  auto* outputs = new ctkCollapsibleButton(tr("Outputs"));
  auto* outputForm = new QFormLayout(outputs);
  d->CenterlineModelSelector = NodeSelector({ "vtkMRMLModelNode" },
    tr("One polyline per branch segment with Radius, Pressure and Abscissa per point (created when none)."), true);
  d->CenterlineModelSelector->setNoneDisplay(tr("Create new model"));
  outputForm->addRow(tr("Centerline model:"), d->CenterlineModelSelector);
  d->TableSelector = NodeSelector({ "vtkMRMLTableNode" },
    tr("Per branch: length, tortuosity, curvature, torsion and radii (created when none)."), true);
  d->TableSelector->setNoneDisplay(tr("Create new table"));
  outputForm->addRow(tr("Measurements:"), d->TableSelector);
  d->FlowModelCheckBox = new QCheckBox(tr("Flow field"));
  d->FlowModelCheckBox->setToolTip(tr("Also keep the tetrahedral mesh with pressure (Pa) and velocity (mm/s), "
                                      "for colouring; hidden until shown in the Models module."));
  d->FlowModelSelector = NodeSelector({ "vtkMRMLModelNode" }, d->FlowModelCheckBox->toolTip(), true);
  d->FlowModelSelector->setNoneDisplay(tr("Create new model"));
  d->FlowModelSelector->setEnabled(false);
  outputForm->addRow(d->FlowModelCheckBox, d->FlowModelSelector);
  layout->addWidget(outputs);

  d->Panel = new qFlowCenterlinePanelWidget;
  d->Panel->setInputFromHost(true);
  d->Panel->runner()->setMessagePointFrame(fc::MessagePointFrame::SlicerRas); // Slicer's views show RAS
  // Names for scripts and tests (slicer.util.findChild).
  d->InputSelector->setObjectName("InputSelector");
  d->SegmentSelector->setObjectName("SegmentSelector");
  d->EndpointsSelector->setObjectName("EndpointsSelector");
  d->PlaceWidget->setObjectName("EndpointsPlaceWidget");
  d->CenterlineModelSelector->setObjectName("CenterlineModelSelector");
  d->TableSelector->setObjectName("MeasurementsTableSelector");
  d->FlowModelCheckBox->setObjectName("FlowModelCheckBox");
  d->FlowModelSelector->setObjectName("FlowModelSelector");
  d->Panel->setObjectName("FlowCenterlinePanel");
  if (this->module())
  {
    // TetGen in its own process: a TetGen crash fails the run, not Slicer.
    d->Panel->runner()->setTetGenExecutable(qSlicerFlowCenterlineModule::FindTetGenExecutable(this->module()->path()));
  }
  layout->addWidget(d->Panel);
#ifdef Slicer_BUILD_CLI_SUPPORT
  d->CLIRunner = new qSlicerFlowCenterlineCLIRunner(this);
  d->CLIRunner->setObjectName("FlowCenterlineCLIRunner");
  if (this->module())
  {
    d->CLIRunner->setExecutable(qSlicerFlowCenterlineCLIRunner::findExecutable(this->module()->path()));
  }
  d->CLIRunner->setMRMLScene(this->mrmlScene());
  d->Panel->setJobRunner(d->CLIRunner);
#endif

  for (qMRMLNodeComboBox* selector : { d->InputSelector, d->EndpointsSelector, d->CenterlineModelSelector,
         d->TableSelector, d->FlowModelSelector })
  {
    connect(this, SIGNAL(mrmlSceneChanged(vtkMRMLScene*)), selector, SLOT(setMRMLScene(vtkMRMLScene*)));
  }
  connect(this, SIGNAL(mrmlSceneChanged(vtkMRMLScene*)), d->SegmentSelector, SLOT(setMRMLScene(vtkMRMLScene*)));
  connect(this, SIGNAL(mrmlSceneChanged(vtkMRMLScene*)), d->PlaceWidget, SLOT(setMRMLScene(vtkMRMLScene*)));
  connect(d->InputSelector, SIGNAL(currentNodeChanged(vtkMRMLNode*)), this, SLOT(onInputNodeChanged(vtkMRMLNode*)));
  connect(d->SegmentSelector, SIGNAL(currentSegmentChanged(QString)), this, SLOT(onSegmentChanged(QString)));
  connect(d->EndpointsSelector, SIGNAL(currentNodeChanged(vtkMRMLNode*)), this,
    SLOT(onEndpointsNodeChanged(vtkMRMLNode*)));
  for (qMRMLNodeComboBox* selector : { d->CenterlineModelSelector, d->TableSelector, d->FlowModelSelector })
  {
    connect(selector, SIGNAL(currentNodeChanged(vtkMRMLNode*)), this, SLOT(onOutputNodeChanged()));
  }
  connect(d->FlowModelCheckBox, SIGNAL(toggled(bool)), this, SLOT(onOutputNodeChanged()));
  connect(d->Panel->parametersWidget(), SIGNAL(parametersChanged()), this, SLOT(onParametersChanged()));
  connect(d->Panel, SIGNAL(aboutToApply()), this, SLOT(onAboutToApply()));
  connect(d->Panel, SIGNAL(runStarted()), this, SLOT(onRunStarted()));
  connect(d->Panel, SIGNAL(runFinished(bool)), this, SLOT(onRunFinished(bool)));

  this->Superclass::setup();
}

vtkMRMLFlowCenterlineParametersNode* qSlicerFlowCenterlineModuleWidget::parameterNode() const
{
  Q_D(const qSlicerFlowCenterlineModuleWidget);
  return d->ParameterNode;
}

qFlowCenterlinePanelWidget* qSlicerFlowCenterlineModuleWidget::panel() const
{
  Q_D(const qSlicerFlowCenterlineModuleWidget);
  return d->Panel;
}

void qSlicerFlowCenterlineModuleWidget::enter()
{
  this->selectSceneParameterNode(true);
  this->Superclass::enter();
}

void qSlicerFlowCenterlineModuleWidget::exit()
{
  this->Superclass::exit();
}

qFlowCenterlineRunner* qSlicerFlowCenterlineModuleWidget::cliRunner() const
{
#ifdef Slicer_BUILD_CLI_SUPPORT
  Q_D(const qSlicerFlowCenterlineModuleWidget);
  return d->CLIRunner;
#else
  return nullptr;
#endif
}

void qSlicerFlowCenterlineModuleWidget::setMRMLScene(vtkMRMLScene* scene)
{
  this->Superclass::setMRMLScene(scene);
#ifdef Slicer_BUILD_CLI_SUPPORT
  Q_D(qSlicerFlowCenterlineModuleWidget);
  if (d->CLIRunner)
  {
    d->CLIRunner->setMRMLScene(scene);
  }
#endif
  this->qvtkReconnect(scene, vtkMRMLScene::StartCloseEvent, this, SLOT(onSceneStartClose()));
  this->qvtkReconnect(scene, vtkMRMLScene::EndCloseEvent, this, SLOT(onSceneEndClose()));
  this->qvtkReconnect(scene, vtkMRMLScene::EndImportEvent, this, SLOT(onSceneEndImport()));
  this->qvtkReconnect(scene, vtkMRMLScene::EndRestoreEvent, this, SLOT(onSceneEndImport()));
  this->qvtkReconnect(scene, vtkMRMLScene::NodeRemovedEvent, this, SLOT(onNodeRemoved(vtkObject*, vtkObject*)));
  this->selectSceneParameterNode(true);
}

void qSlicerFlowCenterlineModuleWidget::selectSceneParameterNode(bool create)
{
  vtkMRMLScene* scene = this->mrmlScene();
  vtkMRMLNode* node = nullptr;
  if (scene)
  {
    // The last one: a scene imported from a file adds its node after ours.
    std::vector<vtkMRMLNode*> nodes;
    scene->GetNodesByClass("vtkMRMLFlowCenterlineParametersNode", nodes);
    node = nodes.empty() ? nullptr : nodes.back();
    if (!node && create)
    {
      if (!scene->IsNodeClassRegistered("vtkMRMLFlowCenterlineParametersNode"))
      {
        vtkNew<vtkMRMLFlowCenterlineParametersNode> nodeClass; // the logic registers it, if it has this scene
        scene->RegisterNodeClass(nodeClass);
      }
      // A singleton, as Slicer's scripted modules keep theirs: Close Scene
      // resets it instead of deleting it, and a scene loaded from a file
      // copies its saved parameters into it.
      vtkNew<vtkMRMLFlowCenterlineParametersNode> newNode;
      newNode->SetName("FlowCenterline");
      newNode->SetSingletonTag("FlowCenterline");
      node = scene->AddNode(newNode);
    }
  }
  this->setParameterNode(node);
}

void qSlicerFlowCenterlineModuleWidget::onSceneStartClose()
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  // A result computed from the closed scene's nodes has nowhere to go.
  d->Panel->cancel();
  d->RunParameterNode = nullptr;
  this->setParameterNode(nullptr);
}

void qSlicerFlowCenterlineModuleWidget::onSceneEndClose()
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  d->Panel->clearResult();
  // A new empty scene: a parameter node when the panel is shown, else on enter().
  this->selectSceneParameterNode(this->isEntered());
}

void qSlicerFlowCenterlineModuleWidget::onSceneEndImport()
{
  this->selectSceneParameterNode(this->isEntered());
}

void qSlicerFlowCenterlineModuleWidget::onNodeRemoved(vtkObject* /*scene*/, vtkObject* node)
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  if (node && node == d->ParameterNode.GetPointer())
  {
    this->setParameterNode(nullptr);
    vtkMRMLScene* scene = this->mrmlScene();
    if (scene && !scene->IsClosing() && !scene->IsBatchProcessing())
    {
      this->selectSceneParameterNode(this->isEntered());
    }
  }
}

void qSlicerFlowCenterlineModuleWidget::setParameterNode(vtkMRMLNode* node)
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  auto* parameterNode = vtkMRMLFlowCenterlineParametersNode::SafeDownCast(node);
  this->qvtkReconnect(d->ParameterNode, parameterNode, vtkCommand::ModifiedEvent, this, SLOT(updateWidgetFromMRML()));
  d->ParameterNode = parameterNode;
  this->updateWidgetFromMRML();
}

void qSlicerFlowCenterlineModuleWidget::updateWidgetFromMRML()
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  vtkMRMLFlowCenterlineParametersNode* node = d->ParameterNode;
  this->setEnabled(node != nullptr);
  if (!node && !d->Updating)
  {
    // No node: the selectors show nothing rather than the closed scene's nodes.
    d->Updating = true;
    for (qMRMLNodeComboBox* selector : { d->InputSelector, d->EndpointsSelector, d->CenterlineModelSelector,
           d->TableSelector, d->FlowModelSelector })
    {
      selector->setCurrentNode(nullptr);
    }
    d->PlaceWidget->setCurrentNode(nullptr);
    d->Updating = false;
    return;
  }
  if (!node || d->Updating)
  {
    return;
  }
  d->Updating = true;
  d->InputSelector->setCurrentNode(node->GetInputNode());
  auto* segmentation = vtkMRMLSegmentationNode::SafeDownCast(node->GetInputNode());
  d->SegmentSelector->setCurrentNode(segmentation);
  d->SegmentSelector->setVisible(segmentation != nullptr);
  d->SegmentLabel->setVisible(segmentation != nullptr);
  if (segmentation && !node->GetInputSegmentID().empty())
  {
    d->SegmentSelector->setCurrentSegmentID(QString::fromStdString(node->GetInputSegmentID()));
  }
  d->EndpointsSelector->setCurrentNode(node->GetEndpointsNode());
  d->PlaceWidget->setCurrentNode(node->GetEndpointsNode());
  d->PlaceWidget->setEnabled(node->GetEndpointsNode() != nullptr);
  d->CenterlineModelSelector->setCurrentNode(node->GetCenterlineModelNode());
  d->TableSelector->setCurrentNode(node->GetMeasurementsTableNode());
  d->FlowModelCheckBox->setChecked(node->GetCreateFlowModel());
  d->FlowModelSelector->setEnabled(node->GetCreateFlowModel());
  d->FlowModelSelector->setCurrentNode(node->GetFlowModelNode());
  {
    QSignalBlocker blocker(d->Panel->parametersWidget());
    d->Panel->parametersWidget()->setParameters(vtkSlicerFlowCenterlineLogic::GetPipelineParameters(node));
  }
  d->Updating = false;
}

void qSlicerFlowCenterlineModuleWidget::onInputNodeChanged(vtkMRMLNode* node)
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  if (!d->ParameterNode || d->Updating)
  {
    return;
  }
  MRMLNodeModifyBlocker blocker(d->ParameterNode);
  d->ParameterNode->SetInputNodeID(node ? node->GetID() : nullptr);
  auto* segmentation = vtkMRMLSegmentationNode::SafeDownCast(node);
  d->SegmentSelector->setCurrentNode(segmentation);
  d->ParameterNode->SetInputSegmentID(segmentation ? d->SegmentSelector->currentSegmentID().toStdString() : "");
}

void qSlicerFlowCenterlineModuleWidget::onSegmentChanged(const QString& segmentId)
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  if (d->ParameterNode && !d->Updating)
  {
    d->ParameterNode->SetInputSegmentID(segmentId.toStdString());
  }
}

void qSlicerFlowCenterlineModuleWidget::onEndpointsNodeChanged(vtkMRMLNode* node)
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  if (d->ParameterNode && !d->Updating)
  {
    d->ParameterNode->SetEndpointsNodeID(node ? node->GetID() : nullptr);
  }
}

void qSlicerFlowCenterlineModuleWidget::onOutputNodeChanged()
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  if (!d->ParameterNode || d->Updating)
  {
    return;
  }
  MRMLNodeModifyBlocker blocker(d->ParameterNode);
  vtkMRMLNode* model = d->CenterlineModelSelector->currentNode();
  vtkMRMLNode* table = d->TableSelector->currentNode();
  vtkMRMLNode* flow = d->FlowModelSelector->currentNode();
  d->ParameterNode->SetCenterlineModelNodeID(model ? model->GetID() : nullptr);
  d->ParameterNode->SetMeasurementsTableNodeID(table ? table->GetID() : nullptr);
  d->ParameterNode->SetCreateFlowModel(d->FlowModelCheckBox->isChecked());
  d->ParameterNode->SetFlowModelNodeID(flow ? flow->GetID() : nullptr);
}

void qSlicerFlowCenterlineModuleWidget::onParametersChanged()
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  if (d->ParameterNode && !d->Updating)
  {
    vtkSlicerFlowCenterlineLogic::SetPipelineParameters(d->ParameterNode, d->Panel->parametersWidget()->parameters());
  }
}

void qSlicerFlowCenterlineModuleWidget::onAboutToApply()
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  if (!d->ParameterNode)
  {
    d->Panel->showError(tr("The module has no parameter node: open the module again."));
    return;
  }
  this->onParametersChanged();
#ifdef Slicer_BUILD_CLI_SUPPORT
  // The flow field (the tetrahedral mesh with pressure and velocity) is not
  // among the CLI's outputs: a run that keeps it computes in Slicer's process
  // (TetGen still in its helper process).
  d->Panel->setJobRunner(d->ParameterNode->GetCreateFlowModel() ? nullptr : d->CLIRunner);
#endif
  const fc::ScopedMessagePointFrame messageFrame(fc::MessagePointFrame::SlicerRas);
  try
  {
    vtkSlicerFlowCenterlineLogic::PipelineInput input = vtkSlicerFlowCenterlineLogic::PrepareInput(d->ParameterNode);
    vtkMRMLNode* inputNode = d->ParameterNode->GetInputNode();
    d->Panel->setSurface(input.Surface, QString::fromUtf8(inputNode->GetName() ? inputNode->GetName() : ""));
    d->Panel->setEndpoints(input.Parameters.Endpoints);
  }
  catch (const std::exception& e)
  {
    d->Panel->showError(QString::fromUtf8(e.what()));
  }
}

void qSlicerFlowCenterlineModuleWidget::onRunStarted()
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  d->RunParameterNode = d->ParameterNode;
}

void qSlicerFlowCenterlineModuleWidget::onRunFinished(bool ok)
{
  Q_D(qSlicerFlowCenterlineModuleWidget);
  vtkSlicerFlowCenterlineLogic* logic = d->logic(this);
  vtkMRMLFlowCenterlineParametersNode* node = d->RunParameterNode;
  d->RunParameterNode = nullptr;
  if (!ok || !logic || !node || node != d->ParameterNode.GetPointer() || !d->Panel->result())
  {
    return; // failed, cancelled, or the scene it ran on was closed meanwhile
  }
  try
  {
    logic->ApplyResult(node, d->Panel->result()->Pipeline);
  }
  catch (const std::exception& e)
  {
    d->Panel->showError(tr("The centerline was computed but could not be added to the scene: %1")
                          .arg(QString::fromUtf8(e.what())));
  }
}
