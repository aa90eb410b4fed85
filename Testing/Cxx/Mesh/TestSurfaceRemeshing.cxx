// RemeshToEdgeLength on a tube of needles (a decimated vessel's wall): the
// result is closed and consistently oriented, keeps every label and every
// rim point, lies on the input, has no edge longer than asked and far better
// shaped triangles, follows a size field that changes along the tube, and
// carries point fields. A surface that is not closed is refused.
#include "NeedleTube.h"
#include "SurfaceRemeshing.h"
#include "TestingMacros.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkStaticCellLocator.h>

namespace {

std::vector<int> BoundaryIds(vtkPolyData* surface)
{
  vtkDataArray* ids = surface->GetCellData()->GetArray(fc::BoundaryIdArrayName);
  std::vector<int> result;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c) result.push_back(static_cast<int>(ids->GetTuple1(c)));
  return result;
}

Eigen::Vector3d Point(vtkPolyData* surface, vtkIdType v)
{
  Eigen::Vector3d p;
  surface->GetPoint(v, p.data());
  return p;
}

struct Shape {
  double LongestEdgeOverAsked = 0; // each edge over the mean of `asked` at its ends
  double SmallestAngleDegrees = 180;
};

template <typename Asked>
Shape MeasureShape(vtkPolyData* surface, Asked asked)
{
  Shape shape;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    surface->GetCellPoints(c, npts, pts);
    const Eigen::Vector3d corners[3] = {Point(surface, pts[0]), Point(surface, pts[1]), Point(surface, pts[2])};
    for (int i = 0; i < 3; ++i)
    {
      const Eigen::Vector3d u = corners[(i + 1) % 3] - corners[i], w = corners[(i + 2) % 3] - corners[i];
      const double angle = std::acos(std::clamp(u.dot(w) / (u.norm() * w.norm()), -1.0, 1.0)) * 180 / M_PI;
      shape.SmallestAngleDegrees = std::min(shape.SmallestAngleDegrees, angle);
      const double meanAsked = 0.5 * (asked(corners[i]) + asked(corners[(i + 1) % 3]));
      shape.LongestEdgeOverAsked = std::max(shape.LongestEdgeOverAsked, u.norm() / meanAsked);
    }
  }
  return shape;
}

// Every edge once each way: closed and consistently oriented.
bool ClosedAndOriented(vtkPolyData* surface)
{
  std::set<std::pair<vtkIdType, vtkIdType>> directed;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    surface->GetCellPoints(c, npts, pts);
    if (npts != 3) return false;
    for (int i = 0; i < 3; ++i)
      if (!directed.insert({pts[i], pts[(i + 1) % 3]}).second) return false;
  }
  for (const auto& edge : directed)
    if (!directed.count({edge.second, edge.first})) return false;
  return true;
}

} // namespace

int main()
{
  return fctest::RunReportingExceptions([&] {
    // R = 1, 10 long, 32 points around: wall triangles 10 long, 0.2 wide.
    const double length = 10;
    const fc::CappedSurface tube = fctest::MakeNeedleTube(32, length, 2);
    vtkPolyData* input = tube.Surface;
    const std::vector<int> labels = BoundaryIds(input);
    // The size asked for: 0.25 at the inlet, 0.5 at the outlet (linear in
    // between, as interpolated on the needles); a field z carried along.
    auto asked = [&](const Eigen::Vector3d& p) { return 0.25 + 0.25 * p.z() / length; };
    const Shape before = MeasureShape(input, asked);
    std::vector<double> longest, height;
    for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
    {
      const Eigen::Vector3d p = Point(input, v);
      longest.push_back(asked(p));
      height.push_back(p.z());
    }
    const fc::RemeshedSurface remeshed = fc::RemeshToEdgeLength(input, labels, longest, {height});
    FC_CHECK(remeshed.Surface != nullptr);
    vtkPolyData* output = remeshed.Surface;
    const Shape after = MeasureShape(output, asked);
    std::printf("needle tube: %lld -> %lld triangles; smallest angle %.1f -> %.1f degrees; longest edge / asked "
                "%.2f -> %.2f\n",
      static_cast<long long>(input->GetNumberOfPolys()), static_cast<long long>(output->GetNumberOfPolys()),
      before.SmallestAngleDegrees, after.SmallestAngleDegrees, before.LongestEdgeOverAsked, after.LongestEdgeOverAsked);

    FC_CHECK(ClosedAndOriented(output));
    // Every label is kept, and the rims are: each input point of a ring is
    // still a point of the result.
    const std::vector<int> outputLabels = BoundaryIds(output);
    FC_CHECK(std::set<int>(outputLabels.begin(), outputLabels.end()) == std::set<int>(labels.begin(), labels.end()));
    vtkNew<vtkStaticCellLocator> onInput;
    onInput->SetDataSet(input);
    onInput->BuildLocator();
    std::set<std::array<long long, 3>> outputPoints;
    for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
    {
      const Eigen::Vector3d p = Point(output, v);
      outputPoints.insert({std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)});
      double closest[3], distance2;
      vtkIdType cell;
      int subId;
      onInput->FindClosestPoint(p.data(), closest, cell, subId, distance2);
      FC_CHECK(std::sqrt(distance2) < 1e-9); // on the input surface
      FC_CHECK_NEAR(remeshed.PointFields[0][v], p.z(), 1e-9); // a linear field, interpolated exactly
    }
    for (vtkIdType v = 0; v < 64; ++v) // the two rings
    {
      const Eigen::Vector3d p = Point(input, v);
      FC_CHECK(outputPoints.count({std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)}) == 1);
    }
    // No edge longer than asked, and no needles left.
    FC_CHECK(before.LongestEdgeOverAsked > 20);
    FC_CHECK(after.LongestEdgeOverAsked <= 1 + 1e-9);
    FC_CHECK(before.SmallestAngleDegrees < 2);
    FC_CHECK(after.SmallestAngleDegrees > 10 * before.SmallestAngleDegrees);

    // An open surface (the tube without its caps) is refused.
    vtkNew<vtkPolyData> open;
    vtkNew<vtkCellArray> wall;
    std::vector<int> wallLabels;
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      if (labels[c] != fc::WallId) continue;
      vtkIdType npts;
      const vtkIdType* pts;
      input->GetCellPoints(c, npts, pts);
      wall->InsertNextCell(npts, pts);
      wallLabels.push_back(fc::WallId);
    }
    open->SetPoints(input->GetPoints());
    open->SetPolys(wall);
    FC_CHECK(fc::RemeshToEdgeLength(open, wallLabels, longest, {}).Surface == nullptr);
    return EXIT_SUCCESS;
  });
}
