#include "CenterlineResult.h"

#include <algorithm>

namespace fc {

double CenterlineBranch::Length() const
{
  double length = 0;
  for (size_t i = 1; i < this->Points.size(); ++i)
  {
    length += (this->Points[i] - this->Points[i - 1]).norm();
  }
  return length;
}

std::vector<int> CenterlineResult::PathToOutlet(int outletBoundaryId) const
{
  std::vector<int> path;
  for (const CenterlineBranch& branch : this->Branches)
  {
    if (branch.EndBoundaryId == outletBoundaryId)
    {
      for (int id = branch.Id; id >= 0; id = this->Branches[id].ParentId)
      {
        path.push_back(id);
      }
      std::reverse(path.begin(), path.end());
      break;
    }
  }
  return path;
}

std::vector<Eigen::Vector3d> CenterlineResult::PathPoints(int outletBoundaryId) const
{
  std::vector<Eigen::Vector3d> points;
  for (int id : this->PathToOutlet(outletBoundaryId))
  {
    const std::vector<Eigen::Vector3d>& branchPoints = this->Branches[id].Points;
    size_t first = (!points.empty() && !branchPoints.empty() && (points.back() - branchPoints.front()).norm() < 1e-9) ? 1 : 0;
    points.insert(points.end(), branchPoints.begin() + first, branchPoints.end());
  }
  return points;
}

} // namespace fc
