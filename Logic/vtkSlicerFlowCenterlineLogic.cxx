#include "vtkSlicerFlowCenterlineLogic.h"

#include "vtkMRMLFlowCenterlineParametersNode.h"

#include "CenterlinePolyData.h"
#include "Errors.h"
#include "FlowFieldWriter.h"
#include "Markups.h"
#include "MeasurementsTable.h"
#include "SurfaceReader.h"
#include "VesselInput.h"

#include <vtkMRMLMarkupsCurveNode.h>
#include <vtkMRMLMarkupsFiducialNode.h>
#include <vtkMRMLModelDisplayNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLSegmentationDisplayNode.h>
#include <vtkMRMLSegmentationNode.h>
#include <vtkMRMLStaticMeasurement.h>
#include <vtkMRMLSubjectHierarchyNode.h>
#include <vtkMRMLTableNode.h>
#include <vtkMRMLTransformNode.h>

#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkGeneralTransform.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSegmentation.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnstructuredGrid.h>

#include <map>
#include <mutex>

namespace {

// Attribute of the subject-hierarchy folder holding a run's branch curves:
// the parameter node's ID, so a new run replaces that run's curves only.
const char* const CurveFolderAttribute = "FlowCenterline.ParametersNodeID";

std::mutex RunningMutex; // guards vtkSlicerFlowCenterlineLogic::Running against Cancel()

// RAS <-> LPS: x and y change sign (its own inverse).
Eigen::Vector3d Flip(const Eigen::Vector3d& p)
{
  return Eigen::Vector3d(-p.x(), -p.y(), p.z());
}

fc::CenterlineResult FlipCenterline(fc::CenterlineResult result)
{
  for (fc::CenterlineBranch& branch : result.Branches)
  {
    for (Eigen::Vector3d& p : branch.Points)
    {
      p = Flip(p);
    }
  }
  for (fc::Boundary& boundary : result.Boundaries)
  {
    boundary.Center = Flip(boundary.Center);
    boundary.Normal = Flip(boundary.Normal);
    boundary.RequestedPoint = Flip(boundary.RequestedPoint);
  }
  return result;
}

fc::CenterlineMeasurements FlipMeasurements(fc::CenterlineMeasurements measurements)
{
  for (fc::BranchMeasurements& branch : measurements.Branches)
  {
    branch.StartPoint = Flip(branch.StartPoint);
    branch.EndPoint = Flip(branch.EndPoint);
  }
  for (fc::BifurcationMeasurements& bifurcation : measurements.Bifurcations)
  {
    bifurcation.Point = Flip(bifurcation.Point);
  }
  return measurements;
}

void FlipPointsAndVectors(vtkPointSet* data, const char* vectorArray)
{
  vtkPoints* points = data->GetPoints();
  for (vtkIdType i = 0; points && i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, -p[0], -p[1], p[2]);
  }
  if (vtkDataArray* vectors = data->GetPointData()->GetArray(vectorArray))
  {
    for (vtkIdType i = 0; i < vectors->GetNumberOfTuples(); ++i)
    {
      vectors->SetComponent(i, 0, -vectors->GetComponent(i, 0));
      vectors->SetComponent(i, 1, -vectors->GetComponent(i, 1));
    }
  }
}

std::string NodeName(vtkMRMLNode* node)
{
  return node && node->GetName() ? node->GetName() : std::string("(unnamed)");
}

// The input's surface in world coordinates (its parent transforms applied),
// then in LPS.
vtkSmartPointer<vtkPolyData> WorldSurfaceInLps(vtkMRMLDisplayableNode* input, vtkPolyData* local)
{
  vtkNew<vtkGeneralTransform> toLps;
  vtkMRMLTransformNode::GetTransformBetweenNodes(input->GetParentTransformNode(), nullptr, toLps);
  toLps->PostMultiply();
  toLps->Scale(-1, -1, 1);
  vtkNew<vtkTransformPolyDataFilter> transform;
  transform->SetInputData(local);
  transform->SetTransform(toLps);
  transform->Update();
  return transform->GetOutput();
}

