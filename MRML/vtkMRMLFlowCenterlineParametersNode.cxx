#include "vtkMRMLFlowCenterlineParametersNode.h"

#include "FlowCenterlinePipeline.h"

#include <vtkMRMLMarkupsFiducialNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLSegmentationNode.h>
#include <vtkMRMLTableNode.h>

#include <vtkCommand.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

namespace {
const char* const InputRole = "input";
const char* const EndpointsRole = "endpoints";
const char* const CenterlineModelRole = "centerlineModel";
const char* const MeasurementsTableRole = "measurementsTable";
const char* const FlowModelRole = "flowModel";
const char* const BranchCurveRole = "branchCurve";
} // namespace

vtkMRMLNodeNewMacro(vtkMRMLFlowCenterlineParametersNode);

vtkMRMLFlowCenterlineParametersNode::vtkMRMLFlowCenterlineParametersNode()
{
  this->HideFromEditors = 1;
  // The widget follows edits of the endpoints (moved, added, re-selected).
  vtkNew<vtkIntArray> endpointEvents;
  endpointEvents->InsertNextValue(vtkCommand::ModifiedEvent);
  this->AddNodeReferenceRole(InputRole, "inputNodeID");
  this->AddNodeReferenceRole(EndpointsRole, "endpointsNodeID", endpointEvents);
  this->AddNodeReferenceRole(CenterlineModelRole, "centerlineModelNodeID");
  this->AddNodeReferenceRole(MeasurementsTableRole, "measurementsTableNodeID");
  this->AddNodeReferenceRole(FlowModelRole, "flowModelNodeID");
  this->AddNodeReferenceRole(BranchCurveRole, "branchCurveNodeID");

  const fc::PipelineParameters defaults;
  this->NumberOfLevels = defaults.Centerline.NumberOfLevels;
  this->LinkRadiusFactor = defaults.Centerline.Tree.LinkRadiusFactor;
  this->ThinningAngle = defaults.Centerline.Tree.ThinningAngleDegrees;
  this->ThinningDistanceFactor = defaults.Centerline.Tree.ThinningDistanceFactor;
  this->RetetrahedralizeSamples = defaults.Centerline.RetetrahedralizeSamples;
  this->MinimumTetrahedronQuality = defaults.Centerline.MinimumTetrahedronQuality;
  this->CellsAcrossDiameter = defaults.Mesh.CellsAcrossDiameter;
  this->CheckSelfIntersections = defaults.Mesh.CheckSelfIntersections;
  this->NavierStokes = defaults.Flow.FlowModel == fc::FlowParameters::Model::NavierStokes;
  this->Viscosity = defaults.Flow.Viscosity;
  this->Density = defaults.Flow.Density;
  this->InletSpeed = defaults.Flow.InletSpeed;
  this->CreateFlowModel = false;
}

vtkMRMLFlowCenterlineParametersNode::~vtkMRMLFlowCenterlineParametersNode() = default;

void vtkMRMLFlowCenterlineParametersNode::ReadXMLAttributes(const char** atts)
{
  MRMLNodeModifyBlocker blocker(this);
  this->Superclass::ReadXMLAttributes(atts);
  vtkMRMLReadXMLBeginMacro(atts);
  vtkMRMLReadXMLStdStringMacro(inputSegmentID, InputSegmentID);
  vtkMRMLReadXMLIntMacro(numberOfLevels, NumberOfLevels);
  vtkMRMLReadXMLFloatMacro(linkRadiusFactor, LinkRadiusFactor);
  vtkMRMLReadXMLFloatMacro(thinningAngle, ThinningAngle);
  vtkMRMLReadXMLFloatMacro(thinningDistanceFactor, ThinningDistanceFactor);
  vtkMRMLReadXMLBooleanMacro(retetrahedralizeSamples, RetetrahedralizeSamples);
  vtkMRMLReadXMLFloatMacro(minimumTetrahedronQuality, MinimumTetrahedronQuality);
  vtkMRMLReadXMLFloatMacro(cellsAcrossDiameter, CellsAcrossDiameter);
  vtkMRMLReadXMLBooleanMacro(checkSelfIntersections, CheckSelfIntersections);
  vtkMRMLReadXMLBooleanMacro(navierStokes, NavierStokes);
  vtkMRMLReadXMLFloatMacro(viscosity, Viscosity);
  vtkMRMLReadXMLFloatMacro(density, Density);
  vtkMRMLReadXMLFloatMacro(inletSpeed, InletSpeed);
  vtkMRMLReadXMLBooleanMacro(createFlowModel, CreateFlowModel);
  vtkMRMLReadXMLEndMacro();
}

