#include "TetMesh.h"

#include <Eigen/Geometry>

namespace fc {

double TetMesh::TetrahedronVolume(int t) const
{
  const auto& tet = this->Tetrahedra[t];
  const Eigen::Vector3d& a = this->Points[tet[0]];
  return (this->Points[tet[1]] - a).dot((this->Points[tet[2]] - a).cross(this->Points[tet[3]] - a)) / 6.0;
}

double TetMesh::Volume() const
{
  double volume = 0;
  for (int t = 0; t < this->NumberOfTetrahedra(); ++t)
  {
    volume += this->TetrahedronVolume(t);
  }
  return volume;
}

double TetMesh::BoundaryArea(int boundaryId) const
{
  double area = 0;
  for (size_t f = 0; f < this->Faces.size(); ++f)
  {
    if (this->FaceBoundaryIds[f] != boundaryId)
    {
      continue;
    }
    const auto& face = this->Faces[f];
    area += 0.5 * (this->Points[face[1]] - this->Points[face[0]]).cross(this->Points[face[2]] - this->Points[face[0]]).norm();
  }
  return area;
}

} // namespace fc
