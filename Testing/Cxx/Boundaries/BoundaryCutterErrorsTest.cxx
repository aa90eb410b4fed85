// Endpoints that cannot work give an fc::InputError naming the endpoint by
// role and coordinates and saying what is wrong.
#include "BoundaryCutter.h"
#include "Errors.h"
#include "TestSurfaces.h"
#include "TestingMacros.h"

#include <vtkAppendPolyData.h>

#include <cstdio>
#include <limits>

namespace {

std::string ErrorOf(vtkPolyData* surface, const std::vector<Eigen::Vector3d>& endpoints)
{
  return fctest::ErrorMessage<fc::InputError>([&] { fc::CutAndCapBoundaries(surface, endpoints); });
}

using fctest::Contains;

std::string Where(const Eigen::Vector3d& p)
{
  return fc::FormatPoint(p.data());
}

} // namespace

int main()
{
  const double r = 3.0, length = 30.0;
  fctest::Frame frame;
  vtkSmartPointer<vtkPolyData> closed = fctest::MakeTube(r, length, fctest::TubeEnd::Flat, frame);
  vtkSmartPointer<vtkPolyData> open = fctest::MakeTube(r, length, fctest::TubeEnd::Open, frame);
  const Eigen::Vector3d bottom = frame.At(0, 0, 0), top = frame.At(0, 0, length);

  std::string message = ErrorOf(closed, {});
  FC_CHECK(Contains(message, "an inlet and at least one outlet") && Contains(message, "got 0 points"));
  message = ErrorOf(closed, { bottom });
  FC_CHECK(Contains(message, "got 1 point)"));

  message = ErrorOf(closed, { bottom, Eigen::Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 0) });
  FC_CHECK(Contains(message, "outlet 1 point has a NaN"));

  // Far beyond the end.
  const Eigen::Vector3d far = frame.At(0, 0, length + 20);
  message = ErrorOf(closed, { bottom, far });
  FC_CHECK(Contains(message, "the outlet 1 point " + Where(far) + " is 20.00 mm from the surface"));

  // Two points on one closed end.
  const Eigen::Vector3d second = frame.At(0.5 * r, 0, length);
  message = ErrorOf(closed, { bottom, top, second });
  FC_CHECK(Contains(message, "outlet 1 point " + Where(top)) && Contains(message, "outlet 2 point " + Where(second)) &&
    Contains(message, "same vessel end"));
  message = ErrorOf(closed, { top, bottom, frame.At(0, 0.3 * r, 0) });
  FC_CHECK(Contains(message, "same vessel end"));

  // Two points at one open end.
  message = ErrorOf(open, { bottom, top, frame.At(0.2 * r, 0, length + 1) });
  FC_CHECK(Contains(message, "outlet 2 point") && Contains(message, "outlet 1 point") && Contains(message, "same open end"));

  // An open end that no point names.
  message = ErrorOf(open, { bottom, frame.At(0, 0, 0.5 * length) });
  FC_CHECK(Contains(message, "open at a rim around (") && Contains(message, "30.00) (radius 2.99 mm)") &&
    Contains(message, "no inlet or outlet point"));

  // A point on the side of the tube, far from either end.
  const Eigen::Vector3d side = frame.At(r, 0, 0.5 * length);
  message = ErrorOf(closed, { bottom, side });
  FC_CHECK(Contains(message, "the outlet 1 point " + Where(side)) && Contains(message, "could not be cut cleanly"));

  // Two separate pieces.
  fctest::Frame shifted;
  shifted.Origin = Eigen::Vector3d(20, 0, 0);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(closed);
  append->AddInputData(fctest::MakeTube(r, length, fctest::TubeEnd::Flat, shifted));
  append->Update();
  message = ErrorOf(append->GetOutput(), { bottom, top });
  FC_CHECK(Contains(message, "2 separate components"));
  return EXIT_SUCCESS;
}
