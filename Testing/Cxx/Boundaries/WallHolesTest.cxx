// Holes in the side of a vessel wall are closed; vessel ends are not, however
// their rims are cut: tilted, warped, saw-tooth, on marching-cubes walls with
// and without noise, and plane cuts up to 60 degrees off the cross-section.
#include "BranchingPhantoms.h"
#include "InputPhantoms.h"
#include "OpenEndPhantoms.h"
#include "SurfaceCheck.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"
#include "WallHoles.h"

#include <vtkCellData.h>
#include <vtkClipPolyData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPlane.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <string>

namespace {

fc::Phantom MakeSource(const std::string& shape)
{
  if (shape == "straight") return fc::MakeStraightTube(1.0, 8.0, 24);
  if (shape == "torus") return fc::MakeTorusTube(1.0, 4.0, M_PI, 24);
  return fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 5.0, 5.0, 24);
}

// Vessel ends, however ragged, stay open.
int RaggedEndsStayOpen()
{
  for (const char* shape : { "straight", "torus", "y" })
  {
    for (double noise : { 0.0, 0.05 })
    {
      for (fc::RimShape rim : { fc::RimShape::Tilted, fc::RimShape::Warped, fc::RimShape::SawTooth })
      {
        fc::MarchingCubesOptions options;
        options.Spacing = 0.125;
        options.Rotation = fc::RotationDegrees(20, Eigen::Vector3d(0.3, 1.0, 0.2));
        options.NoiseSigma = noise;
        options.Seed = 5;
        const fc::MarchingCubesPhantom mc = fc::MakeMarchingCubesPhantom(MakeSource(shape), options);
        const vtkSmartPointer<vtkPolyData> open = fc::PrepareSurface(fc::OpenVesselEnds(mc, rim, 1.0), "open phantom");
        const size_t rims = fc::FindOpenRims(open).size();
        const fc::WallHoleFilling filled = fc::FillWallHoles(open);
        std::printf("%s, noise %.2f, rim shape %d: %zu rims, %d taken for holes\n", shape, noise, static_cast<int>(rim), rims,
          filled.Holes);
        // A saw-tooth cut through a rough wall can leave a small extra rim
        // off the end (a hole where a tooth's cut came through): closed.
        const size_t ends = mc.Vessel.Endpoints.size();
        FC_CHECK(rims >= ends);
        FC_CHECK(static_cast<size_t>(filled.Holes) == rims - ends);
        const std::vector<std::vector<vtkIdType>> left = fc::FindOpenRims(filled.Surface);
        FC_CHECK(left.size() == ends);
        for (const Eigen::Vector3d& end : mc.Vessel.Endpoints)
        {
          double nearest = 1e300;
          for (const auto& loop : left)
          {
            Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
            for (vtkIdType id : loop)
            {
              Eigen::Vector3d p;
              filled.Surface->GetPoint(id, p.data());
              centroid += p / static_cast<double>(loop.size());
            }
            nearest = std::min(nearest, (centroid - end).norm());
          }
          FC_CHECK(nearest < 1.5); // the open end is cut 1 R inside the phantom's end
        }
      }
    }
  }
  return EXIT_SUCCESS;
}

// A straight tube cut at both ends by planes tilted up to 60 degrees.
int SteepCutsStayOpen()
{
  const fc::Phantom tube = fc::MakeStraightTube(1.0, 10.0, 48);
  for (double degrees : { 0.0, 30.0, 45.0, 60.0 })
  {
    const double a = degrees * M_PI / 180;
    vtkSmartPointer<vtkPolyData> surface = tube.ClosedSurface;
    for (int end : { 0, 1 })
    {
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(0, 0, end ? 7.5 : 2.5);
      const double sign = end ? -1 : 1; // keep the middle
      plane->SetNormal(sign * std::sin(a), 0, sign * std::cos(a));
      vtkNew<vtkClipPolyData> clip;
      clip->SetInputData(surface);
      clip->SetClipFunction(plane);
      clip->Update();
      surface = fc::PrepareSurface(clip->GetOutput(), "cut tube");
    }
    const fc::WallHoleFilling filled = fc::FillWallHoles(surface);
    std::printf("tube cut %.0f degrees off the cross-section: %zu rims, %d taken for holes\n", degrees,
      fc::FindOpenRims(surface).size(), filled.Holes);
    FC_CHECK(fc::FindOpenRims(surface).size() == 2);
    FC_CHECK(filled.Holes == 0);
  }
  return EXIT_SUCCESS;
}

// Holes of 0.1-0.5 R in a closed tube's wall with a ModelFaceID: closed,
// their patches in the wall's face, every rim gone; but the one a point is at.
int HolesAreClosed()
{
  const fc::Phantom tube = fc::MakeStraightTube(1.0, 10.0, 48);
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(tube.ClosedSurface);
  vtkNew<vtkIntArray> faces;
  faces->SetName("ModelFaceID");
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c) faces->InsertNextValue(7);
  surface->GetCellData()->AddArray(faces);
  const std::vector<Eigen::Vector3d> centers = { { 1, 0, 2.5 }, { 0, 1, 5.0 }, { -1, 0, 7.5 } };
  const vtkSmartPointer<vtkPolyData> holed =
    fctest::WithTrianglesRemovedNear(surface, centers, { 0.1, 0.3, 0.5 }, "tube with holes");
  FC_CHECK(fc::FindOpenRims(holed).size() == 3);
  const fc::WallHoleFilling filled = fc::FillWallHoles(holed);
  std::printf("tube with 3 holes: %d closed, the largest of radius %.3f around (%.2f, %.2f, %.2f); %s\n", filled.Holes,
    filled.LargestRadius, filled.LargestCenter.x(), filled.LargestCenter.y(), filled.LargestCenter.z(),
    fc::DescribeFilledWallHoles(filled).c_str());
  FC_CHECK(filled.Holes == 3);
  FC_CHECK(fc::FindOpenRims(filled.Surface).empty());
  FC_CHECK(filled.LargestRadius > 0.35 && filled.LargestRadius < 0.6);
  FC_CHECK((filled.LargestCenter - centers[2]).norm() < 0.2);
  const fc::SurfaceDefects defects = fc::AnalyseSurface(filled.Surface);
  FC_CHECK(defects.NumberOfNonManifoldEdges == 0 && defects.NumberOfInconsistentEdges == 0 && defects.NumberOfComponents == 1);
  vtkDataArray* filledFaces = filled.Surface->GetCellData()->GetArray("ModelFaceID");
  FC_CHECK(filledFaces && filledFaces->GetNumberOfTuples() == filled.Surface->GetNumberOfCells());
  for (vtkIdType c = 0; c < filledFaces->GetNumberOfTuples(); ++c) FC_CHECK(filledFaces->GetTuple1(c) == 7);

  // A point at a hole (a side branch clipped flush with the wall, meant as an
  // outlet) keeps that rim open.
  const fc::WallHoleFilling claimed = fc::FillWallHoles(holed, { centers[1] + Eigen::Vector3d(0, 0.1, 0) });
  std::printf("with a point at the second hole: %d closed, %zu rim(s) left\n", claimed.Holes,
    fc::FindOpenRims(claimed.Surface).size());
  FC_CHECK(claimed.Holes == 2 && fc::FindOpenRims(claimed.Surface).size() == 1);
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions([] {
    FC_CHECK(RaggedEndsStayOpen() == EXIT_SUCCESS);
    FC_CHECK(SteepCutsStayOpen() == EXIT_SUCCESS);
    FC_CHECK(HolesAreClosed() == EXIT_SUCCESS);
    return EXIT_SUCCESS;
  });
}
