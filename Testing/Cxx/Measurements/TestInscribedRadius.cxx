// Inscribed radius inside a capped cylinder equals its radius (within the
// faceting of the mesh), and the caps are ignored when BoundaryId marks them.
#include "InscribedRadius.h"
#include "Errors.h"
#include "Measurements/SyntheticCenterlines.h"
#include "TestingMacros.h"

#include <vtkCellData.h>
#include <vtkCylinderSource.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

int main()
{
  const double radius = 5.0, height = 40.0;
  const int resolution = 96;
  vtkNew<vtkCylinderSource> cylinder; // axis along y, centred at the origin
  cylinder->SetRadius(radius);
  cylinder->SetHeight(height);
  cylinder->SetResolution(resolution);
  cylinder->CappingOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cylinder->GetOutputPort());
  triangles->Update();
  vtkSmartPointer<vtkPolyData> surface = triangles->GetOutput();

  // Centerline along the axis, ending 1 mm from each cap.
  fc::CenterlineResult result;
  fc::CenterlineBranch branch;
  branch.Points = fctest::Segment(Eigen::Vector3d(0, -19, 0), Eigen::Vector3d(0, 19, 0), 0.5);
  result.Branches.push_back(branch);

  // Without BoundaryId every polygon counts: the caps are 1 mm from the ends.
  fc::ComputeInscribedRadius(result, surface);
  FC_CHECK(result.Branches[0].Radius.size() == branch.Points.size());
  FC_CHECK_NEAR(result.Branches[0].Radius.front(), 1.0, 1e-5);
  FC_CHECK_NEAR(result.Branches[0].Radius.back(), 1.0, 1e-5);

  // Mark the cap triangles (normals along +-y) as inlet and outlet.
  vtkNew<vtkIntArray> ids;
  ids->SetName("BoundaryId");
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    double bounds[6];
    surface->GetCell(c)->GetBounds(bounds);
    int id = fc::WallId;
    if (bounds[3] - bounds[2] < 1e-9)
    {
      id = bounds[2] < 0 ? fc::InletId : fc::FirstOutletId;
    }
    ids->InsertNextValue(id);
  }
  surface->GetCellData()->AddArray(ids);
  fc::ComputeInscribedRadius(result, surface);
  // Facets of a 96-gon lie R cos(pi/96) from the axis.
  const double facet = radius * std::cos(fctest::Pi / resolution);
  double worst = 0;
  for (double r : result.Branches[0].Radius)
  {
    worst = std::max(worst, std::fabs(r - radius));
    if (!(r >= facet - 1e-5 && r <= radius + 1e-5)) { std::printf("radius %.6f outside [%.6f, %.6f]\n", r, facet, radius); }
    FC_CHECK(r >= facet - 1e-5 && r <= radius + 1e-5);
  }
  std::printf("cylinder R = %g, %d sides: worst |radius - R| = %.4f mm (faceting bound %.4f)\n", radius, resolution,
    worst, radius - facet);

  // An off-axis point: distance to the wall is R - offset.
  fc::CenterlineResult offAxis;
  offAxis.Branches.resize(1);
  offAxis.Branches[0].Points = { Eigen::Vector3d(2.0, 0, 0) };
  fc::ComputeInscribedRadius(offAxis, surface);
  FC_CHECK_NEAR(offAxis.Branches[0].Radius[0], radius - 2.0, radius - facet + 1e-5); // float points

  // Errors: no surface, and a surface that is all caps.
  FC_CHECK_THROWS(fc::ComputeInscribedRadius(result, nullptr), fc::InputError);
  for (vtkIdType c = 0; c < ids->GetNumberOfTuples(); ++c) { ids->SetValue(c, fc::InletId); }
  FC_CHECK_THROWS(fc::ComputeInscribedRadius(result, surface), fc::InputError);
  return EXIT_SUCCESS;
}
