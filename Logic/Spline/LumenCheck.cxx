#include "LumenCheck.h"

#include "TetMeshLocator.h"

namespace fc {

std::vector<PointOutsideLumen> FindPointsOutsideLumen(const CenterlineResult& centerline, const TetMesh& lumen,
  double relativeTolerance)
{
  std::vector<PointOutsideLumen> outside;
  const TetMeshLocator locator(lumen);
  for (size_t b = 0; b < centerline.Branches.size(); ++b)
  {
    const std::vector<Eigen::Vector3d>& points = centerline.Branches[b].Points;
    for (size_t i = 0; i < points.size(); ++i)
    {
      if (locator.FindTetrahedron(points[i], relativeTolerance) < 0)
      {
        outside.push_back({ static_cast<int>(b), static_cast<int>(i), points[i] });
      }
    }
  }
  return outside;
}

} // namespace fc
