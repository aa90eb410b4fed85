// The module's Apply through Slicer's CLI logic (built only when Slicer has
// CLI support): argv[1] is the FlowCenterlineCLI executable.
// - a run computes in the FlowCenterlineCLI process and fills the outputs
//   (model, curves under the subject hierarchy, table) as an in-process run;
//   its temporary nodes are gone afterwards and the CLI node is Completed;
// - a CLI that aborts (FLOWCENTERLINE_CLI_TEST_FAULT=abort) fails the run with
//   an error in the panel and leaves the scene as it was;
// - Cancel during a run that would never end (=hang) ends the process: the
//   CLI node is Cancelled, the process is gone, the scene is as it was;
// - a run after both works.
#include "qSlicerFlowCenterlineCLIRunner.h"
#include "qSlicerFlowCenterlineModuleTesting.h"
#include "qSlicerFlowCenterlineModule.h"
#include "qSlicerFlowCenterlineModuleWidget.h"

#include "qFlowCenterlinePanelWidget.h"
#include "vtkMRMLFlowCenterlineParametersNode.h"

#include "BranchingPhantoms.h"

#include <qMRMLNodeComboBox.h>
#include <qSlicerApplication.h>

#include <vtkMRMLCommandLineModuleNode.h>
#include <vtkMRMLDisplayNode.h>
#include <vtkMRMLDisplayableNode.h>
#include <vtkMRMLMarkupsCurveNode.h>
#include <vtkMRMLMarkupsFiducialNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLSelectionNode.h>
#include <vtkMRMLSubjectHierarchyNode.h>
#include <vtkMRMLTableNode.h>
#include <vtkSlicerMarkupsLogic.h>
#include <vtkTestingOutputWindow.h>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <QDir>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#define FC_CLI_CHECK(condition)                                                                    \
  if (!(condition))                                                                               \
  {                                                                                               \
    std::cerr << __FILE__ << ":" << __LINE__ << ": failed: " #condition << std::endl;             \
    return false;                                                                                 \
  }

namespace {

// Wall-clock bound for a job to end on this shared machine: a test failure
// when exceeded, never a measurement.
const int JobBoundMs = 240000;

struct Fixture {
  vtkMRMLScene* Scene = nullptr;
  qSlicerFlowCenterlineModuleWidget* Widget = nullptr;
  qSlicerFlowCenterlineCLIRunner* Runner = nullptr;
  fc::Phantom Phantom = fc::MakeYBifurcation();
};

// What a failed or cancelled run must leave untouched.
struct SceneState {
  std::vector<std::string> NodeIds;
  vtkPolyData* CenterlinePolyData = nullptr;
  vtkMTimeType CenterlineMTime = 0;
  int Curves = 0;
  int SubjectHierarchyItems = 0;
  vtkIdType TableRows = 0;

