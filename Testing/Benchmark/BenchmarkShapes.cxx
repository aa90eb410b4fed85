#include "BenchmarkShapes.h"

#include "BranchingPhantoms.h"
#include "CappedSurface.h"
#include "Errors.h"
#include "MarchingCubesPhantoms.h"
#include "NamedPhantoms.h"
#include "SurfaceReader.h"
#include "SweptTube.h"
#include "TubePhantoms.h"

#include <Eigen/Geometry>
#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkDecimatePro.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkQuadricDecimation.h>
#include <vtkTriangleFilter.h>

#include <cmath>

namespace fcbench {

namespace {

// The wall of a phantom without its flat caps: an open surface as scanners
// and modelling tools give, endpoints at the cap centres.
vtkSmartPointer<vtkPolyData> OpenWall(const fc::Phantom& phantom)
{
  vtkPolyData* capped = phantom.Capped.Surface;
  vtkDataArray* tags = capped->GetCellData()->GetArray(fc::BoundaryIdArrayName);
  vtkNew<vtkPolyData> wall;
  wall->SetPoints(capped->GetPoints());
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < capped->GetNumberOfCells(); ++c)
  {
    if (static_cast<int>(tags->GetTuple1(c)) == fc::WallId)
    {
      capped->GetCellPoints(c, ids);
      polys->InsertNextCell(ids);
    }
  }
  wall->SetPolys(polys);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(wall);
  clean->Update();
  vtkSmartPointer<vtkPolyData> result = clean->GetOutput();
  return result;
}

std::vector<Eigen::Vector3d> CapCenters(const fc::Phantom& phantom)
{
  std::vector<Eigen::Vector3d> centers;
  for (const fc::Boundary& boundary : phantom.Capped.Boundaries)
  {
    centers.push_back(boundary.Center);
  }
  return centers;
}

// An open tube 200 mm long, R 2 mm, bending in an S in the xz-plane (two
// opposite arcs of bend radius 60 mm): length / radius 100.
fc::Phantom MakeSTube()
{
  const double radius = 2, bend = 60, arc = 100; // two arcs of 100 mm
  fc::SweepPath path;
  path.Length = 2 * arc;
  path.NominalRadius = radius;
  const double phi = arc / bend;
  const Eigen::Vector3d middle(bend * (1 - std::cos(phi)), 0, bend * std::sin(phi));
  const Eigen::Vector3d middleTangent(std::sin(phi), 0, std::cos(phi));
  path.Position = [=](double s) -> Eigen::Vector3d {
    if (s <= arc)
    {
      const double a = s / bend;
      return Eigen::Vector3d(bend * (1 - std::cos(a)), 0, bend * std::sin(a));
    }
    // Second arc, curving back: centre on the other side of the tangent.
    const double a = (s - arc) / bend;
    const Eigen::Vector3d normal(-middleTangent.z(), 0, middleTangent.x()); // left of the tangent
    const Eigen::Vector3d centre = middle + bend * normal;
    return centre - bend * (std::cos(a) * normal) + bend * std::sin(a) * middleTangent;
  };
  path.Tangent = [=](double s) -> Eigen::Vector3d {
    if (s <= arc)
    {
      const double a = s / bend;
      return Eigen::Vector3d(std::sin(a), 0, std::cos(a));
    }
    const double a = (s - arc) / bend;
    const Eigen::Vector3d normal(-middleTangent.z(), 0, middleTangent.x());
    return std::sin(a) * normal + std::cos(a) * middleTangent;
  };
  path.Radius = [radius](double) { return radius; };
  path.InitialNormal = Eigen::Vector3d::UnitY();
  return fc::SweepTube("S tube", path, 32);
}

// A long abdominal aorta with iliac branches: a trunk of 250 mm curving in
// the sagittal plane, R 12.5 -> 9 mm, then two iliacs of 90 mm, R 6 -> 4.5 mm.
fc::Phantom MakeLongAorta()
{
  std::vector<fc::BranchSegment> segments;
  const int trunkSegments = 10;
  const double trunkLength = 250, bend = 300;
  auto trunkPoint = [&](double s) {
    const double a = s / bend;
    return Eigen::Vector3d(0, bend * (1 - std::cos(a)), -bend * std::sin(a));
  };
  for (int i = 0; i < trunkSegments; ++i)
  {
    const double s0 = trunkLength * i / trunkSegments, s1 = trunkLength * (i + 1) / trunkSegments;
    segments.push_back({ trunkPoint(s0), trunkPoint(s1), 12.5 - 3.5 * (i + 0.5) / trunkSegments });
  }
  const Eigen::Vector3d fork = trunkPoint(trunkLength);
  const Eigen::Vector3d down = (trunkPoint(trunkLength) - trunkPoint(trunkLength - 1)).normalized();
  for (int side : { -1, 1 })
  {
    const double angle = 25 * M_PI / 180;
    const Eigen::Vector3d direction = (std::cos(angle) * down + side * std::sin(angle) * Eigen::Vector3d::UnitX()).normalized();
    // The iliacs bend back toward the trunk's direction half way.
    const Eigen::Vector3d knee = fork + 45 * direction;
    const Eigen::Vector3d end = knee + 45 * (0.6 * direction + 0.4 * down).normalized();
    segments.push_back({ fork, knee, 6.0 });
    segments.push_back({ knee, end, 4.8 });
  }
  return fc::MakeBranchingPhantom("long aorta", segments, 3.0, 48);
}

// A trunk of R 3 mm, 120 mm long, with eleven side branches of R 1.5 mm and
// 20 mm every 10 mm, square to the trunk (an end plane off the square meets
// the trunk), turning by the golden angle from one to the next: twelve outlets.
fc::Phantom MakeTwelveOutletTree()
{
  std::vector<fc::BranchSegment> segments;
  const double step = 10;
  const int sides = 11;
  for (int i = 0; i <= sides; ++i)
  {
    segments.push_back({ Eigen::Vector3d(0, 0, step * i), Eigen::Vector3d(0, 0, step * (i + 1)), 3.0 });
  }
  for (int i = 0; i < sides; ++i)
  {
    const double azimuth = i * 137.5 * M_PI / 180, tilt = 90 * M_PI / 180;
    const Eigen::Vector3d direction(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
    const Eigen::Vector3d start(0, 0, step * (i + 1));
    segments.push_back({ start, start + 20 * direction, 1.5 });
  }
  return fc::MakeBranchingPhantom("tree of 12 outlets", segments, 0.45, 32);
}

// A segmentation exported as it is (a Slicer segment saved as a model): a
// trunk of R 5 mm, 55 mm long, with three short side branches of R 2.5, 2
// and 1.5 mm, sampled on a 0.25 mm grid (flying edges), its ends cut flat
// where the image box cuts them: a surface far finer than the mesh needs.
fc::MarchingCubesPhantom MakeSegmentedArch()
{
  std::vector<fc::BranchSegment> segments;
  for (int i = 0; i < 5; ++i)
  {
    segments.push_back({ Eigen::Vector3d(0, 0, 11.0 * i), Eigen::Vector3d(0, 0, 11.0 * (i + 1)), 5.0 });
  }
  segments.push_back({ Eigen::Vector3d(0, 0, 15), Eigen::Vector3d(9, 0, 15), 2.5 });
  segments.push_back({ Eigen::Vector3d(0, 0, 30), Eigen::Vector3d(0, 8, 30), 2.0 });
  segments.push_back({ Eigen::Vector3d(0, 0, 45), Eigen::Vector3d(-7.5, 0, 45), 1.5 });
  const fc::Phantom source = fc::MakeBranchingPhantom("segmented arch", segments, 1.0, 32);
  fc::MarchingCubesOptions options;
  options.Spacing = 0.25;
  return fc::MakeMarchingCubesPhantom(source, options);
}

// Quadric decimation, volume preserving: keeps a closed surface manifold
// (DecimatePro left an edge of three triangles on the tree).
vtkSmartPointer<vtkPolyData> DecimatedClosed(vtkPolyData* surface, vtkIdType targetTriangles)
{
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputData(surface);
  decimate->SetTargetReduction(1.0 - double(targetTriangles) / std::max<vtkIdType>(1, surface->GetNumberOfPolys()));
  decimate->VolumePreservationOn();
  decimate->Update();
  vtkSmartPointer<vtkPolyData> result = decimate->GetOutput();
  return result;
}

// DecimatePro with its boundary kept: an open surface's rims stay where the
// endpoints are.
vtkSmartPointer<vtkPolyData> Decimated(vtkPolyData* surface, vtkIdType targetTriangles)
{
  const double reduction = 1.0 - double(targetTriangles) / std::max<vtkIdType>(1, surface->GetNumberOfPolys());
  if (reduction <= 0)
  {
    return surface;
  }
  vtkNew<vtkDecimatePro> decimate;
  decimate->SetInputData(surface);
  decimate->SetTargetReduction(reduction);
  decimate->PreserveTopologyOn();
  decimate->BoundaryVertexDeletionOff();
  decimate->SplittingOff();
  decimate->Update();
  vtkSmartPointer<vtkPolyData> result = decimate->GetOutput();
  return result;
}

} // namespace

std::vector<std::string> BenchmarkShapeNames()
{
  return { "vmtk-aorta", "helix-tube-300mm", "s-tube-200mm", "long-aorta", "tree-12", "segmented-arch", "y", "stenosis" };
}

BenchmarkShape MakeBenchmarkShape(const std::string& name, const std::string& aortaPath)
{
  BenchmarkShape shape;
  shape.Name = name;
  if (name == "vmtk-aorta")
  {
    shape.Description = "VMTK's aorta (shared data)";
    shape.Surface = fc::ReadSurface(aortaPath);
    shape.Endpoints = { { 221.48, 181.08, 22.50 }, { 235.55, 98.44, 30.27 }, { 209.18, 100.82, 33.00 } };
  }
  else if (name == "helix-tube-300mm")
  {
    // R 3 mm on a helix of radius 20 mm, pitch 100 mm: 300 mm long, flat caps.
    const double speed = std::sqrt(20.0 * 20.0 + std::pow(100 / (2 * M_PI), 2));
    const fc::Phantom phantom = fc::MakeHelixTube(3.0, 20.0, 100.0, 300 / (2 * M_PI * speed), 40);
    shape.Description = "curving tube 300 mm x R 3 mm, capped";
    shape.Surface = phantom.ClosedSurface;
    shape.Endpoints = phantom.Endpoints;
  }
  else if (name == "s-tube-200mm")
  {
    const fc::Phantom phantom = MakeSTube();
    shape.Description = "S-shaped tube 200 mm x R 2 mm, open ends";
    shape.Surface = OpenWall(phantom);
    shape.Endpoints = CapCenters(phantom);
  }
  else if (name == "long-aorta")
  {
    const fc::Phantom phantom = MakeLongAorta();
    shape.Description = "aorta 250 mm + iliacs 90 mm, R 12.5-4.8 mm, open ends, decimated";
    shape.Surface = Decimated(OpenWall(phantom), 15000);
    shape.Endpoints = CapCenters(phantom);
  }
  else if (name == "tree-12")
  {
    const fc::Phantom phantom = MakeTwelveOutletTree();
    shape.Description = "trunk R 3 mm with 11 side branches R 1.5 mm, capped, decimated";
    shape.Surface = DecimatedClosed(phantom.ClosedSurface, 20000);
    shape.Endpoints = phantom.Endpoints;
  }
  else if (name == "segmented-arch")
  {
    const fc::MarchingCubesPhantom phantom = MakeSegmentedArch();
    shape.Description = "segmentation at 0.25 mm: trunk R 5 mm with 3 short side branches, flat ends";
    shape.Surface = phantom.Vessel.ClosedSurface;
    shape.Endpoints = phantom.Vessel.Endpoints;
  }
  else
  {
    const fc::Phantom phantom = fc::MakeNamedPhantom(name);
    shape.Description = "phantom '" + name + "', capped";
    shape.Surface = phantom.ClosedSurface;
    shape.Endpoints = phantom.Endpoints;
  }
  return shape;
}

} // namespace fcbench
