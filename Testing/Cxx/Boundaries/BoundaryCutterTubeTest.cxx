// Cutting and capping straight tubes with flat (kept as caps), round and open ends, a
// U-shaped tube whose two ends lie in one plane, progress and cancellation.
#include "BoundaryCutter.h"
#include "CappedSurfaceChecks.h"
#include "Errors.h"
#include "TestSurfaces.h"
#include "TestingMacros.h"

#include <atomic>
#include <cmath>
#include <cstdio>

namespace {

const double Radius = 3.0;
const double Length = 30.0;

fctest::Frame TiltedFrame()
{
  fctest::Frame frame;
  frame.Origin = Eigen::Vector3d(10, -4, 7);
  frame.Axis = Eigen::Vector3d(1, 2, 2).normalized();
  return frame;
}

// Distance of p from the tube's axis line.
double FromAxis(const fctest::Frame& frame, const Eigen::Vector3d& p)
{
  const Eigen::Vector3d d = p - frame.Origin;
  return (d - d.dot(frame.Axis) * frame.Axis).norm();
}

int CheckTubeEnds(const char* name, const fc::CappedSurface& capped, const fctest::Frame& frame, double areaTolerance,
  double expectedArea)
{
  std::printf("== %s\n", name);
  if (fctest::CheckCappedSurface(capped, 2, nullptr) != EXIT_SUCCESS)
    return EXIT_FAILURE;
  const fc::Boundary& inlet = capped.Boundaries[0];
  const fc::Boundary& outlet = capped.Boundaries[1];
  FC_CHECK_NEAR(inlet.Area, expectedArea, areaTolerance * expectedArea);
  FC_CHECK_NEAR(outlet.Area, expectedArea, areaTolerance * expectedArea);
  const double cosOneDegree = std::cos(M_PI / 180.0);
  FC_CHECK(inlet.Normal.dot(-frame.Axis) > cosOneDegree);
  FC_CHECK(outlet.Normal.dot(frame.Axis) > cosOneDegree);
  FC_CHECK(FromAxis(frame, inlet.Center) < 0.05 * Radius);
  FC_CHECK(FromAxis(frame, outlet.Center) < 0.05 * Radius);
  return EXIT_SUCCESS;
}

} // namespace

