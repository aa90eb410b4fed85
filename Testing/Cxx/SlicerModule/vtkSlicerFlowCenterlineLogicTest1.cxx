// The module logic on a scene: a Y phantom model under a transform and a
// point list with the inlet unselected (listed last) -> one curve per branch
// with the expected lengths, on the input in world coordinates, a centerline
// model, a measurement table; a second run replaces the first; a run with a
// missing input or a cancelled run reports why and leaves the outputs alone.
#include "vtkMRMLFlowCenterlineParametersNode.h"
#include "vtkSlicerFlowCenterlineLogic.h"

#include "BranchingPhantoms.h"

#include <vtkSlicerVersionConfigure.h>

#include <vtkMRMLCoreTestingMacros.h>
#include <vtkMRMLLinearTransformNode.h>
#include <vtkMRMLMarkupsCurveNode.h>
#include <vtkMRMLMarkupsFiducialNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLSegmentationNode.h>
#include <vtkMRMLSubjectHierarchyNode.h>
#include <vtkMRMLTableNode.h>
#include <vtkMRMLSelectionNode.h>
#include <vtkSlicerMarkupsLogic.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <cmath>
#include <iostream>
#include <map>
#include <string>

namespace {

const Eigen::Vector3d Shift(10.0, -20.0, 30.0); // the model's parent transform: a translation

struct ProgressLog {
  int Events = 0;
  double Last = -1;
  bool Monotonic = true;
  bool CancelAtFirst = false;
  vtkSlicerFlowCenterlineLogic* Logic = nullptr;
};

void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* log = static_cast<ProgressLog*>(clientData);
  const double fraction = *static_cast<double*>(callData);
  log->Monotonic = log->Monotonic && fraction >= log->Last - 1e-12 && fraction <= 1.0 + 1e-12;
  log->Last = fraction;
  ++log->Events;
  if (log->CancelAtFirst)
  {
    log->Logic->Cancel();
  }
}

int CountBranchFolders(vtkMRMLScene* scene)
{
  vtkMRMLSubjectHierarchyNode* hierarchy = vtkMRMLSubjectHierarchyNode::GetSubjectHierarchyNode(scene);
  std::vector<vtkIdType> items;
  hierarchy->GetItemChildren(hierarchy->GetSceneItemID(), items, false);
  int folders = 0;
  for (vtkIdType item : items)
  {
    folders += hierarchy->GetItemAttribute(item, "FlowCenterline.ParametersNodeID").empty() ? 0 : 1;
  }
  return folders;
}

} // namespace

