#include "Phantom.h"

#include <Eigen/Geometry>
#include <limits>

namespace fc {

namespace {
// Nearest point on the polylines: branch, segment index and parameter.
struct NearestCenterlinePoint {
  double Distance = std::numeric_limits<double>::infinity();
  size_t Branch = 0;
  size_t Segment = 0;
  double T = 0;
};

NearestCenterlinePoint FindNearest(const std::vector<std::vector<Eigen::Vector3d>>& lines, const Eigen::Vector3d& p)
{
  NearestCenterlinePoint best;
  for (size_t b = 0; b < lines.size(); ++b)
  {
    const auto& line = lines[b];
    if (line.size() == 1)
    {
      const double d = (p - line[0]).norm();
      if (d < best.Distance)
      {
        best = {d, b, 0, 0};
      }
      continue;
    }
    for (size_t i = 0; i + 1 < line.size(); ++i)
    {
      const Eigen::Vector3d ab = line[i + 1] - line[i];
      const double length2 = ab.squaredNorm();
      double t = length2 > 0 ? (p - line[i]).dot(ab) / length2 : 0;
      t = std::min(1.0, std::max(0.0, t));
      const double d = (p - (line[i] + t * ab)).norm();
      if (d < best.Distance)
      {
        best = {d, b, i, t};
      }
    }
  }
  return best;
}
} // namespace

double Phantom::DistanceToTrueCenterline(const Eigen::Vector3d& p) const
{
  return FindNearest(this->TrueCenterline, p).Distance;
}

double Phantom::TrueRadiusAt(const Eigen::Vector3d& p) const
{
  const NearestCenterlinePoint nearest = FindNearest(this->TrueCenterline, p);
  if (nearest.Branch >= this->TrueRadius.size() || this->TrueRadius[nearest.Branch].empty())
  {
    return this->NominalRadius;
  }
  const auto& radii = this->TrueRadius[nearest.Branch];
  if (nearest.Segment + 1 >= radii.size())
  {
    return radii.back();
  }
  return (1 - nearest.T) * radii[nearest.Segment] + nearest.T * radii[nearest.Segment + 1];
}

double Phantom::TrueCenterlineLength() const
{
  double length = 0;
  for (const auto& line : this->TrueCenterline)
  {
    for (size_t i = 0; i + 1 < line.size(); ++i)
    {
      length += (line[i + 1] - line[i]).norm();
    }
  }
  return length;
}

} // namespace fc
