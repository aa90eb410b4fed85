// The parameter node: the generic MRML node test, every parameter's set/get,
// and a scene saved to XML and loaded back with its parameters and references.
#include "vtkMRMLFlowCenterlineParametersNode.h"

#include "FlowCenterlinePipeline.h"

#include <vtkMRMLCoreTestingMacros.h>
#include <vtkMRMLMarkupsFiducialNode.h>
#include <vtkMRMLModelNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLTableNode.h>

#include <vtkNew.h>

#include <cmath>
#include <iostream>

namespace {
void RegisterNodeClasses(vtkMRMLScene* scene)
{
  vtkNew<vtkMRMLFlowCenterlineParametersNode> parameters;
  scene->RegisterNodeClass(parameters);
  vtkNew<vtkMRMLMarkupsFiducialNode> fiducials;
  scene->RegisterNodeClass(fiducials);
}

int SceneRoundTrip()
{
  vtkNew<vtkMRMLScene> scene;
  RegisterNodeClasses(scene);
  vtkMRMLNode* model = scene->AddNewNodeByClass("vtkMRMLModelNode", "vessel");
  vtkMRMLNode* endpoints = scene->AddNewNodeByClass("vtkMRMLMarkupsFiducialNode", "ends");
  vtkMRMLNode* table = scene->AddNewNodeByClass("vtkMRMLTableNode", "measurements");
  vtkMRMLNode* curve0 = scene->AddNewNodeByClass("vtkMRMLModelNode", "curve 0");
  vtkMRMLNode* curve1 = scene->AddNewNodeByClass("vtkMRMLModelNode", "curve 1");
  auto* node = vtkMRMLFlowCenterlineParametersNode::SafeDownCast(
    scene->AddNewNodeByClass("vtkMRMLFlowCenterlineParametersNode", "run"));
  CHECK_NOT_NULL(node);
  node->SetInputNodeID(model->GetID());
  node->SetInputSegmentID("Segment_1");
  node->SetEndpointsNodeID(endpoints->GetID());
  node->SetMeasurementsTableNodeID(table->GetID());
  node->SetNthBranchCurveNodeID(0, curve0->GetID());
  node->SetNthBranchCurveNodeID(1, curve1->GetID());
  node->SetNumberOfLevels(42);
  node->SetLinkRadiusFactor(3.25);
  node->SetThinningAngle(60.5);
  node->SetThinningDistanceFactor(0.125);
  node->SetRetetrahedralizeSamples(true);
  node->SetMinimumTetrahedronQuality(0.2);
  node->SetCellsAcrossDiameter(7.5);
  node->SetCheckSelfIntersections(false);
  node->SetNavierStokes(true);
  node->SetViscosity(4e-3);
  node->SetDensity(1050);
  node->SetInletSpeed(250);
  node->SetCreateFlowModel(true);

  scene->SetSaveToXMLString(1);
  scene->Commit();
  const std::string xml = scene->GetSceneXMLString();

  vtkNew<vtkMRMLScene> loaded;
  RegisterNodeClasses(loaded);
  loaded->SetLoadFromXMLString(1);
  loaded->SetSceneXMLString(xml);
  loaded->Import();
  auto* back = vtkMRMLFlowCenterlineParametersNode::SafeDownCast(
    loaded->GetFirstNodeByClass("vtkMRMLFlowCenterlineParametersNode"));
  CHECK_NOT_NULL(back);
  CHECK_NOT_NULL(back->GetInputNode());
  CHECK_STD_STRING(back->GetInputNode()->GetName(), "vessel");
  CHECK_STD_STRING(back->GetInputSegmentID(), "Segment_1");
  CHECK_NOT_NULL(back->GetEndpointsNode());
  CHECK_STD_STRING(back->GetEndpointsNode()->GetName(), "ends");
  CHECK_NOT_NULL(back->GetMeasurementsTableNode());
  CHECK_NULL(back->GetCenterlineModelNode());
  CHECK_INT(back->GetNumberOfBranchCurveNodes(), 2);
  CHECK_STD_STRING(back->GetNthBranchCurveNode(1)->GetName(), "curve 1");
  CHECK_INT(back->GetNumberOfLevels(), 42);
  CHECK_DOUBLE(back->GetLinkRadiusFactor(), 3.25);
  CHECK_DOUBLE(back->GetThinningAngle(), 60.5);
  CHECK_DOUBLE(back->GetThinningDistanceFactor(), 0.125);
  CHECK_BOOL(back->GetRetetrahedralizeSamples(), true);
  CHECK_DOUBLE(back->GetMinimumTetrahedronQuality(), 0.2);
  CHECK_DOUBLE(back->GetCellsAcrossDiameter(), 7.5);
  CHECK_BOOL(back->GetCheckSelfIntersections(), false);
  CHECK_BOOL(back->GetNavierStokes(), true);
  CHECK_DOUBLE_TOLERANCE(back->GetViscosity(), 4e-3, 1e-12);
  CHECK_DOUBLE(back->GetDensity(), 1050);
  CHECK_DOUBLE(back->GetInletSpeed(), 250);
  CHECK_BOOL(back->GetCreateFlowModel(), true);
  return EXIT_SUCCESS;
}

int DefaultsAreThePipelines()
{
  vtkNew<vtkMRMLFlowCenterlineParametersNode> node;
  const fc::PipelineParameters defaults;
  CHECK_INT(node->GetNumberOfLevels(), defaults.Centerline.NumberOfLevels);
  CHECK_DOUBLE(node->GetLinkRadiusFactor(), defaults.Centerline.Tree.LinkRadiusFactor);
  CHECK_DOUBLE(node->GetThinningAngle(), defaults.Centerline.Tree.ThinningAngleDegrees);
  CHECK_DOUBLE(node->GetCellsAcrossDiameter(), defaults.Mesh.CellsAcrossDiameter);
  CHECK_BOOL(node->GetCheckSelfIntersections(), defaults.Mesh.CheckSelfIntersections);
  CHECK_DOUBLE(node->GetViscosity(), defaults.Flow.Viscosity);
  CHECK_BOOL(node->GetNavierStokes(), false);
  CHECK_BOOL(node->GetCreateFlowModel(), false);
  return EXIT_SUCCESS;
}
} // namespace