int vtkSlicerFlowCenterlineLogicTest1(int, char*[])
{
  vtkNew<vtkMRMLScene> scene;
  vtkNew<vtkMRMLSelectionNode> selection; // what Slicer's application logic adds, for the markups logic
  scene->AddNode(selection);
  vtkNew<vtkSlicerMarkupsLogic> markupsLogic; // registers the markups node classes
  markupsLogic->SetMRMLScene(scene);
  vtkNew<vtkSlicerFlowCenterlineLogic> logic;
  logic->SetMRMLScene(scene);

  const fc::Phantom phantom = fc::MakeYBifurcation();
  auto* transform = vtkMRMLLinearTransformNode::SafeDownCast(
    scene->AddNewNodeByClass("vtkMRMLLinearTransformNode", "shift"));
  vtkNew<vtkMatrix4x4> matrix;
  for (int i = 0; i < 3; ++i)
  {
    matrix->SetElement(i, 3, Shift[i]);
  }
  transform->SetMatrixTransformToParent(matrix);
  auto* model = vtkMRMLModelNode::SafeDownCast(scene->AddNewNodeByClass("vtkMRMLModelNode", "Y phantom"));
  model->SetAndObservePolyData(phantom.ClosedSurface);
  model->SetAndObserveTransformNodeID(transform->GetID());
  model->CreateDefaultDisplayNodes();

  // World positions: the outlets first (selected), the inlet last (unselected).
  auto* endpoints = vtkMRMLMarkupsFiducialNode::SafeDownCast(
    scene->AddNewNodeByClass("vtkMRMLMarkupsFiducialNode", "ends"));
  for (size_t i = 1; i <= phantom.Endpoints.size(); ++i)
  {
    const Eigen::Vector3d p = phantom.Endpoints[i % phantom.Endpoints.size()] + Shift;
    const int index = endpoints->AddControlPointWorld(vtkVector3d(p.x(), p.y(), p.z()));
    endpoints->SetNthControlPointSelected(index, i != phantom.Endpoints.size());
  }

  auto* node = vtkMRMLFlowCenterlineParametersNode::SafeDownCast(
    scene->AddNewNodeByClass("vtkMRMLFlowCenterlineParametersNode", "run"));
  node->SetInputNodeID(model->GetID());
  node->SetEndpointsNodeID(endpoints->GetID());
  node->SetCheckSelfIntersections(false); // the phantom is clean
  node->SetCreateFlowModel(true);

  ProgressLog log;
  log.Logic = logic;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(OnProgress);
  observer->SetClientData(&log);
  logic->AddObserver(vtkCommand::ProgressEvent, observer);

  if (!logic->Run(node))
  {
    std::cerr << "Run failed: " << logic->GetErrorMessage() << std::endl;
    return EXIT_FAILURE;
  }
  CHECK_BOOL(log.Events > 10, true);
  CHECK_BOOL(log.Monotonic, true);
  CHECK_BOOL(log.Last > 0.99, true);

  // Three branch segments: trunk and two daughters.
  CHECK_INT(node->GetNumberOfBranchCurveNodes(), 3);
  CHECK_INT(scene->GetNumberOfNodesByClass("vtkMRMLMarkupsCurveNode"), 3);
  CHECK_NOT_NULL(node->GetCenterlineModelNode());
  CHECK_INT(static_cast<int>(node->GetCenterlineModelNode()->GetPolyData()->GetNumberOfCells()), 3);
  CHECK_NOT_NULL(node->GetMeasurementsTableNode());
  CHECK_INT(node->GetMeasurementsTableNode()->GetNumberOfRows(), 3);
  CHECK_NOT_NULL(node->GetFlowModelNode());
  CHECK_BOOL(node->GetFlowModelNode()->GetMesh()->GetNumberOfPoints() > 100, true);
  CHECK_INT(CountBranchFolders(scene), 1);
  // The opaque input became see-through, so the centerline inside shows.
  CHECK_DOUBLE(model->GetDisplayNode()->GetOpacity(), vtkSlicerFlowCenterlineLogic::InputOpacityAfterRun);

  // Every curve point inside the lumen and near the analytic centerline, in
  // world coordinates; each outlet's path as long as the analytic one.
  std::map<int, vtkMRMLMarkupsCurveNode*> curves; // branch id -> curve
  double sumDistance = 0;
  int points = 0;
  for (int i = 0; i < node->GetNumberOfBranchCurveNodes(); ++i)
  {
    auto* curve = vtkMRMLMarkupsCurveNode::SafeDownCast(node->GetNthBranchCurveNode(i));
    CHECK_NOT_NULL(curve);
    CHECK_NOT_NULL(curve->GetMeasurement("Radius"));
    curves[std::stoi(curve->GetAttribute("FlowCenterline.BranchId"))] = curve;
    for (int k = 0; k < curve->GetNumberOfControlPoints(); ++k)
    {
      const vtkVector3d world = curve->GetNthControlPointPositionWorld(k);
      const Eigen::Vector3d local = Eigen::Vector3d(world.GetX(), world.GetY(), world.GetZ()) - Shift;
      const double distance = phantom.DistanceToTrueCenterline(local);
      if (distance > 0.5 * phantom.TrueRadiusAt(local))
      {
        std::cerr << "curve " << i << " point " << k << " is " << distance << " mm off the centerline" << std::endl;
        return EXIT_FAILURE;
      }
      sumDistance += distance;
      ++points;
    }
  }
  const double meanDistance = sumDistance / points;
  std::cout << "mean distance of " << points << " curve points to the analytic centerline: " << meanDistance
            << " mm (R = " << phantom.NominalRadius << " mm)" << std::endl;
  CHECK_BOOL(meanDistance < 0.1 * phantom.NominalRadius, true);

  auto polylineLength = [](const std::vector<Eigen::Vector3d>& line) {
    double length = 0;
    for (size_t i = 1; i < line.size(); ++i)
    {
      length += (line[i] - line[i - 1]).norm();
    }
    return length;
  };
  // Analytic inlet-to-outlet length: the parent segment and one daughter (the
  // two daughters of the symmetric Y are equally long).
  const double truePathLength = polylineLength(phantom.TrueCenterline[0]) + polylineLength(phantom.TrueCenterline[1]);
  for (const auto& entry : curves)
  {
    vtkMRMLMarkupsCurveNode* curve = entry.second;
    if (std::string(curve->GetAttribute("FlowCenterline.ParentBranchId")) == "-1")
    {
      continue;
    }
    vtkMRMLMarkupsCurveNode* parent = curves[std::stoi(curve->GetAttribute("FlowCenterline.ParentBranchId"))];
    CHECK_NOT_NULL(parent);
    // The daughter ending at outlet 1 (toward +x) ends at outlet 1's endpoint,
    // on the input: a sign slip between RAS and LPS would land it at outlet 2.
    const bool named1 = std::string(curve->GetName()).find("(outlet 1)") != std::string::npos;
    const vtkVector3d start = parent->GetNthControlPointPositionWorld(0);
    const vtkVector3d end = curve->GetNthControlPointPositionWorld(curve->GetNumberOfControlPoints() - 1);
    const Eigen::Vector3d startLocal = Eigen::Vector3d(start.GetX(), start.GetY(), start.GetZ()) - Shift;
    const Eigen::Vector3d endLocal = Eigen::Vector3d(end.GetX(), end.GetY(), end.GetZ()) - Shift;
    CHECK_BOOL(endLocal.x() > 0, named1);
    // The ends are cut flat a little inside the given end points, on straight
    // pieces of the tube: the analytic length between the cuts is the whole
    // length less the two set-backs.
    const double inletSetBack = (startLocal - phantom.Endpoints[0]).norm();
    const double outletSetBack = (endLocal - phantom.Endpoints[named1 ? 1 : 2]).norm();
    CHECK_BOOL(inletSetBack < phantom.NominalRadius && outletSetBack < phantom.NominalRadius, true);
    const double expected = truePathLength - inletSetBack - outletSetBack;
    const double length = parent->GetCurveLengthWorld() + curve->GetCurveLengthWorld();
    std::cout << curve->GetName() << ": path length " << length << " mm, analytic " << expected
              << " mm between the cuts (" << truePathLength << " mm end point to end point)" << std::endl;
    CHECK_BOOL(std::abs(length - expected) < 0.03 * expected, true);
  }

  // A second run replaces the first run's curves and folders.
  CHECK_BOOL(logic->Run(node), true);
  CHECK_INT(scene->GetNumberOfNodesByClass("vtkMRMLMarkupsCurveNode"), 3);
  CHECK_INT(CountBranchFolders(scene), 1);
  CHECK_INT(scene->GetNumberOfNodesByClass("vtkMRMLModelNode"), 3); // input, centerline, flow

  // A segmentation input: its closed-surface segment, under the same
  // transform, gives the same tree on the same place.
  auto* segmentation = vtkMRMLSegmentationNode::SafeDownCast(
    scene->AddNewNodeByClass("vtkMRMLSegmentationNode", "Y segmentation"));
  segmentation->SetAndObserveTransformNodeID(transform->GetID());
  // A closed surface as the segmentation's own representation ("master",
  // renamed "source" in Slicer 5.4).
#if Slicer_VERSION_MAJOR > 5 || (Slicer_VERSION_MAJOR == 5 && Slicer_VERSION_MINOR >= 4)
  segmentation->SetSourceRepresentationToClosedSurface();
#else
  segmentation->SetMasterRepresentationToClosedSurface();
#endif
  const std::string segmentId = segmentation->AddSegmentFromClosedSurfaceRepresentation(phantom.ClosedSurface, "lumen");
  node->SetInputNodeID(segmentation->GetID());
  node->SetInputSegmentID(segmentId);
  CHECK_BOOL(logic->Run(node), true);
  CHECK_INT(node->GetNumberOfBranchCurveNodes(), 3);
  for (int i = 0; i < node->GetNumberOfBranchCurveNodes(); ++i)
  {
    auto* curve = vtkMRMLMarkupsCurveNode::SafeDownCast(node->GetNthBranchCurveNode(i));
    for (int k = 0; k < curve->GetNumberOfControlPoints(); ++k)
    {
      const vtkVector3d world = curve->GetNthControlPointPositionWorld(k);
      const Eigen::Vector3d local = Eigen::Vector3d(world.GetX(), world.GetY(), world.GetZ()) - Shift;
      CHECK_BOOL(phantom.DistanceToTrueCenterline(local) < 0.5 * phantom.TrueRadiusAt(local), true);
    }
  }
  node->SetInputSegmentID("no such segment");
  CHECK_BOOL(logic->Run(node), false);
  std::cout << "missing segment: " << logic->GetErrorMessage() << std::endl;
  CHECK_BOOL(logic->GetErrorMessage().find("no such segment") != std::string::npos, true);
  node->SetInputNodeID(model->GetID());
  node->SetInputSegmentID("");

  // Cancelled: false, says so, and the outputs stay as they were.
  const std::string firstCurveId = node->GetNthBranchCurveNodeID(0);
  log.CancelAtFirst = true;
  CHECK_BOOL(logic->Run(node), false);
  CHECK_STD_STRING(logic->GetErrorMessage(), "cancelled");
  CHECK_STD_STRING(node->GetNthBranchCurveNodeID(0), firstCurveId);
  CHECK_INT(scene->GetNumberOfNodesByClass("vtkMRMLMarkupsCurveNode"), 3);
  log.CancelAtFirst = false;

  // A point far from the vessel: the message names it in Slicer's RAS, as the
  // views show it (world (-x, -y, z) of the LPS the pipeline works in).
  {
    const int far = endpoints->AddControlPointWorld(vtkVector3d(123.0, 45.0, 6.0));
    endpoints->SetNthControlPointSelected(far, true);
    CHECK_BOOL(logic->Run(node), false);
    std::cout << "far point: " << logic->GetErrorMessage() << std::endl;
    CHECK_BOOL(logic->GetErrorMessage().find("RAS (123.00, 45.00, 6.00)") != std::string::npos, true);
    endpoints->RemoveNthControlPoint(far);
  }

  // No endpoints: false, with a message that says what to place.
  node->SetEndpointsNodeID(nullptr);
  CHECK_BOOL(logic->Run(node), false);
  std::cout << "without endpoints: " << logic->GetErrorMessage() << std::endl;
  CHECK_BOOL(logic->GetErrorMessage().find("point list") != std::string::npos, true);
  CHECK_STD_STRING(node->GetNthBranchCurveNodeID(0), firstCurveId);
  // Two unselected points: which one is the inlet is ambiguous.
  node->SetEndpointsNodeID(endpoints->GetID());
  endpoints->SetNthControlPointSelected(0, false);
  CHECK_BOOL(logic->Run(node), false);
  std::cout << "two unselected points: " << logic->GetErrorMessage() << std::endl;
  CHECK_BOOL(logic->GetErrorMessage().find("ends") != std::string::npos, true);
  return EXIT_SUCCESS;
}
