// The VMTK aorta, closed (VTP) and with open ends (STL), cut at the three
// points of its test: one inlet, two iliac outlets.
#include "BoundaryCutter.h"
#include "CappedSurfaceChecks.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"

#include <vtkXMLPolyDataWriter.h>

#include <cstdio>

namespace {

int CheckAorta(const std::string& path, const char* output)
{
  const std::vector<Eigen::Vector3d> endpoints = { { 221.48, 181.08, 22.50 }, { 235.55, 98.44, 30.27 }, { 209.18, 100.82, 33.00 } };
  vtkSmartPointer<vtkPolyData> surface = fc::ReadSurface(path);
  const fc::CappedSurface capped = fc::CutAndCapBoundaries(surface, endpoints);
  std::printf("== %s: %lld triangles in, %lld out\n", path.c_str(), static_cast<long long>(surface->GetNumberOfPolys()),
    static_cast<long long>(capped.Surface->GetNumberOfPolys()));
  fctest::CapStatistics statistics;
  if (fctest::CheckCappedSurface(capped, 3, &statistics) != EXIT_SUCCESS)
    return EXIT_FAILURE;
  // VMTK's inscribed-sphere radius is 2.8 to 7.6 mm; the equivalent radii of
  // the end sections: about 7.7 mm at the inlet, 4.4 mm at the outlets.
  FC_CHECK(capped.Boundaries[0].Radius > 6.5 && capped.Boundaries[0].Radius < 9.0);
  for (int k : { 1, 2 })
  {
    FC_CHECK(capped.Boundaries[k].Radius > 3.0 && capped.Boundaries[k].Radius < 6.0);
  }
  for (const fc::Boundary& b : capped.Boundaries)
  {
    // The section lies close to the point the user gave.
    FC_CHECK((b.Center - b.RequestedPoint).norm() < 1.5 * b.Radius);
    FC_CHECK(statistics.MinimumAnglePerId[b.Id] > 12.0);
  }
  // The inlet faces up the aorta (+y), the outlets down (-y).
  FC_CHECK(capped.Boundaries[0].Normal.y() > 0.9);
  FC_CHECK(capped.Boundaries[1].Normal.y() < -0.7 && capped.Boundaries[2].Normal.y() < -0.7);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(capped.Surface);
  writer->SetFileName(fctest::OutputFile(output).c_str());
  FC_CHECK(writer->Write() == 1);
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  const std::string closed = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  const std::string open = fctest::SharedDataFile("vmtk/aorta-surface-open-ends.stl");
  FC_REQUIRE_SHARED_DATA(closed);
  FC_REQUIRE_SHARED_DATA(open);
  if (CheckAorta(closed, "aorta-capped.vtp") != EXIT_SUCCESS)
    return EXIT_FAILURE;
  if (CheckAorta(open, "aorta-open-ends-capped.vtp") != EXIT_SUCCESS)
    return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
