#pragma once
// The separate pieces of a triangle surface (connected through shared edges)
// and the choice of the one that is the vessel: a surface file or a labelmap
// surface often carries small stray pieces beside the vessel (specks of
// noise, a cut-off bit of another vessel), which the mesher cannot take.
#include <Eigen/Core>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace fc {

struct SurfaceComponent {
  vtkIdType Triangles = 0;
  double Area = 0;
  Eigen::Vector3d Sample = Eigen::Vector3d::Zero(); // a point of one of its triangles
};

// Component index of every cell (-1 for cells that are not triangles), and
// each component's size in `components`.
std::vector<int> LabelSurfaceComponents(vtkPolyData* surface, std::vector<SurfaceComponent>& components);

struct KeptComponent {
  vtkSmartPointer<vtkPolyData> Surface; // the input itself when it has one piece
  std::vector<std::string> Notes;       // how many pieces were dropped and their size
};

// The piece of surface the vessel is: the one most of points lie on (nearest
// to; the first point breaks ties), or, with no points, the largest by area.
// The other pieces, each smaller than a quarter of its area, are dropped with
// a note naming how many and their size. Throws InputError naming what and
// both pieces when another piece is larger than that: another vessel, or the
// vessel in two pieces, is not for us to drop.
KeptComponent KeepVesselComponent(vtkPolyData* surface, const std::vector<Eigen::Vector3d>& points, const std::string& what);

} // namespace fc
