#pragma once
// What the filter tests share: the phantom and parameters both sides run
// with, the reference run through fc::FlowCenterlinePipeline, a bit-for-bit
// comparison of two polydata, and an observer that records VTK events.
#include "BranchingPhantoms.h"
#include "CenterlinePolyData.h"
#include "FlowCenterlinePipeline.h"
#include "TubePhantoms.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace fctest {

// The Y of the pipeline's phantom tests, meshed as they mesh it (the surface
// kept as given, no self-intersection check).
inline fc::Phantom FilterPhantom()
{
  return fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 6.0, 6.0, 24);
}

inline fc::PipelineParameters FilterPipelineParameters(const fc::Phantom& phantom)
{
  fc::PipelineParameters parameters;
  parameters.Endpoints = phantom.Endpoints;
  parameters.Mesh.CellsAcrossDiameter = 6;
  parameters.Mesh.MinimumCellsAcrossDiameter = 2;
  parameters.Mesh.CheckSelfIntersections = false;
  return parameters;
}

inline vtkSmartPointer<vtkPoints> EndpointPoints(const std::vector<Eigen::Vector3d>& endpoints)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble(); // float points would round the endpoints the pipeline gets
  for (const Eigen::Vector3d& p : endpoints)
  {
    points->InsertNextPoint(p.data());
  }
  return points;
}

inline bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// Every array of `expected` is in `actual` with the same tuples, bit for bit.
inline bool SameArrays(vtkFieldData* expected, vtkFieldData* actual, const char* what)
{
  if (expected->GetNumberOfArrays() != actual->GetNumberOfArrays())
  {
    std::fprintf(stderr, "%s: %d arrays, expected %d\n", what, actual->GetNumberOfArrays(), expected->GetNumberOfArrays());
    return false;
  }
  for (int a = 0; a < expected->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* e = expected->GetArray(a);
    vtkDataArray* b = e ? actual->GetArray(e->GetName()) : nullptr;
    if (!e)
    {
      continue;
    }
    if (!b || b->GetNumberOfTuples() != e->GetNumberOfTuples() || b->GetNumberOfComponents() != e->GetNumberOfComponents() ||
      b->GetDataType() != e->GetDataType())
    {
      std::fprintf(stderr, "%s: array %s missing or of another shape or type\n", what, e->GetName());
      return false;
    }
    for (vtkIdType i = 0; i < e->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < e->GetNumberOfComponents(); ++c)
      {
        if (!SameBits(e->GetComponent(i, c), b->GetComponent(i, c)))
        {
          std::fprintf(stderr, "%s: %s[%lld][%d] = %.17g, expected %.17g\n", what, e->GetName(),
            static_cast<long long>(i), c, b->GetComponent(i, c), e->GetComponent(i, c));
          return false;
        }
      }
    }
  }
  return true;
}

// Same points (bit for bit), same lines and polygons, same point and cell arrays.
inline bool SamePolyData(vtkPolyData* expected, vtkPolyData* actual, const char* what)
{
  if (!actual || actual->GetNumberOfPoints() != expected->GetNumberOfPoints() ||
    actual->GetNumberOfCells() != expected->GetNumberOfCells())
  {
    std::fprintf(stderr, "%s: %lld points and %lld cells, expected %lld and %lld\n", what,
      actual ? static_cast<long long>(actual->GetNumberOfPoints()) : -1LL,
      actual ? static_cast<long long>(actual->GetNumberOfCells()) : -1LL,
      static_cast<long long>(expected->GetNumberOfPoints()), static_cast<long long>(expected->GetNumberOfCells()));
    return false;
  }
  for (vtkIdType i = 0; i < expected->GetNumberOfPoints(); ++i)
  {
    double e[3], a[3];
    expected->GetPoint(i, e);
    actual->GetPoint(i, a);
    if (!SameBits(e[0], a[0]) || !SameBits(e[1], a[1]) || !SameBits(e[2], a[2]))
    {
      std::fprintf(stderr, "%s: point %lld differs\n", what, static_cast<long long>(i));
      return false;
    }
  }
  for (vtkIdType c = 0; c < expected->GetNumberOfCells(); ++c)
  {
    vtkNew<vtkIdList> ie, ia;
    expected->GetCellPoints(c, ie);
    actual->GetCellPoints(c, ia);
    const vtkIdType ne = ie->GetNumberOfIds(), na = ia->GetNumberOfIds();
    if (ne != na || expected->GetCellType(c) != actual->GetCellType(c))
    {
      std::fprintf(stderr, "%s: cell %lld differs\n", what, static_cast<long long>(c));
      return false;
    }
    for (vtkIdType k = 0; k < ne; ++k)
    {
      if (ie->GetId(k) != ia->GetId(k))
      {
        std::fprintf(stderr, "%s: cell %lld differs\n", what, static_cast<long long>(c));
        return false;
      }
    }
  }
  return SameArrays(expected->GetPointData(), actual->GetPointData(), what) &&
    SameArrays(expected->GetCellData(), actual->GetCellData(), what);
}

// Records ProgressEvent values and ErrorEvent messages of the objects it observes.
class EventRecorder : public vtkCommand {
public:
  static EventRecorder* New() { return new EventRecorder; }
  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    if (event == vtkCommand::ProgressEvent && callData)
    {
      this->Progress.push_back(*static_cast<double*>(callData));
    }
    else if (event == vtkCommand::ErrorEvent)
    {
      this->Errors.push_back(callData ? static_cast<const char*>(callData) : "");
    }
  }
  bool Monotonic() const
  {
    for (size_t i = 1; i < this->Progress.size(); ++i)
    {
      if (this->Progress[i] < this->Progress[i - 1])
      {
        return false;
      }
    }
    return true;
  }
  std::vector<double> Progress;
  std::vector<std::string> Errors;
};

} // namespace fctest
