// Surfaces from labelmaps: a vessel 3 voxels across keeps its topology (one
// closed genus-0 piece), every vertex stays within half a voxel of the
// labelmap boundary, the piece to keep is chosen as asked, and a branching
// tree whose first decimation breaks the topology still gets a closed
// manifold surface.
#include "Errors.h"
#include "LabelmapSurface.h"
#include "PhantomModifiers.h"
#include "SurfaceCheck.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <vtkCellLocator.h>
#include <vtkExtractEdges.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

namespace {

// Capsules (segment, radius) in voxels, unioned into a 160 x 160 x 240 mask:
// a trunk with five side branches, 1 to 4 voxels apart where they leave it.
// DecimatePro at the default target leaves one edge shared by four triangles
// where the oblique branch leaves the trunk (measured).
vtkSmartPointer<vtkImageData> MakeTreeMask()
{
  struct Capsule {
    Eigen::Vector3d A, B;
    double Radius;
  };
  const double voxel = 0.3; // the geometry in millimetres, the mask in voxels of 0.3 mm
  const Eigen::Vector3d origin(-24, -24, 0);
  const std::vector<Capsule> capsules = { { { 0, 0, 3 }, { 0, 0, 60 }, 4.0 }, { { 0, 0, 20 }, { 18, 0, 20 }, 1.0 },
    { { 0, 0, 35 }, { -12, 10, 50 }, 2.0 }, { { 0, 0, 45 }, { 5, -18, 55 }, 0.9 }, { { 0, 0, 60 }, { 10, 0, 68 }, 3.0 },
    { { 0, 0, 60 }, { -10, 0, 68 }, 2.5 } };
  const int dims[3] = { 160, 160, 240 };
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims[0], dims[1], dims[2]);
  vtkNew<vtkUnsignedCharArray> values;
  values->SetNumberOfValues(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  values->FillValue(0);
  for (const Capsule& c : capsules)
  {
    const Eigen::Vector3d ab = c.B - c.A;
    // The voxels of the capsule's bounding box only.
    int low[3], high[3];
    for (int d = 0; d < 3; ++d)
    {
      low[d] = std::max(0, static_cast<int>(std::floor((std::min(c.A[d], c.B[d]) - c.Radius - origin[d]) / voxel)));
      high[d] = std::min(dims[d] - 1, static_cast<int>(std::ceil((std::max(c.A[d], c.B[d]) + c.Radius - origin[d]) / voxel)));
    }
    for (int k = low[2]; k <= high[2]; ++k)
      for (int j = low[1]; j <= high[1]; ++j)
        for (int i = low[0]; i <= high[0]; ++i)
        {
          const Eigen::Vector3d p = origin + voxel * Eigen::Vector3d(i, j, k) - c.A;
          const double t = std::min(1.0, std::max(0.0, p.dot(ab) / ab.squaredNorm()));
          if ((p - t * ab).squaredNorm() <= c.Radius * c.Radius)
          {
            values->SetValue((static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i, 1);
          }
        }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

} // namespace

int main()
{
  // Diameter 3 voxels.
  const fc::Phantom tube = fc::MakeStraightTube(1.5, 15.0);
  const fc::BinaryLabelmap labelmap = fc::LabelmapFromImageData(fc::Voxelize(tube, 1.0), "tube");
  fc::LabelmapSurfaceParameters raw;
  raw.SmoothingIterations = 0;
  raw.TargetTriangles = 0;
  const fc::LabelmapSurface boundary = fc::ExtractLabelmapSurface(labelmap, raw);
  fc::LabelmapSurfaceParameters parameters;
  parameters.TargetTriangles = 120; // force decimation
  const fc::LabelmapSurface smooth = fc::ExtractLabelmapSurface(labelmap, parameters);
  FC_CHECK(smooth.Notes.empty());
  vtkPolyData* surface = smooth.Surface;
  std::printf("raw %lld triangles, smoothed and decimated %lld\n", (long long)boundary.Surface->GetNumberOfPolys(),
    (long long)surface->GetNumberOfPolys());
  FC_CHECK(surface->GetNumberOfPolys() < boundary.Surface->GetNumberOfPolys());
  fc::RequireClosedManifoldSingleComponent(surface, "3-voxel tube");
  vtkNew<vtkExtractEdges> edges;
  edges->SetInputData(surface);
  edges->Update();
  const long long euler = surface->GetNumberOfPoints() - edges->GetOutput()->GetNumberOfLines() + surface->GetNumberOfPolys();
  FC_CHECK(euler == 2);

  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(boundary.Surface);
  locator->BuildLocator();
  double worst = 0;
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    double x[3], closest[3], d2;
    vtkIdType cell;
    int sub;
    surface->GetPoint(p, x);
    locator->FindClosestPoint(x, closest, cell, sub, d2);
    worst = std::max(worst, std::sqrt(d2));
  }
  std::printf("largest distance to the labelmap boundary: %.3f voxel\n", worst);
  FC_CHECK(worst <= 0.5 + 1e-6);

  // Two pieces: the largest is kept with a note; a point picks the other.
  vtkNew<vtkImageData> image;
  image->SetDimensions(20, 10, 10);
  vtkNew<vtkUnsignedCharArray> values;
  values->SetNumberOfValues(2000);
  values->FillValue(0);
  for (int k = 2; k < 8; ++k)
    for (int j = 2; j < 8; ++j)
    {
      for (int i = 2; i < 8; ++i)
        values->SetValue((k * 10 + j) * 20 + i, 1); // 216 voxels
      for (int i = 12; i < 15; ++i)
        values->SetValue((k * 10 + j) * 20 + i, 1); // 108 voxels
    }
  image->GetPointData()->SetScalars(values);
  const fc::BinaryLabelmap pieces = fc::LabelmapFromImageData(image, "two pieces");
  const fc::LabelmapSurface largest = fc::ExtractLabelmapSurface(pieces, parameters);
  FC_CHECK(largest.KeptVoxels == 216 && largest.Notes.size() == 1);
  std::printf("note: %s\n", largest.Notes.front().c_str());
  const fc::LabelmapSurface chosen = fc::ExtractLabelmapSurface(pieces, parameters, Eigen::Vector3d(13, 5, 5));
  FC_CHECK(chosen.KeptVoxels == 108);
  FC_CHECK_THROWS(fc::ExtractLabelmapSurface(pieces, parameters, Eigen::Vector3d(100, 5, 5)), fc::InputError);
  values->FillValue(0);
  values->SetValue(0, 0);
  vtkNew<vtkImageData> flat;
  flat->SetDimensions(20, 100, 1);
  flat->GetPointData()->SetScalars(values);
  FC_CHECK_THROWS(fc::LabelmapFromImageData(flat, "flat"), fc::InputError); // 2-D
  FC_CHECK_THROWS(fc::LabelmapFromImageData(image, "empty"), fc::InputError); // empty

  // The tree: decimated (to fewer triangles than the flying-edges surface),
  // and closed, manifold and in one piece.
  const fc::BinaryLabelmap tree = fc::LabelmapFromImageData(MakeTreeMask(), "tree");
  const fc::LabelmapSurface treeRaw = fc::ExtractLabelmapSurface(tree, raw);
  const fc::LabelmapSurface treeSurface = fc::ExtractLabelmapSurface(tree, fc::LabelmapSurfaceParameters());
  const fc::SurfaceDefects defects = fc::AnalyseSurface(treeSurface.Surface);
  std::printf("tree: %lld triangles raw, %lld decimated; %lld non-manifold, %lld boundary edges\n",
    (long long)treeRaw.Surface->GetNumberOfPolys(), (long long)defects.NumberOfTriangles,
    (long long)defects.NumberOfNonManifoldEdges, (long long)defects.NumberOfBoundaryEdges);
  FC_CHECK(defects.IsClosedManifoldSingleComponent() && defects.NumberOfInconsistentEdges == 0);
  FC_CHECK(defects.NumberOfTriangles < treeRaw.Surface->GetNumberOfPolys() / 2);
  return EXIT_SUCCESS;
}