void vtkMRMLFlowCenterlineParametersNode::WriteXML(ostream& of, int indent)
{
  this->Superclass::WriteXML(of, indent);
  vtkMRMLWriteXMLBeginMacro(of);
  vtkMRMLWriteXMLStdStringMacro(inputSegmentID, InputSegmentID);
  vtkMRMLWriteXMLIntMacro(numberOfLevels, NumberOfLevels);
  vtkMRMLWriteXMLFloatMacro(linkRadiusFactor, LinkRadiusFactor);
  vtkMRMLWriteXMLFloatMacro(thinningAngle, ThinningAngle);
  vtkMRMLWriteXMLFloatMacro(thinningDistanceFactor, ThinningDistanceFactor);
  vtkMRMLWriteXMLBooleanMacro(retetrahedralizeSamples, RetetrahedralizeSamples);
  vtkMRMLWriteXMLFloatMacro(minimumTetrahedronQuality, MinimumTetrahedronQuality);
  vtkMRMLWriteXMLFloatMacro(cellsAcrossDiameter, CellsAcrossDiameter);
  vtkMRMLWriteXMLBooleanMacro(checkSelfIntersections, CheckSelfIntersections);
  vtkMRMLWriteXMLBooleanMacro(navierStokes, NavierStokes);
  vtkMRMLWriteXMLFloatMacro(viscosity, Viscosity);
  vtkMRMLWriteXMLFloatMacro(density, Density);
  vtkMRMLWriteXMLFloatMacro(inletSpeed, InletSpeed);
  vtkMRMLWriteXMLBooleanMacro(createFlowModel, CreateFlowModel);
  vtkMRMLWriteXMLEndMacro();
}

void vtkMRMLFlowCenterlineParametersNode::CopyContent(vtkMRMLNode* anode, bool deepCopy)
{
  MRMLNodeModifyBlocker blocker(this);
  this->Superclass::CopyContent(anode, deepCopy);
  vtkMRMLCopyBeginMacro(anode);
  vtkMRMLCopyStdStringMacro(InputSegmentID);
  vtkMRMLCopyIntMacro(NumberOfLevels);
  vtkMRMLCopyFloatMacro(LinkRadiusFactor);
  vtkMRMLCopyFloatMacro(ThinningAngle);
  vtkMRMLCopyFloatMacro(ThinningDistanceFactor);
  vtkMRMLCopyBooleanMacro(RetetrahedralizeSamples);
  vtkMRMLCopyFloatMacro(MinimumTetrahedronQuality);
  vtkMRMLCopyFloatMacro(CellsAcrossDiameter);
  vtkMRMLCopyBooleanMacro(CheckSelfIntersections);
  vtkMRMLCopyBooleanMacro(NavierStokes);
  vtkMRMLCopyFloatMacro(Viscosity);
  vtkMRMLCopyFloatMacro(Density);
  vtkMRMLCopyFloatMacro(InletSpeed);
  vtkMRMLCopyBooleanMacro(CreateFlowModel);
  vtkMRMLCopyEndMacro();
}

void vtkMRMLFlowCenterlineParametersNode::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkMRMLPrintBeginMacro(os, indent);
  vtkMRMLPrintStdStringMacro(InputSegmentID);
  vtkMRMLPrintIntMacro(NumberOfLevels);
  vtkMRMLPrintFloatMacro(LinkRadiusFactor);
  vtkMRMLPrintFloatMacro(ThinningAngle);
  vtkMRMLPrintFloatMacro(ThinningDistanceFactor);
  vtkMRMLPrintBooleanMacro(RetetrahedralizeSamples);
  vtkMRMLPrintFloatMacro(MinimumTetrahedronQuality);
  vtkMRMLPrintFloatMacro(CellsAcrossDiameter);
  vtkMRMLPrintBooleanMacro(CheckSelfIntersections);
  vtkMRMLPrintBooleanMacro(NavierStokes);
  vtkMRMLPrintFloatMacro(Viscosity);
  vtkMRMLPrintFloatMacro(Density);
  vtkMRMLPrintFloatMacro(InletSpeed);
  vtkMRMLPrintBooleanMacro(CreateFlowModel);
  vtkMRMLPrintEndMacro();
}

