// Endpoints as a clinician places them in a slice view: inside the lumen a
// little before a rounded, a flat or an open vessel end, or on the side of
// the wall there, where the nearest surface point is on the side wall, not
// on the end. Each end is still cut across the vessel near its tip; a point in the
// middle of a long vessel is still refused.
#include "Boundary.h"
#include "BoundaryCutter.h"
#include "Errors.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

// A capsule: the tube of radius r around the segment (0,0,0)-(0,0,length),
// its ends hemispheres (flying edges on a 0.1 r grid).
vtkSmartPointer<vtkPolyData> Capsule(double r, double length)
{
  const double h = 0.1 * r;
  const int nx = static_cast<int>(std::ceil(3 * r / h)) * 2 + 1;
  const int nz = static_cast<int>(std::ceil((length + 3 * r) / h)) + 1;
  vtkNew<vtkImageData> image;
  image->SetDimensions(nx, nx, nz);
  image->SetSpacing(h, h, h);
  image->SetOrigin(-0.5 * (nx - 1) * h, -0.5 * (nx - 1) * h, -1.5 * r);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(static_cast<vtkIdType>(nx) * nx * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i)
      {
        int ijk[3] = { i, j, k };
        const vtkIdType id = image->ComputePointId(ijk);
        double p[3];
        image->GetPoint(id, p);
        const double z = std::clamp(p[2], 0.0, length);
        values->SetValue(id, static_cast<float>(std::sqrt(p[0] * p[0] + p[1] * p[1] + (p[2] - z) * (p[2] - z)) - r));
      }
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->Update();
  return fc::PrepareSurface(contour->GetOutput(), "capsule");
}

// Each cap's centre lies on the axis within `along` of where it should.
int CheckCaps(const char* name, const fc::CappedSurface& capped, const std::vector<double>& expectedZ, double tolerance)
{
  FC_CHECK(capped.Boundaries.size() == expectedZ.size());
  for (size_t k = 0; k < expectedZ.size(); ++k)
  {
    const Eigen::Vector3d c = capped.Boundaries[k].Center;
    std::printf("%s: cap %zu at (%.3f, %.3f, %.3f), radius %.3f\n", name, k, c.x(), c.y(), c.z(), capped.Boundaries[k].Radius);
    FC_CHECK(std::hypot(c.x(), c.y()) < 0.1);
    FC_CHECK(std::fabs(c.z() - expectedZ[k]) < tolerance);
    FC_CHECK(std::fabs(capped.Boundaries[k].Normal.z()) > 0.98);
    FC_CHECK(capped.Boundaries[k].Radius > 0.8);
  }
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions([] {
    // Rounded ends (R 1, hemispheres from z = 0 and z = 10 out to -1 and 11).
    const vtkSmartPointer<vtkPolyData> capsule = Capsule(1.0, 10.0);
    // On the axis half a radius and 1.5 radii before each hemisphere starts:
    // the side wall is nearer than the tip.
    for (double before : { -0.5, 0.5, 1.5 })
    {
      const fc::CappedSurface capped = fc::CutAndCapBoundaries(capsule, { { 0, 0, before }, { 0, 0, 10 - before } });
      // Cut a little inside the tip: between the hemisphere's start and its apex.
      FC_CHECK(CheckCaps("capsule, points inside", capped, { -0.25, 10.25 }, 0.8) == EXIT_SUCCESS);
    }
    // On the side of the wall where the hemisphere starts, and a radius before it.
    for (double before : { 0.0, 1.0 })
    {
      const fc::CappedSurface capped = fc::CutAndCapBoundaries(capsule, { { 1, 0, before }, { 0, -1, 10 - before } });
      FC_CHECK(CheckCaps("capsule, points on the side wall", capped, { -0.25, 10.25 }, 0.8) == EXIT_SUCCESS);
    }

    // Flat ends (the phantom's own caps at z = 0 and 12): points on the axis
    // 1.2 radii inside, nearer to the side wall than to the cap. The flat
    // face is the cap: nothing is cut away.
    const fc::Phantom tube = fc::MakeStraightTube(1.0, 12.0);
    const fc::CappedSurface flat = fc::CutAndCapBoundaries(tube.ClosedSurface, { { 0, 0, 1.2 }, { 0, 0, 10.8 } });
    FC_CHECK(CheckCaps("flat ends, points inside", flat, { 0.0, 12.0 }, 0.05) == EXIT_SUCCESS);

    // Open ends (the same tube without its caps): points on the axis 2.5
    // radii inside each rim claim it.
    vtkNew<vtkCellArray> wall;
    vtkDataArray* tags = tube.Capped.Surface->GetCellData()->GetArray(fc::BoundaryIdArrayName);
    for (vtkIdType c = 0; c < tube.Capped.Surface->GetNumberOfCells(); ++c)
    {
      if (static_cast<int>(tags->GetTuple1(c)) == fc::WallId)
      {
        vtkIdType npts;
        const vtkIdType* pts;
        tube.Capped.Surface->GetCellPoints(c, npts, pts);
        wall->InsertNextCell(npts, pts);
      }
    }
    vtkNew<vtkPolyData> openTube;
    openTube->SetPoints(tube.Capped.Surface->GetPoints());
    openTube->SetPolys(wall);
    const fc::CappedSurface open =
      fc::CutAndCapBoundaries(fc::PrepareSurface(openTube, "open tube"), { { 0, 0, 2.5 }, { 0, 0, 9.5 } });
    FC_CHECK(CheckCaps("open ends, points inside", open, { 0.0, 12.0 }, 0.05) == EXIT_SUCCESS);

    // In the middle of the vessel, far from either end: refused, naming the point.
    const std::string middle = fctest::ErrorMessage<fc::InputError>(
      [&] { fc::CutAndCapBoundaries(tube.ClosedSurface, { { 0, 0, 0 }, { 0, 0, 6 } }); });
    std::printf("middle: %s\n", middle.c_str());
    FC_CHECK(fctest::Contains(middle, "outlet 1 point (0.00, 0.00, 6.00)"));
    return EXIT_SUCCESS;
  });
}