  static SceneState Of(const Fixture& f)
  {
    SceneState state;
    for (int i = 0; i < f.Scene->GetNumberOfNodes(); ++i)
    {
      state.NodeIds.emplace_back(f.Scene->GetNthNode(i)->GetID());
    }
    vtkMRMLFlowCenterlineParametersNode* node = f.Widget->parameterNode();
    if (vtkMRMLModelNode* model = node->GetCenterlineModelNode())
    {
      state.CenterlinePolyData = model->GetPolyData();
      state.CenterlineMTime = model->GetPolyData() ? model->GetPolyData()->GetMTime() : 0;
    }
    state.Curves = node->GetNumberOfBranchCurveNodes();
    if (vtkMRMLSubjectHierarchyNode* hierarchy = vtkMRMLSubjectHierarchyNode::GetSubjectHierarchyNode(f.Scene))
    {
      state.SubjectHierarchyItems = hierarchy->GetNumberOfItems();
    }
    if (vtkMRMLTableNode* table = node->GetMeasurementsTableNode())
    {
      state.TableRows = table->GetNumberOfRows();
    }
    return state;
  }
  bool operator==(const SceneState& other) const
  {
    return this->NodeIds == other.NodeIds && this->CenterlinePolyData == other.CenterlinePolyData &&
      this->CenterlineMTime == other.CenterlineMTime && this->Curves == other.Curves &&
      this->SubjectHierarchyItems == other.SubjectHierarchyItems && this->TableRows == other.TableRows;
  }
};

bool SelectInputs(Fixture& f)
{
  auto* model = vtkMRMLModelNode::SafeDownCast(f.Scene->AddNewNodeByClass("vtkMRMLModelNode", "Y phantom"));
  model->SetAndObservePolyData(f.Phantom.ClosedSurface);
  auto* endpoints =
    vtkMRMLMarkupsFiducialNode::SafeDownCast(f.Scene->AddNewNodeByClass("vtkMRMLMarkupsFiducialNode", "ends"));
  for (size_t i = 0; i < f.Phantom.Endpoints.size(); ++i)
  {
    const Eigen::Vector3d& p = f.Phantom.Endpoints[i];
    endpoints->AddControlPointWorld(vtkVector3d(p.x(), p.y(), p.z()));
    endpoints->SetNthControlPointSelected(static_cast<int>(i), i != 0);
  }
  f.Widget->findChild<qMRMLNodeComboBox*>("InputSelector")->setCurrentNode(model);
  f.Widget->findChild<qMRMLNodeComboBox*>("EndpointsSelector")->setCurrentNode(endpoints);
  vtkMRMLFlowCenterlineParametersNode* node = f.Widget->parameterNode();
  FC_CLI_CHECK(node->GetInputNode() == model && node->GetEndpointsNode() == endpoints);
  node->SetCheckSelfIntersections(false);
  FC_CLI_CHECK(!node->GetCreateFlowModel()); // the flow field would compute in Slicer's process
  return true;
}

// Apply and wait; the finished signal's argument.
bool ApplyAndWait(Fixture& f, bool& ok)
{
  qFlowCenterlinePanelWidget* panel = f.Widget->panel();
  QSignalSpy finished(panel, SIGNAL(runFinished(bool)));
  panel->applyButton()->click();
  FC_CLI_CHECK(panel->isRunning());
  FC_CLI_CHECK(panel->jobRunner() == f.Runner); // through the CLI, not in Slicer's process
  FC_CLI_CHECK(finished.wait(JobBoundMs));
  FC_CLI_CHECK(finished.count() == 1);
  ok = finished.at(0).at(0).toBool();
  FC_CLI_CHECK(!panel->isRunning());
  return true;
}

bool NoTemporaryNodes(const Fixture& f)
{
  for (int i = 0; i < f.Scene->GetNumberOfNodes(); ++i)
  {
    const char* name = f.Scene->GetNthNode(i)->GetName();
    FC_CLI_CHECK(!name || std::string(name).rfind("FlowCenterline ", 0) != 0);
  }
  FC_CLI_CHECK(f.Scene->GetNumberOfNodesByClass("vtkMRMLCommandLineModuleNode") == 0);
  return true;
}

bool TestRun(Fixture& f, const char* what)
{
  bool ok = false;
  FC_CLI_CHECK(ApplyAndWait(f, ok));
  std::cout << what << ": error '" << f.Widget->panel()->errorText().toStdString() << "'" << std::endl;
  FC_CLI_CHECK(ok);
  FC_CLI_CHECK(f.Runner->cliNode() != nullptr);
  FC_CLI_CHECK(f.Runner->cliNode()->GetStatus() == vtkMRMLCommandLineModuleNode::Completed);
  vtkMRMLFlowCenterlineParametersNode* node = f.Widget->parameterNode();
  FC_CLI_CHECK(node->GetNumberOfBranchCurveNodes() == 3);
  FC_CLI_CHECK(f.Scene->GetNumberOfNodesByClass("vtkMRMLMarkupsCurveNode") == 3);
  // Curves in the subject hierarchy, under the run's folder tree.
  vtkMRMLSubjectHierarchyNode* hierarchy = vtkMRMLSubjectHierarchyNode::GetSubjectHierarchyNode(f.Scene);
  FC_CLI_CHECK(hierarchy != nullptr);
  for (int i = 0; i < node->GetNumberOfBranchCurveNodes(); ++i)
  {
    const vtkIdType item = hierarchy->GetItemByDataNode(node->GetNthBranchCurveNode(i));
    FC_CLI_CHECK(item != vtkMRMLSubjectHierarchyNode::INVALID_ITEM_ID);
    FC_CLI_CHECK(hierarchy->GetItemParent(item) != hierarchy->GetSceneItemID());
    auto* curve = vtkMRMLMarkupsCurveNode::SafeDownCast(node->GetNthBranchCurveNode(i));
    FC_CLI_CHECK(curve != nullptr && curve->GetNumberOfControlPoints() >= 2);
  }
  vtkMRMLModelNode* model = node->GetCenterlineModelNode();
  FC_CLI_CHECK(model != nullptr && model->GetPolyData() && model->GetPolyData()->GetNumberOfPoints() > 10);
  // In Slicer's RAS: the phantom's x (LPS and RAS differ in sign) is kept.
  double bounds[6];
  model->GetPolyData()->GetBounds(bounds);
  double surfaceBounds[6];
  f.Phantom.ClosedSurface->GetBounds(surfaceBounds);
  FC_CLI_CHECK(bounds[0] >= surfaceBounds[0] - 1e-6 && bounds[1] <= surfaceBounds[1] + 1e-6);
  FC_CLI_CHECK(bounds[2] >= surfaceBounds[2] - 1e-6 && bounds[3] <= surfaceBounds[3] + 1e-6);
  FC_CLI_CHECK(node->GetMeasurementsTableNode() != nullptr);
  FC_CLI_CHECK(node->GetMeasurementsTableNode()->GetNumberOfRows() == 3);
  FC_CLI_CHECK(f.Widget->panel()->branchTable()->rowCount() == 3);
  FC_CLI_CHECK(NoTemporaryNodes(f));
  return true;
}

bool TestAbort(Fixture& f)
{
  const SceneState before = SceneState::Of(f);
  FC_CLI_CHECK(before.Curves == 3); // a previous result that must survive
  qputenv("FLOWCENTERLINE_CLI_TEST_FAULT", "abort");
  bool ok = true;
  // Slicer's CLI logic reports the abnormal end as VTK errors.
  TESTING_OUTPUT_RESET();
  const bool applied = ApplyAndWait(f, ok);
  TESTING_OUTPUT_ASSERT_ERRORS_MINIMUM(1);
  TESTING_OUTPUT_RESET();
  qunsetenv("FLOWCENTERLINE_CLI_TEST_FAULT");
  FC_CLI_CHECK(applied);
  const QString error = f.Widget->panel()->errorText();
  std::cout << "aborting CLI: error '" << error.toStdString() << "'" << std::endl;
  FC_CLI_CHECK(!ok);
  FC_CLI_CHECK(error.contains("failed") && error.contains(qSlicerFlowCenterlineCLIRunner::ModuleName));
  FC_CLI_CHECK(f.Runner->cliNode()->GetStatus() == vtkMRMLCommandLineModuleNode::CompletedWithErrors);
  FC_CLI_CHECK(SceneState::Of(f) == before);
  FC_CLI_CHECK(NoTemporaryNodes(f));
  return true;
}

bool TestCancel(Fixture& f)
{
  const SceneState before = SceneState::Of(f);
  qFlowCenterlinePanelWidget* panel = f.Widget->panel();
  qputenv("FLOWCENTERLINE_CLI_TEST_FAULT", "hang");
  QSignalSpy finished(panel, SIGNAL(runFinished(bool)));
  panel->applyButton()->click();
  FC_CLI_CHECK(panel->isRunning());
  // The process is running once it has written its id (a whole line).
  const QString pidFile = QDir(f.Runner->outputFolder()).filePath("test-pid.txt");
  QString pidLine;
  for (int waited = 0; waited < JobBoundMs && !pidLine.endsWith('\n'); waited += 50)
  {
    QTest::qWait(50);
    QFile file(pidFile);
    if (file.open(QIODevice::ReadOnly))
    {
      pidLine = QString::fromUtf8(file.readAll());
    }
  }
  // Slicer's CLI logic starts the process from its processing thread: the
  // switch stays set until the process has it.
  qunsetenv("FLOWCENTERLINE_CLI_TEST_FAULT");
  const QString pid = pidLine.trimmed();
  FC_CLI_CHECK(!pid.isEmpty());
  FC_CLI_CHECK(f.Runner->cliNode()->GetStatus() == vtkMRMLCommandLineModuleNode::Running);
  // The temporary nodes the run uses are not shown meanwhile.
  int temporary = 0;
  for (int i = 0; i < f.Scene->GetNumberOfNodes(); ++i)
  {
    auto* displayable = vtkMRMLDisplayableNode::SafeDownCast(f.Scene->GetNthNode(i));
    const char* name = displayable ? displayable->GetName() : nullptr;
    if (name && std::string(name).rfind("FlowCenterline ", 0) == 0)
    {
      ++temporary;
      FC_CLI_CHECK(displayable->GetHideFromEditors());
      for (int d = 0; d < displayable->GetNumberOfDisplayNodes(); ++d)
      {
        FC_CLI_CHECK(!displayable->GetNthDisplayNode(d)->GetVisibility());
      }
    }
  }
  FC_CLI_CHECK(temporary == 3); // input model, endpoints, centerline model
#ifdef __linux__
  const std::filesystem::path process = std::filesystem::path("/proc") / pid.toStdString();
  FC_CLI_CHECK(std::filesystem::exists(process));
#endif

  FC_CLI_CHECK(panel->cancelButton()->isEnabled());
  panel->cancelButton()->click();
  FC_CLI_CHECK(finished.count() == 1 || finished.wait(JobBoundMs));
  FC_CLI_CHECK(!finished.at(0).at(0).toBool());
  FC_CLI_CHECK(!panel->isRunning());
  // Slicer's CLI logic sets Cancelled after it killed the process and waited for it.
  FC_CLI_CHECK(f.Runner->cliNode()->GetStatus() == vtkMRMLCommandLineModuleNode::Cancelled);
#ifdef __linux__
  FC_CLI_CHECK(!std::filesystem::exists(process));
#endif
  FC_CLI_CHECK(panel->errorText().isEmpty());
  FC_CLI_CHECK(SceneState::Of(f) == before);
  FC_CLI_CHECK(NoTemporaryNodes(f));
  return true;
}

bool Test(Fixture& f)
{
  FC_CLI_CHECK(f.Runner != nullptr);
  FC_CLI_CHECK(SelectInputs(f));
  FC_CLI_CHECK(TestRun(f, "first run"));
  FC_CLI_CHECK(TestAbort(f));
  FC_CLI_CHECK(TestCancel(f));
  FC_CLI_CHECK(TestRun(f, "run after an abort and a cancel"));
  return true;
}

} // namespace

int qSlicerFlowCenterlineModuleCLITest1(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: qSlicerFlowCenterlineModuleCLITest1 FlowCenterlineCLI" << std::endl;
    return EXIT_FAILURE;
  }
  qSlicerApplication app(argc, argv);
  qSlicerFlowCenterlineModuleTesting module(app, argv[1]);
  if (!module.Widget)
  {
    return EXIT_FAILURE;
  }
  Fixture f;
  f.Scene = module.Scene;
  f.Widget = module.Widget;
  f.Runner = module.Runner;
  return Test(f) ? EXIT_SUCCESS : EXIT_FAILURE;
}