void vtkMRMLFlowCenterlineParametersNode::SetInputNodeID(const char* nodeID)
{
  this->SetNodeReferenceID(InputRole, nodeID);
}

const char* vtkMRMLFlowCenterlineParametersNode::GetInputNodeID()
{
  return this->GetNodeReferenceID(InputRole);
}

vtkMRMLDisplayableNode* vtkMRMLFlowCenterlineParametersNode::GetInputNode()
{
  vtkMRMLNode* node = this->GetNodeReference(InputRole);
  if (vtkMRMLModelNode::SafeDownCast(node) || vtkMRMLSegmentationNode::SafeDownCast(node))
  {
    return vtkMRMLDisplayableNode::SafeDownCast(node);
  }
  return nullptr;
}

void vtkMRMLFlowCenterlineParametersNode::SetEndpointsNodeID(const char* nodeID)
{
  this->SetAndObserveNodeReferenceID(EndpointsRole, nodeID);
}

const char* vtkMRMLFlowCenterlineParametersNode::GetEndpointsNodeID()
{
  return this->GetNodeReferenceID(EndpointsRole);
}

vtkMRMLMarkupsFiducialNode* vtkMRMLFlowCenterlineParametersNode::GetEndpointsNode()
{
  return vtkMRMLMarkupsFiducialNode::SafeDownCast(this->GetNodeReference(EndpointsRole));
}

void vtkMRMLFlowCenterlineParametersNode::SetCenterlineModelNodeID(const char* nodeID)
{
  this->SetNodeReferenceID(CenterlineModelRole, nodeID);
}

const char* vtkMRMLFlowCenterlineParametersNode::GetCenterlineModelNodeID()
{
  return this->GetNodeReferenceID(CenterlineModelRole);
}

vtkMRMLModelNode* vtkMRMLFlowCenterlineParametersNode::GetCenterlineModelNode()
{
  return vtkMRMLModelNode::SafeDownCast(this->GetNodeReference(CenterlineModelRole));
}

void vtkMRMLFlowCenterlineParametersNode::SetMeasurementsTableNodeID(const char* nodeID)
{
  this->SetNodeReferenceID(MeasurementsTableRole, nodeID);
}

const char* vtkMRMLFlowCenterlineParametersNode::GetMeasurementsTableNodeID()
{
  return this->GetNodeReferenceID(MeasurementsTableRole);
}

vtkMRMLTableNode* vtkMRMLFlowCenterlineParametersNode::GetMeasurementsTableNode()
{
  return vtkMRMLTableNode::SafeDownCast(this->GetNodeReference(MeasurementsTableRole));
}

void vtkMRMLFlowCenterlineParametersNode::SetFlowModelNodeID(const char* nodeID)
{
  this->SetNodeReferenceID(FlowModelRole, nodeID);
}

const char* vtkMRMLFlowCenterlineParametersNode::GetFlowModelNodeID()
{
  return this->GetNodeReferenceID(FlowModelRole);
}

vtkMRMLModelNode* vtkMRMLFlowCenterlineParametersNode::GetFlowModelNode()
{
  return vtkMRMLModelNode::SafeDownCast(this->GetNodeReference(FlowModelRole));
}

void vtkMRMLFlowCenterlineParametersNode::SetNthBranchCurveNodeID(int n, const char* nodeID)
{
  this->SetNthNodeReferenceID(BranchCurveRole, n, nodeID);
}

void vtkMRMLFlowCenterlineParametersNode::RemoveAllBranchCurveNodeIDs()
{
  this->RemoveNodeReferenceIDs(BranchCurveRole);
}

int vtkMRMLFlowCenterlineParametersNode::GetNumberOfBranchCurveNodes()
{
  return this->GetNumberOfNodeReferences(BranchCurveRole);
}

const char* vtkMRMLFlowCenterlineParametersNode::GetNthBranchCurveNodeID(int n)
{
  return this->GetNthNodeReferenceID(BranchCurveRole, n);
}

vtkMRMLNode* vtkMRMLFlowCenterlineParametersNode::GetNthBranchCurveNode(int n)
{
  return this->GetNthNodeReference(BranchCurveRole, n);
}
