#include "PressureSampleTetrahedralization.h"

#include "Errors.h"
#include "TetMeshLocator.h"
#include "TetrahedronQuality.h"

#ifdef FLOWCENTERLINE_HAVE_DELAUNAY
#include "LumenMesher.h"
#endif

#include <string>

namespace fc {

TetMesh KeepLumenTetrahedra(const TetMesh& delaunay, const TetMesh& lumen, double minimumQuality,
  const Progress& progress)
{
  if (delaunay.NumberOfPoints() != lumen.NumberOfPoints())
  {
    throw InputError("isobars: the Delaunay tetrahedralization has " + std::to_string(delaunay.NumberOfPoints()) +
      " points but the lumen mesh " + std::to_string(lumen.NumberOfPoints()) + "; the pressure samples must be kept as they are");
  }
  TetMesh kept = FilterTetrahedraByQuality(delaunay, minimumQuality);
  kept.Boundaries = lumen.Boundaries;
  const TetMeshLocator locator(lumen);
  size_t n = 0;
  for (size_t t = 0; t < kept.Tetrahedra.size(); ++t)
  {
    if ((t & 4095) == 0)
    {
      progress.Check();
    }
    const auto& tet = kept.Tetrahedra[t];
    const Eigen::Vector3d centroid = 0.25 * (kept.Points[tet[0]] + kept.Points[tet[1]] + kept.Points[tet[2]] + kept.Points[tet[3]]);
    if (locator.Contains(centroid))
    {
      kept.Tetrahedra[n++] = tet;
    }
  }
  kept.Tetrahedra.resize(n);
  return kept;
}

TetMesh RetetrahedralizePressureSamples(const TetMesh& lumen, double minimumQuality, const Progress& progress)
{
#ifdef FLOWCENTERLINE_HAVE_DELAUNAY
  const TetMesh delaunay = DelaunayTetrahedralize(lumen.Points);
  for (int i = 0; i < delaunay.NumberOfPoints() && i < lumen.NumberOfPoints(); ++i)
  {
    if ((delaunay.Points[i] - lumen.Points[i]).squaredNorm() > 0)
    {
      throw ComputeError("isobars: the Delaunay tetrahedralization moved or reordered pressure sample " +
        std::to_string(i) + " " + FormatPoint(lumen.Points[i].data()));
    }
  }
  return KeepLumenTetrahedra(delaunay, lumen, minimumQuality, progress);
#else
  (void)lumen;
  (void)minimumQuality;
  (void)progress;
  throw ComputeError("isobars: re-tetrahedralizing the pressure samples needs the Mesh stage "
    "(DelaunayTetrahedralize), which this build lacks; march on the lumen mesh instead");
#endif
}

} // namespace fc
