#pragma once
// Everything a Flow Centerline run needs and leaves, saved with the scene:
// the input (a model, or a segmentation and one of its segments), the
// endpoint point list (unselected point: inlet, selected points: outlets, as
// SlicerVMTK takes them), the parameters of the Advanced section, and the
// output nodes the last run wrote (created when missing).
//
// Parameter defaults are those of fc::PipelineParameters, so a run from a new
// node gives what `flowcenterline extract` gives.
#include "vtkMRMLNode.h"
#include "vtkSlicerFlowCenterlineModuleMRMLExport.h"

#include <string>

class vtkMRMLDisplayableNode;
class vtkMRMLMarkupsFiducialNode;
class vtkMRMLModelNode;
class vtkMRMLTableNode;

class VTK_SLICER_FLOWCENTERLINE_MODULE_MRML_EXPORT vtkMRMLFlowCenterlineParametersNode : public vtkMRMLNode
{
public:
  static vtkMRMLFlowCenterlineParametersNode* New();
  vtkTypeMacro(vtkMRMLFlowCenterlineParametersNode, vtkMRMLNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkMRMLNode* CreateNodeInstance() override;
  const char* GetNodeTagName() override { return "FlowCenterlineParameters"; }
  void ReadXMLAttributes(const char** atts) override;
  void WriteXML(ostream& of, int indent) override;
  vtkMRMLCopyContentMacro(vtkMRMLFlowCenterlineParametersNode);

  // Input: a vtkMRMLModelNode (closed or open-ended vessel surface) or a
  // vtkMRMLSegmentationNode with InputSegmentID naming the vessel segment.
  void SetInputNodeID(const char* nodeID);
  const char* GetInputNodeID();
  vtkMRMLDisplayableNode* GetInputNode();
  vtkSetMacro(InputSegmentID, std::string);
  vtkGetMacro(InputSegmentID, std::string);

  void SetEndpointsNodeID(const char* nodeID);
  const char* GetEndpointsNodeID();
  vtkMRMLMarkupsFiducialNode* GetEndpointsNode();

  // Outputs.
  void SetCenterlineModelNodeID(const char* nodeID);
  const char* GetCenterlineModelNodeID();
  vtkMRMLModelNode* GetCenterlineModelNode();
  void SetMeasurementsTableNodeID(const char* nodeID);
  const char* GetMeasurementsTableNodeID();
  vtkMRMLTableNode* GetMeasurementsTableNode();
  // Written only when CreateFlowModel is on.
  void SetFlowModelNodeID(const char* nodeID);
  const char* GetFlowModelNodeID();
  vtkMRMLModelNode* GetFlowModelNode();
  // One curve per branch segment, in branch order.
  void SetNthBranchCurveNodeID(int n, const char* nodeID);
  void RemoveAllBranchCurveNodeIDs();
  int GetNumberOfBranchCurveNodes();
  const char* GetNthBranchCurveNodeID(int n);
  vtkMRMLNode* GetNthBranchCurveNode(int n);

  // Parameters (units as in flowcenterline --help).
  vtkSetMacro(NumberOfLevels, int); // 0: follow the geometry
  vtkGetMacro(NumberOfLevels, int);
  vtkSetMacro(LinkRadiusFactor, double); // R' / local radius
  vtkGetMacro(LinkRadiusFactor, double);
  vtkSetMacro(ThinningAngle, double); // Thres1, degrees
  vtkGetMacro(ThinningAngle, double);
  vtkSetMacro(ThinningDistanceFactor, double); // Thres2 / local radius
  vtkGetMacro(ThinningDistanceFactor, double);
  vtkSetMacro(RetetrahedralizeSamples, bool); // the paper's Delaunay of the pressure samples
  vtkGetMacro(RetetrahedralizeSamples, bool);
  vtkBooleanMacro(RetetrahedralizeSamples, bool);
  vtkSetMacro(MinimumTetrahedronQuality, double); // q'
  vtkGetMacro(MinimumTetrahedronQuality, double);
  vtkSetMacro(CellsAcrossDiameter, double);
  vtkGetMacro(CellsAcrossDiameter, double);
  vtkSetMacro(CheckSelfIntersections, bool);
  vtkGetMacro(CheckSelfIntersections, bool);
  vtkBooleanMacro(CheckSelfIntersections, bool);
  vtkSetMacro(NavierStokes, bool); // off: Stokes flow
  vtkGetMacro(NavierStokes, bool);
  vtkBooleanMacro(NavierStokes, bool);
  vtkSetMacro(Viscosity, double); // Pa*s
  vtkGetMacro(Viscosity, double);
  vtkSetMacro(Density, double); // kg/m^3
  vtkGetMacro(Density, double);
  vtkSetMacro(InletSpeed, double); // mm/s
  vtkGetMacro(InletSpeed, double);
  vtkSetMacro(CreateFlowModel, bool);
  vtkGetMacro(CreateFlowModel, bool);
  vtkBooleanMacro(CreateFlowModel, bool);

protected:
  vtkMRMLFlowCenterlineParametersNode();
  ~vtkMRMLFlowCenterlineParametersNode() override;
  vtkMRMLFlowCenterlineParametersNode(const vtkMRMLFlowCenterlineParametersNode&) = delete;
  void operator=(const vtkMRMLFlowCenterlineParametersNode&) = delete;

  std::string InputSegmentID;
  int NumberOfLevels;
  double LinkRadiusFactor;
  double ThinningAngle;
  double ThinningDistanceFactor;
  bool RetetrahedralizeSamples;
  double MinimumTetrahedronQuality;
  double CellsAcrossDiameter;
  bool CheckSelfIntersections;
  bool NavierStokes;
  double Viscosity;
  double Density;
  double InletSpeed;
  bool CreateFlowModel;
};