int main()
{
  const fctest::Frame frame = TiltedFrame();
  // The sections cross a 32-sided tube between its rings: a polygon of the
  // same area as the rings' to within a fraction of a percent.
  const double polygonArea = 0.5 * 32 * Radius * Radius * std::sin(2 * M_PI / 32);

  // Flat ends, points at the cap centres: the flat ends already are the caps
  // (issue 13), nothing is cut away.
  {
    vtkSmartPointer<vtkPolyData> tube = fctest::MakeTube(Radius, Length, fctest::TubeEnd::Flat, frame);
    const fc::CappedSurface capped =
      fc::CutAndCapBoundaries(tube, { frame.At(0, 0, 0), frame.At(0, 0, Length) });
    if (CheckTubeEnds("flat ends", capped, frame, 0.015, polygonArea) != EXIT_SUCCESS)
      return EXIT_FAILURE;
    const double inletDepth = (capped.Boundaries[0].Center - frame.Origin).dot(frame.Axis);
    const double outletDepth = Length - (capped.Boundaries[1].Center - frame.Origin).dot(frame.Axis);
    std::printf("cut depths %.2g and %.2g mm\n", inletDepth, outletDepth);
    FC_CHECK(std::fabs(inletDepth) < 1e-6 * Radius);
    FC_CHECK(std::fabs(outletDepth) < 1e-6 * Radius);
  }

  // Flat ends, points off centre on the caps, and a coarser tube.
  {
    vtkSmartPointer<vtkPolyData> tube = fctest::MakeTube(Radius, Length, fctest::TubeEnd::Flat, frame, 20);
    const fc::CappedSurface capped =
      fc::CutAndCapBoundaries(tube, { frame.At(0.6 * Radius, 0, 0), frame.At(0, -0.5 * Radius, Length) });
    const double area20 = 0.5 * 20 * Radius * Radius * std::sin(2 * M_PI / 20);
    if (CheckTubeEnds("off-centre points", capped, frame, 0.015, area20) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  }

  // Round ends, points at the poles: the cut goes below the dome.
  {
    vtkSmartPointer<vtkPolyData> tube = fctest::MakeTube(Radius, Length, fctest::TubeEnd::Round, frame);
    const fc::CappedSurface capped =
      fc::CutAndCapBoundaries(tube, { frame.At(0, 0, -Radius), frame.At(0, 0, Length + Radius) });
    if (CheckTubeEnds("round ends", capped, frame, 0.08, polygonArea) != EXIT_SUCCESS)
      return EXIT_FAILURE;
  }

  // Open ends, points a little beyond the rims: the rims are capped as they are.
  {
    vtkSmartPointer<vtkPolyData> tube = fctest::MakeTube(Radius, Length, fctest::TubeEnd::Open, frame);
    const fc::CappedSurface capped =
      fc::CutAndCapBoundaries(tube, { frame.At(0, 0, -1), frame.At(0.5, 0, Length + 2) });
    if (CheckTubeEnds("open ends", capped, frame, 1e-6, polygonArea) != EXIT_SUCCESS)
      return EXIT_FAILURE;
    FC_CHECK_NEAR((capped.Boundaries[0].Center - frame.Origin).dot(frame.Axis), 0.0, 1e-5);
    // Nothing was cut away: every input triangle is still wall.
    vtkIntArray* ids = vtkIntArray::SafeDownCast(capped.Surface->GetCellData()->GetArray(fc::BoundaryIdArrayName));
    vtkIdType wall = 0;
    for (vtkIdType c = 0; c < ids->GetNumberOfTuples(); ++c)
      wall += ids->GetValue(c) == fc::WallId;
    FC_CHECK(wall == tube->GetNumberOfPolys());
  }

  // A U whose two flat ends share a plane: capping one end must leave the other alone.
  {
    const double radius = 2.0;
    vtkSmartPointer<vtkPolyData> u = fctest::MakeUTube(radius, 20.0);
    const fc::CappedSurface capped =
      fc::CutAndCapBoundaries(u, { Eigen::Vector3d(-4, 0, 20), Eigen::Vector3d(4, 0, 20), });
    std::printf("== U tube\n");
    if (fctest::CheckCappedSurface(capped, 2, nullptr) != EXIT_SUCCESS)
      return EXIT_FAILURE;
    const double area = 0.5 * 32 * radius * radius * std::sin(2 * M_PI / 32);
    // vtkTubeFilter's long strip triangles cut the corners of the section.
    for (const fc::Boundary& b : capped.Boundaries)
    {
      FC_CHECK_NEAR(b.Area, area, 0.04 * area);
      FC_CHECK(b.Normal.z() > std::cos(M_PI / 180.0));
      FC_CHECK_NEAR(std::abs(b.Center.x()), 4.0, 0.05 * radius);
      FC_CHECK_NEAR(b.Center.z(), 20.0, 1e-6 * radius); // the flat ends are the caps (issue 13)
    }
  }

  // Progress: named, increasing, ending at 1; cancellation stops the stage.
  {
    vtkSmartPointer<vtkPolyData> tube = fctest::MakeTube(Radius, Length, fctest::TubeEnd::Flat, frame);
    std::vector<double> fractions;
    bool named = true;
    fc::Progress progress([&](const std::string& stage, double fraction, const std::string&) {
      named = named && stage == "Cutting boundaries";
      fractions.push_back(fraction);
    });
    fc::CutAndCapBoundaries(tube, { frame.At(0, 0, 0), frame.At(0, 0, Length) }, progress);
    FC_CHECK(named);
    FC_CHECK(fractions.size() >= 3);
    FC_CHECK(fractions.front() == 0.0 && fractions.back() == 1.0);
    FC_CHECK(std::is_sorted(fractions.begin(), fractions.end()));

    std::atomic<bool> cancel(true);
    fc::Progress cancelled([](const std::string&, double, const std::string&) {}, &cancel);
    FC_CHECK_THROWS((fc::CutAndCapBoundaries(tube, { frame.At(0, 0, 0), frame.At(0, 0, Length) }, cancelled)), fc::Cancelled);
  }
  return EXIT_SUCCESS;
}