vtkSmartPointer<vtkPolyData> SegmentSurface(vtkMRMLSegmentationNode* segmentationNode, const std::string& requestedId)
{
  const std::string what = "segmentation '" + NodeName(segmentationNode) + "'";
  vtkSegmentation* segmentation = segmentationNode->GetSegmentation();
  if (!segmentation || segmentation->GetNumberOfSegments() == 0)
  {
    throw fc::InputError(what + " has no segments: paint the vessel in Segment Editor first");
  }
  std::string segmentId = requestedId;
  if (segmentId.empty())
  {
    if (segmentation->GetNumberOfSegments() > 1)
    {
      throw fc::InputError(what + " has " + std::to_string(segmentation->GetNumberOfSegments()) +
        " segments: choose the vessel segment");
    }
    segmentId = segmentation->GetNthSegmentID(0);
  }
  if (!segmentation->GetSegment(segmentId))
  {
    throw fc::InputError(what + " has no segment '" + segmentId + "'");
  }
  // The segmentation's own closed-surface representation (its smoothing
  // settings), so the centerline matches what Slicer shows in 3D.
  segmentationNode->CreateClosedSurfaceRepresentation();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  if (!segmentationNode->GetClosedSurfaceRepresentation(segmentId, surface) || surface->GetNumberOfPolys() == 0)
  {
    throw fc::InputError("segment '" + segmentId + "' of " + what + " is empty: it has no closed surface");
  }
  return surface;
}

std::vector<Eigen::Vector3d> EndpointsInLps(vtkMRMLMarkupsFiducialNode* endpoints)
{
  if (!endpoints)
  {
    throw fc::InputError("select or place the endpoint point list: one unselected point at the inlet, "
                         "selected points at the outlets");
  }
  std::vector<fc::MarkedPoint> points;
  for (int i = 0; i < endpoints->GetNumberOfControlPoints(); ++i)
  {
    if (endpoints->GetNthControlPointPositionStatus(i) != vtkMRMLMarkupsNode::PositionDefined)
    {
      continue; // placement not finished
    }
    double world[3];
    endpoints->GetNthControlPointPositionWorld(i, world);
    fc::MarkedPoint point;
    point.Position = Flip(Eigen::Vector3d(world[0], world[1], world[2]));
    point.Selected = endpoints->GetNthControlPointSelected(i);
    points.push_back(point);
  }
  fc::VesselInputOptions options;
  fc::SetEndpointsFromMarkedPoints(points, options, "point list '" + NodeName(endpoints) + "'");
  std::vector<Eigen::Vector3d> result{ *options.Inlet };
  result.insert(result.end(), options.Outlets.begin(), options.Outlets.end());
  return result;
}

} // namespace

vtkStandardNewMacro(vtkSlicerFlowCenterlineLogic);

const double vtkSlicerFlowCenterlineLogic::InputOpacityAfterRun = 0.4;

vtkSlicerFlowCenterlineLogic::vtkSlicerFlowCenterlineLogic() = default;
vtkSlicerFlowCenterlineLogic::~vtkSlicerFlowCenterlineLogic() = default;

void vtkSlicerFlowCenterlineLogic::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}

void vtkSlicerFlowCenterlineLogic::RegisterNodes()
{
  if (vtkMRMLScene* scene = this->GetMRMLScene())
  {
    vtkNew<vtkMRMLFlowCenterlineParametersNode> node;
    scene->RegisterNodeClass(node);
  }
}

fc::PipelineParameters vtkSlicerFlowCenterlineLogic::GetPipelineParameters(vtkMRMLFlowCenterlineParametersNode* node)
{
  fc::PipelineParameters p;
  if (!node)
  {
    return p;
  }
  p.Centerline.NumberOfLevels = node->GetNumberOfLevels();
  p.Centerline.Tree.LinkRadiusFactor = node->GetLinkRadiusFactor();
  p.Centerline.Tree.ThinningAngleDegrees = node->GetThinningAngle();
  p.Centerline.Tree.ThinningDistanceFactor = node->GetThinningDistanceFactor();
  p.Centerline.RetetrahedralizeSamples = node->GetRetetrahedralizeSamples();
  p.Centerline.MinimumTetrahedronQuality = node->GetMinimumTetrahedronQuality();
  p.Mesh.CellsAcrossDiameter = node->GetCellsAcrossDiameter();
  fc::KeepSurfaceAtRequestedSize(p.Mesh);
  p.Mesh.CheckSelfIntersections = node->GetCheckSelfIntersections();
  p.Flow.FlowModel = node->GetNavierStokes() ? fc::FlowParameters::Model::NavierStokes : fc::FlowParameters::Model::Stokes;
  p.Flow.Viscosity = node->GetViscosity();
  p.Flow.Density = node->GetDensity();
  p.Flow.InletSpeed = node->GetInletSpeed();
  return p;
}

