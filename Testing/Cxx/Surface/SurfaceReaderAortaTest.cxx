// The real VMTK aorta in its three files: closed surfaces as VTP and STL,
// and the version with open ends (three rims).
#include "Errors.h"
#include "SurfaceCheck.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"

int main()
{
  const std::string vtp = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  const std::string stl = fctest::SharedDataFile("vmtk/aorta-surface.stl");
  const std::string open = fctest::SharedDataFile("vmtk/aorta-surface-open-ends.stl");
  FC_REQUIRE_SHARED_DATA(vtp);
  FC_REQUIRE_SHARED_DATA(stl);
  FC_REQUIRE_SHARED_DATA(open);

  for (const std::string& path : { vtp, stl })
  {
    vtkSmartPointer<vtkPolyData> surface = fc::ReadSurface(path);
    const fc::SurfaceDefects defects = fc::AnalyseSurface(surface);
    std::printf("%s: %lld triangles, %lld points\n", path.c_str(), static_cast<long long>(defects.NumberOfTriangles),
      static_cast<long long>(surface->GetNumberOfPoints()));
    FC_CHECK(defects.NumberOfTriangles == 12932);
    FC_CHECK(surface->GetNumberOfPoints() == 6468);
    FC_CHECK(defects.IsClosedManifoldSingleComponent());
    fc::RequireClosedManifoldSingleComponent(surface, path);
  }

  vtkSmartPointer<vtkPolyData> surface = fc::ReadSurface(open);
  const fc::SurfaceDefects defects = fc::AnalyseSurface(surface);
  std::printf("%s: %lld triangles, %lld boundary edges\n", open.c_str(),
    static_cast<long long>(defects.NumberOfTriangles), static_cast<long long>(defects.NumberOfBoundaryEdges));
  FC_CHECK(defects.NumberOfBoundaryEdges == 251);
  FC_CHECK(defects.NumberOfNonManifoldEdges == 0);
  FC_CHECK(defects.NumberOfComponents == 1);
  const auto rims = fc::FindOpenRims(surface);
  FC_CHECK(rims.size() == 3);
  size_t rimPoints = 0;
  for (const auto& rim : rims)
  {
    rimPoints += rim.size();
  }
  FC_CHECK(rimPoints == 251);
  FC_CHECK_THROWS((fc::RequireClosedManifoldSingleComponent(surface, open)), fc::InputError);
  return EXIT_SUCCESS;
}
