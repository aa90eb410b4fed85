// The module widget in a Slicer application: Apply with no input shows what
// to select; with a Y phantom model and a point list picked in the MRML
// selectors it runs in the worker thread (the event loop keeps turning), and
// the curves, the centerline model and the table appear in the scene.
#include "qSlicerFlowCenterlineModule.h"
#include "qSlicerFlowCenterlineModuleWidget.h"

#include "qFlowCenterlinePanelWidget.h"
#include "qFlowCenterlineParametersWidget.h"
#include "vtkMRMLFlowCenterlineParametersNode.h"

#include "BranchingPhantoms.h"

#include <qSlicerApplication.h>

#include <vtkMRMLMarkupsFiducialNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLSelectionNode.h>
#include <vtkSlicerMarkupsLogic.h>

#include <vtkNew.h>

#include <QElapsedTimer>
#include <QEventLoop>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTimer>

#include <iostream>

#define FC_WIDGET_CHECK(condition)                                                                 \
  if (!(condition))                                                                               \
  {                                                                                               \
    std::cerr << __FILE__ << ":" << __LINE__ << ": failed: " #condition << std::endl;             \
    return EXIT_FAILURE;                                                                          \
  }

int qSlicerFlowCenterlineModuleWidgetTest1(int argc, char* argv[])
{
  qSlicerApplication app(argc, argv);

  vtkNew<vtkMRMLScene> scene;
  vtkNew<vtkMRMLSelectionNode> selection; // what Slicer's application logic adds, for the markups logic
  scene->AddNode(selection);
  vtkNew<vtkSlicerMarkupsLogic> markupsLogic; // registers the markups node classes
  markupsLogic->SetMRMLScene(scene);

  qSlicerFlowCenterlineModule module;
  module.setMRMLScene(scene);
  module.logic(); // creates and registers the logic's node classes
  auto* widget = dynamic_cast<qSlicerFlowCenterlineModuleWidget*>(module.widgetRepresentation());
  FC_WIDGET_CHECK(widget != nullptr);
  widget->show();
  FC_WIDGET_CHECK(widget->parameterNode() != nullptr);
  qFlowCenterlinePanelWidget* panel = widget->panel();
  FC_WIDGET_CHECK(panel->inputFromHost());

  // Nothing selected: the panel says what to select and does not start.
  panel->applyButton()->click();
  FC_WIDGET_CHECK(!panel->isRunning());
  std::cout << "without input: " << panel->errorText().toStdString() << std::endl;
  FC_WIDGET_CHECK(panel->errorText().contains("input"));

  const fc::Phantom phantom = fc::MakeYBifurcation();
  auto* model = vtkMRMLModelNode::SafeDownCast(scene->AddNewNodeByClass("vtkMRMLModelNode", "Y phantom"));
  model->SetAndObservePolyData(phantom.ClosedSurface);
  auto* endpoints = vtkMRMLMarkupsFiducialNode::SafeDownCast(
    scene->AddNewNodeByClass("vtkMRMLMarkupsFiducialNode", "ends"));
  for (size_t i = 0; i < phantom.Endpoints.size(); ++i)
  {
    const Eigen::Vector3d& p = phantom.Endpoints[i];
    endpoints->AddControlPointWorld(vtkVector3d(p.x(), p.y(), p.z()));
    endpoints->SetNthControlPointSelected(static_cast<int>(i), i != 0);
  }
  vtkMRMLFlowCenterlineParametersNode* node = widget->parameterNode();
  node->SetInputNodeID(model->GetID());
  node->SetEndpointsNodeID(endpoints->GetID());
  node->SetCheckSelfIntersections(false);

  QSignalSpy finished(panel, SIGNAL(runFinished(bool)));
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&ticks]() { ++ticks; });
  timer.start(50);
  QElapsedTimer clock;
  clock.start();
  panel->applyButton()->click();
  FC_WIDGET_CHECK(panel->isRunning());
  FC_WIDGET_CHECK(finished.wait(240000));
  const double seconds = clock.elapsed() / 1000.0;
  std::cout << "run: " << seconds << " s, timer ticks " << ticks << ", error '"
            << panel->errorText().toStdString() << "'" << std::endl;
  FC_WIDGET_CHECK(finished.count() == 1 && finished.at(0).at(0).toBool());
  // The GUI thread kept turning while the pipeline ran (a 50 ms timer).
  FC_WIDGET_CHECK(ticks >= static_cast<int>(seconds * 20 * 0.5));
  FC_WIDGET_CHECK(node->GetNumberOfBranchCurveNodes() == 3);
  FC_WIDGET_CHECK(scene->GetNumberOfNodesByClass("vtkMRMLMarkupsCurveNode") == 3);
  FC_WIDGET_CHECK(node->GetCenterlineModelNode() != nullptr);
  FC_WIDGET_CHECK(node->GetMeasurementsTableNode() != nullptr);
  FC_WIDGET_CHECK(panel->branchTable()->rowCount() == 3);

  // The Advanced section writes through to the parameter node.
  panel->parametersWidget()->setParameters(fc::PipelineParameters());
  node->SetNumberOfLevels(33);
  FC_WIDGET_CHECK(panel->parametersWidget()->parameters().Centerline.NumberOfLevels == 33);
  return EXIT_SUCCESS;
}