void vtkSlicerFlowCenterlineLogic::SetPipelineParameters(
  vtkMRMLFlowCenterlineParametersNode* node, const fc::PipelineParameters& p)
{
  if (!node)
  {
    return;
  }
  MRMLNodeModifyBlocker blocker(node);
  node->SetNumberOfLevels(p.Centerline.NumberOfLevels);
  node->SetLinkRadiusFactor(p.Centerline.Tree.LinkRadiusFactor);
  node->SetThinningAngle(p.Centerline.Tree.ThinningAngleDegrees);
  node->SetThinningDistanceFactor(p.Centerline.Tree.ThinningDistanceFactor);
  node->SetRetetrahedralizeSamples(p.Centerline.RetetrahedralizeSamples);
  node->SetMinimumTetrahedronQuality(p.Centerline.MinimumTetrahedronQuality);
  node->SetCellsAcrossDiameter(p.Mesh.CellsAcrossDiameter);
  node->SetCheckSelfIntersections(p.Mesh.CheckSelfIntersections);
  node->SetNavierStokes(p.Flow.FlowModel == fc::FlowParameters::Model::NavierStokes);
  node->SetViscosity(p.Flow.Viscosity);
  node->SetDensity(p.Flow.Density);
  node->SetInletSpeed(p.Flow.InletSpeed);
}

vtkSlicerFlowCenterlineLogic::PipelineInput vtkSlicerFlowCenterlineLogic::PrepareInput(
  vtkMRMLFlowCenterlineParametersNode* node)
{
  if (!node)
  {
    throw fc::InputError("no Flow Centerline parameter node");
  }
  vtkMRMLDisplayableNode* input = node->GetInputNode();
  if (!input)
  {
    throw fc::InputError("select the input: a vessel model or a segmentation");
  }
  vtkSmartPointer<vtkPolyData> local;
  std::string what;
  if (auto* model = vtkMRMLModelNode::SafeDownCast(input))
  {
    what = "model '" + NodeName(model) + "'";
    local = model->GetPolyData();
    if (!local || local->GetNumberOfPolys() == 0)
    {
      throw fc::InputError(what + " has no surface triangles");
    }
  }
  else
  {
    auto* segmentation = vtkMRMLSegmentationNode::SafeDownCast(input);
    what = "segmentation '" + NodeName(segmentation) + "'";
    local = SegmentSurface(segmentation, node->GetInputSegmentID());
  }
  PipelineInput prepared;
  prepared.Surface = fc::PrepareSurface(WorldSurfaceInLps(input, local), what);
  prepared.Parameters = GetPipelineParameters(node);
  prepared.Parameters.Endpoints = EndpointsInLps(node->GetEndpointsNode());
  return prepared;
}

bool vtkSlicerFlowCenterlineLogic::Run(vtkMRMLFlowCenterlineParametersNode* node)
{
  this->ErrorMessage.clear();
  this->CancelRequested = false;
  auto pipeline = std::make_shared<fc::FlowCenterlinePipeline>();
  {
    std::lock_guard<std::mutex> lock(RunningMutex);
    this->Running = pipeline;
  }
  fc::FlowCenterlinePipeline* raw = pipeline.get();
  pipeline->SetProgressCallback([this, raw](const std::string& stage, double fraction, const std::string&) {
    if (this->CancelRequested)
    {
      raw->Cancel(); // a Cancel() that came before the pipeline reset its flag
    }
    this->ProgressStage = stage;
    double value = fraction;
    this->InvokeEvent(vtkCommand::ProgressEvent, &value);
  });
  bool ok = false;
  const fc::ScopedMessagePointFrame messageFrame(fc::MessagePointFrame::SlicerRas);
  try
  {
    if (!this->GetMRMLScene())
    {
      throw fc::InputError("the Flow Centerline logic has no scene");
    }
    PipelineInput input = PrepareInput(node);
    if (input.Parameters.Mesh.TetGenExecutable.empty())
    {
      input.Parameters.Mesh.TetGenExecutable = this->TetGenExecutable;
    }
    const fc::PipelineResult result = pipeline->Run(input.Surface, input.Parameters);
    this->ApplyResult(node, result);
    ok = true;
  }
  catch (const fc::Cancelled&)
  {
    this->ErrorMessage = "cancelled";
  }
  catch (const std::exception& e)
  {
    this->ErrorMessage = e.what();
  }
  std::lock_guard<std::mutex> lock(RunningMutex);
  this->Running.reset();
  return ok;
}

