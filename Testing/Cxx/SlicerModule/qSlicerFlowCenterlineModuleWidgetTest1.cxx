// The module widget in a Slicer application, through its own selectors:
// - Apply with no input says what to select;
// - inputs set in the widgets reach the parameter node, and the node's
//   references show in the widgets;
// - a run in the worker thread fills the output nodes;
// - File > Close Scene (scene->Clear(0)) with every selector set, and during
//   a run, leaves the panel on a fresh parameter node, and a second run works;
// - a scene saved with the parameter node and its outputs, loaded again, puts
//   the panel on the loaded node, and a third run works.
#include "qSlicerFlowCenterlineModuleTesting.h"
#include "qSlicerFlowCenterlineModule.h"
#include <vtkSlicerConfigure.h> // Slicer_BUILD_CLI_SUPPORT
#ifdef Slicer_BUILD_CLI_SUPPORT
#include "qSlicerFlowCenterlineCLIRunner.h"
#endif
#include "qSlicerFlowCenterlineModuleWidget.h"

#include "qFlowCenterlinePanelWidget.h"
#include "qFlowCenterlineParametersWidget.h"
#include "vtkMRMLFlowCenterlineParametersNode.h"

#include "BranchingPhantoms.h"

#include <qMRMLNodeComboBox.h>
#include <qSlicerApplication.h>

#include <vtkMRMLMarkupsFiducialNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLSegmentationNode.h>
#include <vtkMRMLSelectionNode.h>
#include <vtkMRMLStorageNode.h>
#include <vtkMRMLTableNode.h>
#include <vtkSlicerMarkupsLogic.h>

#include <vtkNew.h>

#include <QCheckBox>
#include <QDir>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>

#include <iostream>
#include <string>
#include <vector>

#define FC_WIDGET_CHECK(condition)                                                                 \
  if (!(condition))                                                                               \
  {                                                                                               \
    std::cerr << __FILE__ << ":" << __LINE__ << ": failed: " #condition << std::endl;             \
    return false;                                                                                 \
  }

namespace {

struct Fixture {
  vtkMRMLScene* Scene = nullptr;
  qSlicerFlowCenterlineModuleWidget* Widget = nullptr;
  fc::Phantom Phantom = fc::MakeYBifurcation();

  template <class T>
  T* Child(const char* name) const
  {
    return this->Widget->findChild<T*>(name);
  }
  qMRMLNodeComboBox* Selector(const char* name) const { return this->Child<qMRMLNodeComboBox>(name); }

