#include "TetrahedronQuality.h"

#include "Errors.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace fc {

double TetrahedronQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
  const Eigen::Vector3d& c, const Eigen::Vector3d& d)
{
  const double volume = (b - a).dot((c - a).cross(d - a)) / 6.0;
  const double sumSquares = (b - a).squaredNorm() + (c - a).squaredNorm() + (d - a).squaredNorm() +
    (c - b).squaredNorm() + (d - b).squaredNorm() + (d - c).squaredNorm();
  if (!(sumSquares > 0))
  {
    return 0;
  }
  const double rms = std::sqrt(sumSquares / 6.0);
  return 12.0 / std::sqrt(2.0) * volume / (rms * rms * rms);
}

TetMesh FilterTetrahedraByQuality(const TetMesh& mesh, double minimumQuality)
{
  if (!(minimumQuality >= 0 && minimumQuality < 1))
  {
    throw InputError("isobars: the minimum tetrahedron quality q' must be in [0, 1) (got " +
      std::to_string(minimumQuality) + ")");
  }
  TetMesh filtered;
  filtered.Points = mesh.Points;
  filtered.Boundaries = mesh.Boundaries;
  for (const auto& tet : mesh.Tetrahedra)
  {
    if (TetrahedronQuality(mesh.Points[tet[0]], mesh.Points[tet[1]], mesh.Points[tet[2]], mesh.Points[tet[3]]) > minimumQuality)
    {
      filtered.Tetrahedra.push_back(tet);
    }
  }
  return filtered;
}

} // namespace fc