void vtkSlicerFlowCenterlineLogic::Cancel()
{
  this->CancelRequested = true;
  std::lock_guard<std::mutex> lock(RunningMutex);
  if (this->Running)
  {
    this->Running->Cancel();
  }
}

void vtkSlicerFlowCenterlineLogic::ApplyResult(vtkMRMLFlowCenterlineParametersNode* node, const fc::PipelineResult& result)
{
  vtkMRMLScene* scene = this->GetMRMLScene();
  if (!scene || !node)
  {
    return;
  }
  const std::string base = NodeName(node->GetInputNode());
  const fc::CenterlineResult centerline = FlipCenterline(result.Centerline);
  MRMLNodeModifyBlocker blocker(node);

  // Centerline model: one polyline per branch segment, coloured by radius.
  vtkMRMLModelNode* model = node->GetCenterlineModelNode();
  if (!model)
  {
    model = vtkMRMLModelNode::SafeDownCast(scene->AddNewNodeByClass("vtkMRMLModelNode", base + " centerline"));
    node->SetCenterlineModelNodeID(model->GetID());
  }
  model->SetAndObservePolyData(fc::BuildCenterlinePolyData(centerline));
  if (!model->GetDisplayNode())
  {
    model->CreateDefaultDisplayNodes();
  }
  if (auto* display = vtkMRMLModelDisplayNode::SafeDownCast(model->GetDisplayNode()))
  {
    display->SetActiveScalarName("Radius");
    display->SetScalarVisibility(true);
    display->SetLineWidth(3);
  }

  // Branch curves, in a folder tree that mirrors the branch tree.
  vtkMRMLSubjectHierarchyNode* hierarchy = vtkMRMLSubjectHierarchyNode::GetSubjectHierarchyNode(scene);
  if (hierarchy)
  {
    std::vector<vtkIdType> items;
    hierarchy->GetItemChildren(hierarchy->GetSceneItemID(), items, false);
    for (vtkIdType item : items)
    {
      if (hierarchy->GetItemAttribute(item, CurveFolderAttribute) == node->GetID())
      {
        // The previous run's curves, then their folders. (RemoveItem with
        // removeDataNode set does not return in Slicer 5.2 here.)
        std::vector<vtkIdType> descendants;
        hierarchy->GetItemChildren(item, descendants, true);
        std::vector<vtkSmartPointer<vtkMRMLNode>> curves;
        for (vtkIdType descendant : descendants)
        {
          if (vtkMRMLNode* data = hierarchy->GetItemDataNode(descendant))
          {
            curves.emplace_back(data);
          }
        }
        hierarchy->RemoveItem(item, false, true);
        for (vtkMRMLNode* curve : curves)
        {
          scene->RemoveNode(curve);
        }
      }
    }
  }
  for (int i = 0; i < node->GetNumberOfBranchCurveNodes(); ++i)
  {
    if (vtkMRMLNode* curve = node->GetNthBranchCurveNode(i))
    {
      scene->RemoveNode(curve); // curves moved out of the folder by the user
    }
  }
  node->RemoveAllBranchCurveNodeIDs();
  vtkIdType rootFolder = vtkMRMLSubjectHierarchyNode::INVALID_ITEM_ID;
  if (hierarchy)
  {
    rootFolder = hierarchy->CreateFolderItem(hierarchy->GetSceneItemID(), base + " branches");
    hierarchy->SetItemAttribute(rootFolder, CurveFolderAttribute, node->GetID());
  }
  std::map<int, vtkIdType> branchFolders;
  for (const fc::CenterlineBranch& branch : centerline.Branches)
  {
    const std::string name = "Branch " + std::to_string(branch.Id) +
      (branch.EndBoundaryId >= 0 ? " (outlet " + std::to_string(branch.EndBoundaryId - fc::FirstOutletId + 1) + ")"
                                 : std::string());
    auto* curve = vtkMRMLMarkupsCurveNode::SafeDownCast(
      scene->AddNewNodeByClass("vtkMRMLMarkupsCurveNode", base + " " + name));
    vtkNew<vtkPoints> points;
    vtkNew<vtkDoubleArray> radius;
    const std::vector<double>& radii = !branch.Radius.empty() ? branch.Radius : branch.EquivalentRadius;
    for (size_t index : fc::CurveControlPointIndices(branch))
    {
      points->InsertNextPoint(branch.Points[index].data());
      radius->InsertNextValue(index < radii.size() ? radii[index] : 0.0);
    }
    curve->SetControlPointPositionsWorld(points);
    curve->SetLocked(true); // a result, not a drawing: unlock in Markups to edit
    curve->SetAttribute("FlowCenterline.BranchId", std::to_string(branch.Id).c_str());
    curve->SetAttribute("FlowCenterline.ParentBranchId", std::to_string(branch.ParentId).c_str());
    vtkNew<vtkMRMLStaticMeasurement> radiusMeasurement;
    radiusMeasurement->SetName("Radius");
    radiusMeasurement->SetUnits("mm");
    radiusMeasurement->SetPrintFormat("");
    radiusMeasurement->SetControlPointValues(radius);
    curve->AddMeasurement(radiusMeasurement);
    node->SetNthBranchCurveNodeID(node->GetNumberOfBranchCurveNodes(), curve->GetID());
    if (hierarchy)
    {
      const auto parent = branchFolders.find(branch.ParentId);
      const vtkIdType parentFolder = parent != branchFolders.end() ? parent->second : rootFolder;
      const vtkIdType folder = hierarchy->CreateFolderItem(parentFolder, name);
      branchFolders[branch.Id] = folder;
      // Slicer's subject-hierarchy plugins give every new node an item; a
      // bare scene (scripts, tests) has none yet.
      const vtkIdType item = hierarchy->GetItemByDataNode(curve);
      if (item != vtkMRMLSubjectHierarchyNode::INVALID_ITEM_ID)
      {
        hierarchy->SetItemParent(item, folder);
      }
      else
      {
        hierarchy->CreateItem(folder, curve);
      }
    }
  }

  // Measurements table, its point coordinates in RAS like everything in the scene.
  vtkMRMLTableNode* table = node->GetMeasurementsTableNode();
  if (!table)
  {
    table = vtkMRMLTableNode::SafeDownCast(scene->AddNewNodeByClass("vtkMRMLTableNode", base + " measurements"));
    node->SetMeasurementsTableNodeID(table->GetID());
  }
  table->SetAndObserveTable(fc::BuildMeasurementsTable(FlipMeasurements(result.Measurements)));
  table->SetUseColumnNameAsColumnHeader(true);

  // The flow field, for colouring by pressure or speed.
  if (node->GetCreateFlowModel())
  {
    vtkMRMLModelNode* flow = node->GetFlowModelNode();
    if (!flow)
    {
      flow = vtkMRMLModelNode::SafeDownCast(scene->AddNewNodeByClass("vtkMRMLModelNode", base + " flow"));
      node->SetFlowModelNodeID(flow->GetID());
    }
    vtkSmartPointer<vtkUnstructuredGrid> grid;
    grid.TakeReference(fc::NewFlowFieldGrid(result.Mesh, &result.Flow));
    FlipPointsAndVectors(grid, "velocity");
    flow->SetAndObserveMesh(grid);
    if (!flow->GetDisplayNode())
    {
      flow->CreateDefaultDisplayNodes();
      flow->GetDisplayNode()->SetVisibility(false); // inside the vessel: shown on demand
    }
    if (auto* display = vtkMRMLModelDisplayNode::SafeDownCast(flow->GetDisplayNode()))
    {
      display->SetActiveScalarName("pressure");
      display->SetScalarVisibility(true);
    }
  }

  // The centerline runs inside the vessel: an opaque vessel hides it. As
  // SlicerVMTK does, the input becomes see-through (unless the user already
  // made it so).
  vtkMRMLDisplayNode* inputDisplay = node->GetInputNode() ? node->GetInputNode()->GetDisplayNode() : nullptr;
  if (auto* segmentationDisplay = vtkMRMLSegmentationDisplayNode::SafeDownCast(inputDisplay))
  {
    if (segmentationDisplay->GetOpacity3D() >= 1.0)
    {
      segmentationDisplay->SetOpacity3D(InputOpacityAfterRun);
    }
  }
  else if (inputDisplay && inputDisplay->GetOpacity() >= 1.0)
  {
    inputDisplay->SetOpacity(InputOpacityAfterRun);
  }
}