  vtkMRMLModelNode* AddModel() const
  {
    auto* model = vtkMRMLModelNode::SafeDownCast(this->Scene->AddNewNodeByClass("vtkMRMLModelNode", "Y phantom"));
    model->SetAndObservePolyData(this->Phantom.ClosedSurface);
    return model;
  }
  vtkMRMLMarkupsFiducialNode* AddEndpoints() const
  {
    auto* endpoints = vtkMRMLMarkupsFiducialNode::SafeDownCast(
      this->Scene->AddNewNodeByClass("vtkMRMLMarkupsFiducialNode", "ends"));
    for (size_t i = 0; i < this->Phantom.Endpoints.size(); ++i)
    {
      const Eigen::Vector3d& p = this->Phantom.Endpoints[i];
      endpoints->AddControlPointWorld(vtkVector3d(p.x(), p.y(), p.z()));
      endpoints->SetNthControlPointSelected(static_cast<int>(i), i != 0);
    }
    return endpoints;
  }
};

// Apply, wait, and check the outputs of a successful run.
bool RunAndCheck(Fixture& f, const char* what)
{
  qFlowCenterlinePanelWidget* panel = f.Widget->panel();
  vtkMRMLFlowCenterlineParametersNode* node = f.Widget->parameterNode();
  FC_WIDGET_CHECK(node != nullptr);
  node->SetCheckSelfIntersections(false);
  QSignalSpy finished(panel, SIGNAL(runFinished(bool)));
  panel->applyButton()->click();
  FC_WIDGET_CHECK(panel->isRunning());
  FC_WIDGET_CHECK(finished.wait(240000));
  std::cout << what << ": error '" << panel->errorText().toStdString() << "'" << std::endl;
  FC_WIDGET_CHECK(finished.count() == 1 && finished.at(0).at(0).toBool());
  FC_WIDGET_CHECK(node->GetNumberOfBranchCurveNodes() == 3);
  FC_WIDGET_CHECK(f.Scene->GetNumberOfNodesByClass("vtkMRMLMarkupsCurveNode") == 3);
  FC_WIDGET_CHECK(node->GetCenterlineModelNode() != nullptr);
  FC_WIDGET_CHECK(node->GetCenterlineModelNode()->GetPolyData()->GetNumberOfPoints() > 10);
  FC_WIDGET_CHECK(node->GetMeasurementsTableNode() != nullptr);
  FC_WIDGET_CHECK(panel->branchTable()->rowCount() == 3);
  // The selectors show what the run wrote.
  FC_WIDGET_CHECK(f.Selector("CenterlineModelSelector")->currentNode() == node->GetCenterlineModelNode());
  FC_WIDGET_CHECK(f.Selector("MeasurementsTableSelector")->currentNode() == node->GetMeasurementsTableNode());
  return true;
}

// Model and endpoints chosen in the selectors, as a user does.
bool SelectInputsInWidgets(Fixture& f)
{
  vtkMRMLModelNode* model = f.AddModel();
  vtkMRMLMarkupsFiducialNode* endpoints = f.AddEndpoints();
  vtkMRMLFlowCenterlineParametersNode* node = f.Widget->parameterNode();
  FC_WIDGET_CHECK(node != nullptr);
  f.Selector("InputSelector")->setCurrentNode(model);
  f.Selector("EndpointsSelector")->setCurrentNode(endpoints);
  // Widget to node.
  FC_WIDGET_CHECK(node->GetInputNode() == model);
  FC_WIDGET_CHECK(node->GetEndpointsNode() == endpoints);
  return true;
}

bool TestWidgetAndNodeAgree(Fixture& f)
{
  vtkMRMLFlowCenterlineParametersNode* node = f.Widget->parameterNode();
  // Node to widget.
  auto* table = vtkMRMLTableNode::SafeDownCast(f.Scene->AddNewNodeByClass("vtkMRMLTableNode", "my table"));
  node->SetMeasurementsTableNodeID(table->GetID());
  FC_WIDGET_CHECK(f.Selector("MeasurementsTableSelector")->currentNode() == table);
  node->SetCreateFlowModel(true);
  FC_WIDGET_CHECK(f.Child<QCheckBox>("FlowModelCheckBox")->isChecked());
  FC_WIDGET_CHECK(f.Selector("FlowModelSelector")->isEnabled());
  node->SetNumberOfLevels(33);
  FC_WIDGET_CHECK(f.Widget->panel()->parametersWidget()->parameters().Centerline.NumberOfLevels == 33);
  node->SetNumberOfLevels(0);
  // Widget to node.
  f.Child<QCheckBox>("FlowModelCheckBox")->setChecked(false);
  FC_WIDGET_CHECK(!node->GetCreateFlowModel());
  f.Child<QCheckBox>("FlowModelCheckBox")->setChecked(true);
  fc::PipelineParameters parameters = f.Widget->panel()->parametersWidget()->parameters();
  parameters.Centerline.Tree.LinkRadiusFactor = 1.7;
  f.Widget->panel()->parametersWidget()->setParameters(parameters);
  f.Widget->panel()->parametersWidget()->parametersChanged();
  FC_WIDGET_CHECK(node->GetLinkRadiusFactor() == 1.7);
  node->SetLinkRadiusFactor(fc::PipelineParameters().Centerline.Tree.LinkRadiusFactor);
  return true;
}

// A segmentation in the input selector: the segment selector appears and
// its segment reaches the node.
bool TestSegmentationInput(Fixture& f)
{
  auto* segmentation = vtkMRMLSegmentationNode::SafeDownCast(
    f.Scene->AddNewNodeByClass("vtkMRMLSegmentationNode", "Y segmentation"));
  segmentation->CreateDefaultDisplayNodes();
  const std::string segmentId =
    segmentation->AddSegmentFromClosedSurfaceRepresentation(f.Phantom.ClosedSurface, "lumen");
  vtkMRMLNode* previous = f.Widget->parameterNode()->GetInputNode();
  f.Selector("InputSelector")->setCurrentNode(segmentation);
  FC_WIDGET_CHECK(f.Widget->parameterNode()->GetInputNode() == segmentation);
  FC_WIDGET_CHECK(f.Widget->parameterNode()->GetInputSegmentID() == segmentId);
  FC_WIDGET_CHECK(f.Child<QWidget>("SegmentSelector")->isVisibleTo(f.Widget));
  f.Selector("InputSelector")->setCurrentNode(previous);
  FC_WIDGET_CHECK(f.Widget->parameterNode()->GetInputNode() == previous);
  return true;
}

// File > Close Scene: what Slicer's "close scene" calls.
bool CloseSceneAndCheck(Fixture& f, vtkMRMLFlowCenterlineParametersNode* before)
{
  f.Scene->Clear(0);
  vtkMRMLFlowCenterlineParametersNode* node = f.Widget->parameterNode();
  FC_WIDGET_CHECK(node != nullptr); // the module is shown: a node for the new scene
  FC_WIDGET_CHECK(f.Scene->IsNodePresent(node));
  FC_WIDGET_CHECK(node == before || before == nullptr || !f.Scene->IsNodePresent(before));
  FC_WIDGET_CHECK(node->GetInputNode() == nullptr);
  FC_WIDGET_CHECK(node->GetEndpointsNode() == nullptr);
  FC_WIDGET_CHECK(node->GetNumberOfBranchCurveNodes() == 0);
  for (const char* name : { "InputSelector", "EndpointsSelector", "CenterlineModelSelector",
         "MeasurementsTableSelector", "FlowModelSelector" })
  {
    FC_WIDGET_CHECK(f.Selector(name)->currentNode() == nullptr);
  }
  FC_WIDGET_CHECK(!f.Widget->panel()->hasResult());
  FC_WIDGET_CHECK(f.Widget->isEnabled());
  return true;
}

// Every storable node written beside the .mrml, as Slicer's Save does.
bool SaveScene(vtkMRMLScene* scene, const QString& folder, std::string& sceneFile)
{
  std::vector<vtkMRMLNode*> nodes;
  scene->GetNodesByClass("vtkMRMLStorableNode", nodes);
  for (vtkMRMLNode* node : nodes)
  {
    auto* storable = vtkMRMLStorableNode::SafeDownCast(node);
    if (!storable->GetSaveWithScene() || storable->GetHideFromEditors())
    {
      continue;
    }
    storable->AddDefaultStorageNode();
    vtkMRMLStorageNode* storage = storable->GetStorageNode();
    FC_WIDGET_CHECK(storage != nullptr);
    const QString path = QDir(folder).filePath(
      QString("%1.%2").arg(storable->GetID()).arg(QString::fromStdString(storage->GetDefaultWriteFileExtension())));
    storage->SetFileName(path.toStdString().c_str());
    FC_WIDGET_CHECK(storage->WriteData(storable) == 1);
  }
  sceneFile = QDir(folder).filePath("scene.mrml").toStdString();
  scene->SetRootDirectory(folder.toStdString().c_str());
  FC_WIDGET_CHECK(scene->Commit(sceneFile.c_str()) == 1);
  return true;
}

bool Test(Fixture& f)
{
  qFlowCenterlinePanelWidget* panel = f.Widget->panel();
  FC_WIDGET_CHECK(panel->inputFromHost());

  // Nothing selected: the panel says what to select and does not start.
  panel->applyButton()->click();
  FC_WIDGET_CHECK(!panel->isRunning());
  std::cout << "without input: " << panel->errorText().toStdString() << std::endl;
  FC_WIDGET_CHECK(panel->errorText().contains("input"));

  FC_WIDGET_CHECK(SelectInputsInWidgets(f));
  FC_WIDGET_CHECK(TestWidgetAndNodeAgree(f));
  FC_WIDGET_CHECK(TestSegmentationInput(f));
  FC_WIDGET_CHECK(RunAndCheck(f, "first run"));
  FC_WIDGET_CHECK(f.Widget->parameterNode()->GetFlowModelNode() != nullptr);
  FC_WIDGET_CHECK(f.Selector("FlowModelSelector")->currentNode() == f.Widget->parameterNode()->GetFlowModelNode());

  // Close Scene with every selector set (the crash of issue 17, point 6).
  FC_WIDGET_CHECK(CloseSceneAndCheck(f, f.Widget->parameterNode()));
  FC_WIDGET_CHECK(SelectInputsInWidgets(f));
  FC_WIDGET_CHECK(RunAndCheck(f, "run after Close Scene"));

  // Close Scene during a run: the run ends, nothing lands in the new scene.
  {
    QSignalSpy finished(panel, SIGNAL(runFinished(bool)));
    panel->applyButton()->click();
    FC_WIDGET_CHECK(panel->isRunning());
    FC_WIDGET_CHECK(CloseSceneAndCheck(f, f.Widget->parameterNode()));
    FC_WIDGET_CHECK(finished.count() == 1 || finished.wait(60000));
    FC_WIDGET_CHECK(!panel->isRunning());
    FC_WIDGET_CHECK(f.Scene->GetNumberOfNodesByClass("vtkMRMLMarkupsCurveNode") == 0);
    FC_WIDGET_CHECK(f.Scene->GetNumberOfNodesByClass("vtkMRMLModelNode") == 0);
  }

  // Save a scene with the parameter node and its outputs; load it again.
  FC_WIDGET_CHECK(SelectInputsInWidgets(f));
  FC_WIDGET_CHECK(RunAndCheck(f, "run before saving"));
  f.Widget->parameterNode()->SetNumberOfLevels(41); // a parameter to find again
  QTemporaryDir folder;
  FC_WIDGET_CHECK(folder.isValid());
  std::string sceneFile;
  FC_WIDGET_CHECK(SaveScene(f.Scene, folder.path(), sceneFile));
  FC_WIDGET_CHECK(CloseSceneAndCheck(f, f.Widget->parameterNode()));
  f.Scene->SetURL(sceneFile.c_str());
  FC_WIDGET_CHECK(f.Scene->Import() == 1); // File > Load Scene into the closed scene
  FC_WIDGET_CHECK(f.Scene->GetNumberOfNodesByClass("vtkMRMLFlowCenterlineParametersNode") == 1);
  vtkMRMLFlowCenterlineParametersNode* loaded = f.Widget->parameterNode();
  FC_WIDGET_CHECK(loaded != nullptr && f.Scene->IsNodePresent(loaded));
  FC_WIDGET_CHECK(loaded->GetNumberOfLevels() == 41);
  FC_WIDGET_CHECK(loaded->GetInputNode() != nullptr);
  FC_WIDGET_CHECK(std::string(loaded->GetInputNode()->GetName()) == "Y phantom");
  FC_WIDGET_CHECK(loaded->GetEndpointsNode() != nullptr);
  FC_WIDGET_CHECK(loaded->GetEndpointsNode()->GetNumberOfControlPoints() == 3);
  FC_WIDGET_CHECK(loaded->GetNumberOfBranchCurveNodes() == 3);
  FC_WIDGET_CHECK(f.Selector("InputSelector")->currentNode() == loaded->GetInputNode());
  FC_WIDGET_CHECK(f.Selector("EndpointsSelector")->currentNode() == loaded->GetEndpointsNode());
  FC_WIDGET_CHECK(f.Selector("CenterlineModelSelector")->currentNode() == loaded->GetCenterlineModelNode());
  FC_WIDGET_CHECK(panel->parametersWidget()->parameters().Centerline.NumberOfLevels == 41);
  loaded->SetNumberOfLevels(0);
  FC_WIDGET_CHECK(RunAndCheck(f, "run on the loaded scene"));

  // Leaving and entering the module keeps the node.
  f.Widget->exit();
  f.Widget->enter();
  FC_WIDGET_CHECK(f.Widget->parameterNode() == loaded);
  return true;
}

} // namespace

int qSlicerFlowCenterlineModuleWidgetTest1(int argc, char* argv[])
{
  qSlicerApplication app(argc, argv);
  // argv[1]: FlowCenterlineCLI, which Apply runs when Slicer has CLI support.
  qSlicerFlowCenterlineModuleTesting module(app, argc >= 2 ? argv[1] : nullptr);
  if (!module.Widget)
  {
    return EXIT_FAILURE;
  }
  Fixture f;
  f.Scene = module.Scene;
  f.Widget = module.Widget;
  return Test(f) ? EXIT_SUCCESS : EXIT_FAILURE;
}
