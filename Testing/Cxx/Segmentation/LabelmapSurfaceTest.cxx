// Surfaces from labelmaps: a vessel 3 voxels across keeps its topology (one
// closed genus-0 piece), every vertex stays within half a voxel of the
// labelmap boundary, the piece to keep is chosen as asked, and a branching
// tree whose first decimation breaks the topology still gets a closed
// manifold surface.
#include "Errors.h"
#include "LabelmapPhantoms.h"
#include "LabelmapSurface.h"
#include "PhantomModifiers.h"
#include "Pipeline/InputPhantoms.h"
#include "SurfaceCheck.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <vtkCellLocator.h>
#include <vtkExtractEdges.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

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

  // A tube with the defects of a thresholded scan: specks, voxels touching it
  // only across an edge or a corner, blobs on one-voxel bridges, holes. The
  // kept lumen is the clean tube's voxels again (give or take a bridge's
  // foot), its surface one closed manifold piece.
  const fc::Phantom clean = fc::MakeStraightTube(1.0, 10.0);
  vtkSmartPointer<vtkImageData> defective = fctest::Padded(fc::Voxelize(clean, 0.1), 8);
  size_t cleanVoxels = 0;
  for (vtkIdType v = 0; v < defective->GetNumberOfPoints(); ++v)
  {
    cleanVoxels += defective->GetPointData()->GetScalars()->GetComponent(v, 0) != 0 ? 1 : 0;
  }
  FC_CHECK(fctest::AddSpecks(defective, 10, 1) == 10);
  FC_CHECK(fctest::AddDiagonalContacts(defective, 20, 2) == 20);
  FC_CHECK(fctest::AddBridgedBlobs(defective, 3, 3) == 3);
  FC_CHECK(fctest::AddHoles(defective, 10, 4) == 10);
  const fc::LabelmapSurface repaired = fc::ExtractLabelmapSurface(fc::LabelmapFromImageData(defective, "defective tube"), parameters);
  for (const std::string& note : repaired.Notes)
  {
    std::printf("note: %s\n", note.c_str());
  }
  std::printf("defective tube: kept %zu voxels, the clean tube has %zu\n", repaired.KeptVoxels, cleanVoxels);
  FC_CHECK(repaired.Notes.size() == 3);
  FC_CHECK(repaired.Notes[0].find("separate pieces; kept the largest") != std::string::npos); // specks, contacts
  FC_CHECK(repaired.Notes[1].find("filled 10 hole(s)") != std::string::npos);
  FC_CHECK(repaired.Notes[2].find("dropped 3 blob(s)") != std::string::npos);
  FC_CHECK(repaired.KeptVoxels >= cleanVoxels && repaired.KeptVoxels <= cleanVoxels + 3);
  const fc::SurfaceDefects repairedDefects = fc::AnalyseSurface(repaired.Surface);
  FC_CHECK(repairedDefects.IsClosedManifoldSingleComponent() && repairedDefects.NumberOfInconsistentEdges == 0);

  // The tree: decimated (to fewer triangles than the flying-edges surface),
  // and closed, manifold and in one piece. DecimatePro at the default target
  // leaves one edge shared by four triangles where the oblique branch leaves
  // the trunk (measured).
  const fc::BinaryLabelmap tree = fc::LabelmapFromImageData(fc::MakeTreeLabelmap(), "tree");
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
