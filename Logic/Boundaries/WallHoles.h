#pragma once
// A small hole in the side of a vessel wall (triangles an export, a repair
// or a hand edit lost) is not a vessel end, though it is an open rim like
// one: a vessel end is cut across the vessel, so the wall beside its rim runs
// along the rim's normal, while around a hole the wall lies across it. Such
// holes are closed before the ends are found and cut, as the user expects;
// they would otherwise count as outlets, or stop a run with "open at a rim
// that no inlet or outlet point is near".
#include <Eigen/Core>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace fc {

struct WallHoleFilling {
  vtkSmartPointer<vtkPolyData> Surface; // the input itself when no hole was found
  int Holes = 0;
  double LargestRadius = 0;             // sqrt(area / pi) of the largest hole closed
  Eigen::Vector3d LargestCenter = Eigen::Vector3d::Zero();
};

// The wall beside an open rim, measured as the length-weighted mean of
// |n_wall . n_rim| over the triangles along it: at most 2/pi (0.64) for any
// plane cut of a cylinder, above 0.9 around a hole of up to half the vessel's
// radius. Rims above HoleAlignment are holes.
constexpr double HoleAlignment = 0.8;

// Closes every open rim of `surface` that is a hole in the wall with a flat
// patch (CapTriangulator), its triangles taking the cell data (ModelFaceID
// among them) of the wall triangle beside the rim, its new points the point
// data of the nearest rim point. Other rims stay open, and so does a rim an
// endpoint is near (within 1.5 of its radii of its centre): a side branch
// clipped flush with the wall is such a rim, and a point there makes it an
// outlet.
WallHoleFilling FillWallHoles(vtkPolyData* surface, const std::vector<Eigen::Vector3d>& endpoints = {});

// "closed 2 small holes in the vessel wall (the largest of radius 0.31 mm,
// around (x, y, z)) ...": the note that tells the user.
std::string DescribeFilledWallHoles(const WallHoleFilling& filling);

} // namespace fc