int vtkMRMLFlowCenterlineParametersNodeTest1(int, char*[])
{
  vtkNew<vtkMRMLFlowCenterlineParametersNode> node1;
  EXERCISE_ALL_BASIC_MRML_METHODS(node1.GetPointer());

  TEST_SET_GET_INT_RANGE(node1.GetPointer(), NumberOfLevels, 0, 200);
  TEST_SET_GET_DOUBLE_RANGE(node1.GetPointer(), LinkRadiusFactor, 0.5, 10.0);
  TEST_SET_GET_DOUBLE_RANGE(node1.GetPointer(), ThinningAngle, 0.0, 180.0);
  TEST_SET_GET_DOUBLE_RANGE(node1.GetPointer(), ThinningDistanceFactor, 0.0, 2.0);
  TEST_SET_GET_BOOLEAN(node1.GetPointer(), RetetrahedralizeSamples);
  TEST_SET_GET_DOUBLE_RANGE(node1.GetPointer(), MinimumTetrahedronQuality, 0.0, 1.0);
  TEST_SET_GET_DOUBLE_RANGE(node1.GetPointer(), CellsAcrossDiameter, 4.0, 30.0);
  TEST_SET_GET_BOOLEAN(node1.GetPointer(), CheckSelfIntersections);
  TEST_SET_GET_BOOLEAN(node1.GetPointer(), NavierStokes);
  TEST_SET_GET_DOUBLE_RANGE(node1.GetPointer(), Viscosity, 1e-3, 1e-2);
  TEST_SET_GET_DOUBLE_RANGE(node1.GetPointer(), Density, 900.0, 1200.0);
  TEST_SET_GET_DOUBLE_RANGE(node1.GetPointer(), InletSpeed, 1.0, 1000.0);
  TEST_SET_GET_BOOLEAN(node1.GetPointer(), CreateFlowModel);

  CHECK_EXIT_SUCCESS(DefaultsAreThePipelines());
  CHECK_EXIT_SUCCESS(SceneRoundTrip());
  std::cout << "vtkMRMLFlowCenterlineParametersNodeTest1: parameters and references survive save and load" << std::endl;
  return EXIT_SUCCESS;
}
