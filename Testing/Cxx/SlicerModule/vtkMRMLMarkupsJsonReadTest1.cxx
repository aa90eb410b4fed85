// The curves and the endpoint list that `flowcenterline extract` writes load
// with Slicer's own Markups JSON reader (vtkMRMLMarkupsJsonStorageNode), not
// only with ours: the right node class, the control points where they were
// written (LPS in the file, RAS in the scene), the per-point Radius values,
// and the inlet unselected.
#include "Markups.h"

#include <vtkMRMLMarkupsCurveNode.h>
#include <vtkMRMLMarkupsFiducialNode.h>
#include <vtkMRMLMarkupsJsonStorageNode.h>
#include <vtkMRMLScene.h>
#include <vtkMRMLSelectionNode.h>
#include <vtkSlicerMarkupsLogic.h>

#include <vtkDoubleArray.h>
#include <vtkMRMLMeasurement.h>
#include <vtkNew.h>

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <iostream>
#include <string>

#define FC_MARKUPS_CHECK(condition)                                                                \
  if (!(condition))                                                                               \
  {                                                                                               \
    std::cerr << __FILE__ << ":" << __LINE__ << ": failed: " #condition << std::endl;             \
    return EXIT_FAILURE;                                                                          \
  }

int vtkMRMLMarkupsJsonReadTest1(int argc, char* argv[])
{
  const std::string folder =
    (argc > 1 ? std::string(argv[1]) : vtksys::SystemTools::GetCurrentWorkingDirectory()) + "/MarkupsJsonReadTest";
  vtksys::SystemTools::RemoveADirectory(folder);
  vtksys::SystemTools::MakeDirectory(folder);

  // A helical branch with a radius that changes along it, then a child.
  fc::CenterlineResult result;
  fc::CenterlineBranch trunk;
  for (int i = 0; i <= 60; ++i)
  {
    const double t = i / 60.0;
    trunk.Points.emplace_back(10.0 + 5.0 * std::cos(3 * t), -20.0 + 5.0 * std::sin(3 * t), 30.0 + 40.0 * t);
    trunk.Radius.push_back(2.0 - t);
    trunk.EquivalentRadius.push_back(2.1 - t);
    trunk.Pressure.push_back(10.0 * (1 - t));
    trunk.Abscissa.push_back(0);
  }
  fc::CenterlineBranch child = trunk;
  child.Id = 1;
  child.ParentId = 0;
  child.EndBoundaryId = fc::FirstOutletId;
  trunk.ChildIds.push_back(1);
  result.Branches = { trunk, child };
  const std::vector<std::string> files = fc::WriteBranchCurveMarkups(result, folder + "/curves");
  FC_MARKUPS_CHECK(files.size() == 2);

  vtkNew<vtkMRMLScene> scene;
  vtkNew<vtkMRMLSelectionNode> selection;
  scene->AddNode(selection);
  vtkNew<vtkSlicerMarkupsLogic> markupsLogic;
  markupsLogic->SetMRMLScene(scene);

  vtkNew<vtkMRMLMarkupsJsonStorageNode> storage;
  scene->AddNode(storage);
  storage->SetFileName(files[0].c_str());
  vtkMRMLMarkupsNode* read = storage->AddNewMarkupsNodeFromFile(files[0].c_str());
  auto* curve = vtkMRMLMarkupsCurveNode::SafeDownCast(read);
  FC_MARKUPS_CHECK(curve != nullptr);
  const std::vector<size_t> indices = fc::CurveControlPointIndices(trunk);
  FC_MARKUPS_CHECK(curve->GetNumberOfControlPoints() == static_cast<int>(indices.size()));
  double largest = 0;
  for (size_t k = 0; k < indices.size(); ++k)
  {
    double ras[3];
    curve->GetNthControlPointPosition(static_cast<int>(k), ras);
    const Eigen::Vector3d& lps = trunk.Points[indices[k]];
    largest = std::max({ largest, std::abs(ras[0] + lps.x()), std::abs(ras[1] + lps.y()), std::abs(ras[2] - lps.z()) });
  }
  std::cout << "largest control point difference: " << largest << " mm over " << indices.size() << " points" << std::endl;
  FC_MARKUPS_CHECK(largest < 1e-3);
  // The per-point radius, as Slicer's measurement framework holds it.
  vtkMRMLMeasurement* radius = curve->GetMeasurement("Radius");
  FC_MARKUPS_CHECK(radius != nullptr);
  FC_MARKUPS_CHECK(radius->GetControlPointValues() != nullptr);
  FC_MARKUPS_CHECK(radius->GetControlPointValues()->GetNumberOfTuples() == static_cast<vtkIdType>(indices.size()));
  FC_MARKUPS_CHECK(std::abs(radius->GetControlPointValues()->GetComponent(0, 0) - trunk.Radius[indices[0]]) < 1e-6);
  FC_MARKUPS_CHECK(std::abs(radius->GetControlPointValues()->GetComponent(indices.size() - 1, 0) -
                     trunk.Radius[indices.back()]) < 1e-6);

  // The endpoint list: inlet unselected, outlets selected, as SlicerVMTK takes them.
  fc::Boundary inlet, outlet;
  inlet.Id = fc::InletId;
  inlet.Name = "inlet";
  inlet.Center = Eigen::Vector3d(1, 2, 3);
  outlet.Id = fc::FirstOutletId;
  outlet.Name = "outlet 1";
  outlet.Center = Eigen::Vector3d(4, 5, 6);
  result.Boundaries = { inlet, outlet };
  const std::string endpointsFile = folder + "/endpoints.mrk.json";
  fc::WriteEndpointMarkups(result, endpointsFile);
  vtkNew<vtkMRMLMarkupsJsonStorageNode> endpointStorage;
  scene->AddNode(endpointStorage);
  auto* endpoints = vtkMRMLMarkupsFiducialNode::SafeDownCast(endpointStorage->AddNewMarkupsNodeFromFile(endpointsFile.c_str()));
  FC_MARKUPS_CHECK(endpoints != nullptr);
  FC_MARKUPS_CHECK(endpoints->GetNumberOfControlPoints() == 2);
  FC_MARKUPS_CHECK(!endpoints->GetNthControlPointSelected(0));
  FC_MARKUPS_CHECK(endpoints->GetNthControlPointSelected(1));
  double ras[3];
  endpoints->GetNthControlPointPosition(1, ras);
  FC_MARKUPS_CHECK(std::abs(ras[0] + 4) < 1e-6 && std::abs(ras[1] + 5) < 1e-6 && std::abs(ras[2] - 6) < 1e-6);
  return EXIT_SUCCESS;
}
