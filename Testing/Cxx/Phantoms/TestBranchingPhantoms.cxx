// Y bifurcation and trifurcation: closed implicit-surface phantoms with flat,
// tagged caps and straight analytic centerline segments.
#include "BranchingPhantoms.h"
#include "PhantomChecks.h"

#include <Eigen/Geometry>

#include <vtkCell.h>
#include <vtkDataArray.h>

namespace {
// Volume of the sharp union of capsules cut by the end planes, by a midpoint
// rule on a fine grid: independent of the phantom's own construction.
double UnionVolume(const fc::Phantom& phantom, const std::vector<fc::BranchSegment>& segments, double step)
{
  double bounds[6];
  phantom.ClosedSurface->GetBounds(bounds);
  double volume = 0;
  for (double x = bounds[0] - step; x <= bounds[1] + step; x += step)
    for (double y = bounds[2] - step; y <= bounds[3] + step; y += step)
      for (double z = bounds[4] - step; z <= bounds[5] + step; z += step)
      {
        const Eigen::Vector3d p(x, y, z);
        bool beyondEnd = false;
        for (const fc::Boundary& b : phantom.Capped.Boundaries)
        {
          beyondEnd = beyondEnd || ((p - b.RequestedPoint).dot(b.Normal) > 0 && (p - b.RequestedPoint).norm() < 2 * b.Radius);
        }
        if (beyondEnd)
        {
          continue;
        }
        for (const fc::BranchSegment& s : segments)
        {
          const Eigen::Vector3d ab = s.End - s.Start;
          const double t = std::min(1.0, std::max(0.0, (p - s.Start).dot(ab) / ab.squaredNorm()));
          if ((p - (s.Start + t * ab)).norm() < s.Radius)
          {
            volume += step * step * step;
            break;
          }
        }
      }
  return volume;
}
} // namespace

int main()
{
  {
    const double angle = M_PI / 3, lp = 6, ld = 6, rp = 1.0, rd = 0.8;
    const fc::Phantom y = fc::MakeYBifurcation(rp, rd, angle, lp, ld);
    const Eigen::Vector3d j(0, 0, lp);
    const std::vector<fc::BranchSegment> segments = {{Eigen::Vector3d::Zero(), j, rp},
      {j, j + ld * Eigen::Vector3d(std::sin(angle / 2), 0, std::cos(angle / 2)), rd},
      {j, j + ld * Eigen::Vector3d(-std::sin(angle / 2), 0, std::cos(angle / 2)), rd}};
    const double volume = UnionVolume(y, segments, 0.04);
    if (fctest::CheckPhantom(y, volume, 0.03, {rp, rd, rd}, lp + 2 * ld, 10) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
    FC_CHECK(y.TrueCenterline.size() == 3);
    // Away from the junction the wall is the analytic cylinder within 1 % R.
    double worst = 0;
    vtkPolyData* surface = y.Capped.Surface;
    vtkDataArray* tags = surface->GetCellData()->GetArray("BoundaryId");
    std::vector<char> onCap(surface->GetNumberOfPoints(), 0);
    for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
    {
      if (tags->GetTuple1(c) != fc::WallId)
      {
        for (int i = 0; i < 3; ++i)
        {
          onCap[surface->GetCell(c)->GetPointId(i)] = 1;
        }
      }
    }
    for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
    {
      Eigen::Vector3d p;
      surface->GetPoint(v, p.data());
      if (!onCap[v] && (p - j).norm() > 3 * rp)
      {
        worst = std::max(worst, std::fabs(y.DistanceToTrueCenterline(p) - y.TrueRadiusAt(p)) / y.TrueRadiusAt(p));
      }
    }
    std::printf("Y wall away from the junction: within %.2f %% of the radius\n", 100 * worst);
    FC_CHECK(worst <= 0.01);
    FC_CHECK_NEAR((y.TrueCenterline[0].back() - j).norm(), 0, 1e-12);
    FC_CHECK_NEAR((y.TrueCenterline[1].front() - j).norm(), 0, 1e-12);
    FC_CHECK(y.Capped.Boundaries[1].Center.x() > 0 && y.Capped.Boundaries[2].Center.x() < 0);
    FC_CHECK_NEAR(y.TrueRadiusAt(Eigen::Vector3d(0, 0, 2)), rp, 1e-12);
    FC_CHECK_NEAR(y.TrueRadiusAt(segments[1].End), rd, 1e-12);
  }
  {
    const double rp = 1.0, lp = 6, ld = 6;
    const std::vector<double> rd = {0.8, 0.6, 0.5};
    const fc::Phantom tri = fc::MakeTrifurcation(rp, rd, lp, ld);
    std::vector<fc::BranchSegment> segments = {{Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, lp), rp}};
    for (int k = 0; k < 3; ++k)
    {
      segments.push_back({tri.TrueCenterline[k + 1].front(), tri.TrueCenterline[k + 1].back(), rd[k]});
    }
    const double volume = UnionVolume(tri, segments, 0.04);
    if (fctest::CheckPhantom(tri, volume, 0.03, {rp, rd[0], rd[1], rd[2]}, lp + 3 * ld, 10) != EXIT_SUCCESS)
    {
      return EXIT_FAILURE;
    }
    FC_CHECK(tri.TrueCenterline.size() == 4);
  }
  FC_CHECK_THROWS(fc::MakeYBifurcation(1.0, 0.8, 4.0), fc::InputError);
  return EXIT_SUCCESS;
}
