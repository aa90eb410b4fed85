#pragma once
// Inputs as they come from other tools, built from the phantoms in code:
// SimVascular-style models whose ModelFaceID has one wall face per vessel,
// labelmaps with specks, one-voxel bridges, diagonal-only contacts and holes,
// thresholded grey images with noise, surfaces with stray pieces beside the
// vessel, models decimated hard.
#include "CappedSurface.h"
#include "Phantom.h"
#include "SurfaceReader.h"

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkQuadricDecimation.h>
#include <vtkShortArray.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace fctest {

// surface decimated toward `triangles` triangles (vtkQuadricDecimation,
// volume preserving), as planning tools and Slicer's decimation leave a
// model: the wall becomes long slivers.
inline vtkSmartPointer<vtkPolyData> DecimatedTo(vtkPolyData* surface, vtkIdType triangles)
{
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputData(surface);
  decimate->SetTargetReduction(1.0 - double(triangles) / surface->GetNumberOfPolys());
  decimate->VolumePreservationOn();
  decimate->Update();
  vtkSmartPointer<vtkPolyData> result = decimate->GetOutput();
  return result;
}

// Distance from p to the segment ab.
inline double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

struct ModelFaceLayout {
  std::vector<int> CapIds;  // per boundary of the phantom (inlet, outlet 1, ...)
  std::vector<int> WallIds; // per true-centerline segment; one entry: a single wall face
  // Extra wall faces cut out of the first segment's wall, smaller than every
  // cap: a ring of that wall near the inlet and a round patch on its side.
  int RingId = -1, PatchId = -1;
};

// The phantom with a ModelFaceID cell array as SimVascular writes it. A wall
// triangle belongs to the segment whose tube it lies on (nearest |distance to
// the axis - radius|).
inline vtkSmartPointer<vtkPolyData> WithModelFaces(const fc::Phantom& phantom, const ModelFaceLayout& layout)
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(phantom.Capped.Surface);
  vtkDataArray* boundary = surface->GetCellData()->GetArray(fc::BoundaryIdArrayName);
  vtkNew<vtkIntArray> faces;
  faces->SetName("ModelFaceID");
  const Eigen::Vector3d inlet = phantom.Endpoints[0];
  const std::vector<Eigen::Vector3d>& trunk = phantom.TrueCenterline[0];
  const Eigen::Vector3d axis = (trunk.back() - trunk.front()).normalized();
  const Eigen::Vector3d side = axis.unitOrthogonal();
  const Eigen::Vector3d patchCenter = 0.5 * (trunk.front() + trunk.back()) + phantom.TrueRadius[0][0] * side;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    const int b = static_cast<int>(boundary->GetComponent(c, 0));
    if (b != fc::WallId)
    {
      faces->InsertNextValue(layout.CapIds[b - fc::InletId]);
      continue;
    }
    surface->GetCellPoints(c, ids);
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      Eigen::Vector3d p;
      surface->GetPoint(ids->GetId(k), p.data());
      center += p / 3.0;
    }
    size_t segment = 0;
    double best = 1e300;
    for (size_t s = 0; s < phantom.TrueCenterline.size(); ++s)
    {
      const double d = std::fabs(DistanceToSegment(center, phantom.TrueCenterline[s].front(), phantom.TrueCenterline[s].back()) -
        phantom.TrueRadius[s][0]);
      if (d < best)
      {
        best = d;
        segment = s;
      }
    }
    int id = layout.WallIds[std::min(segment, layout.WallIds.size() - 1)];
    if (segment == 0 && layout.RingId >= 0 && (center - inlet).dot(axis) < 0.25 * phantom.TrueRadius[0][0])
    {
      id = layout.RingId;
    }
    if (segment == 0 && layout.PatchId >= 0 && (center - patchCenter).norm() < 0.3 * phantom.TrueRadius[0][0])
    {
      id = layout.PatchId;
    }
    faces->InsertNextValue(id);
  }
  surface->GetCellData()->RemoveArray(fc::BoundaryIdArrayName);
  surface->GetCellData()->AddArray(faces);
  return fc::PrepareSurface(surface, "phantom with ModelFaceID");
}

// The phantom's closed surface with small closed spheres (radius 0.15 R)
// and one open triangle strip (a scrap of another vessel) beside it.
inline vtkSmartPointer<vtkPolyData> WithStrayPieces(const fc::Phantom& phantom, int spheres, unsigned int seed)
{
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(phantom.ClosedSurface);
  double bounds[6];
  phantom.ClosedSurface->GetBounds(bounds);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const double r = phantom.NominalRadius;
  int placed = 0;
  for (int attempt = 0; placed < spheres && attempt < 1000; ++attempt)
  {
    const Eigen::Vector3d c(bounds[0] - r + unit(random) * (bounds[1] - bounds[0] + 2 * r),
      bounds[2] - r + unit(random) * (bounds[3] - bounds[2] + 2 * r), bounds[4] + unit(random) * (bounds[5] - bounds[4]));
    if (phantom.DistanceToTrueCenterline(c) < phantom.TrueRadiusAt(c) + 0.5 * r)
    {
      continue; // keep clear of the wall
    }
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(c.data());
    sphere->SetRadius(0.15 * r);
    sphere->SetThetaResolution(8);
    sphere->SetPhiResolution(6);
    sphere->Update();
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(sphere->GetOutput());
    append->AddInputData(copy);
    ++placed;
  }
  // An open scrap: two triangles a radius off the inlet.
  vtkNew<vtkPolyData> scrap;
  vtkNew<vtkPoints> points;
  const Eigen::Vector3d o = phantom.Endpoints[0] + Eigen::Vector3d(2.5 * r, 0, 0);
  points->InsertNextPoint(o.data());
  for (const Eigen::Vector3d& corner : { Eigen::Vector3d(0.3 * r, 0, 0), Eigen::Vector3d(0.3 * r, 0.3 * r, 0), Eigen::Vector3d(0, 0.3 * r, 0.1 * r) })
  {
    const Eigen::Vector3d p = o + corner;
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> triangles;
  const vtkIdType t0[3] = { 0, 1, 2 }, t1[3] = { 0, 2, 3 };
  triangles->InsertNextCell(3, t0);
  triangles->InsertNextCell(3, t1);
  scrap->SetPoints(points);
  scrap->SetPolys(triangles);
  append->AddInputData(scrap);
  append->Update();
  return fc::PrepareSurface(append->GetOutput(), "phantom with stray pieces");
}

// `surface` with the triangles removed whose centers lie within radii[k] of
// centers[k], prepared as a read surface is (cell data, ModelFaceID among
// them, kept).
inline vtkSmartPointer<vtkPolyData> WithTrianglesRemovedNear(vtkPolyData* surface,
  const std::vector<Eigen::Vector3d>& centers, const std::vector<double>& radii, const std::string& what)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(surface);
  result->BuildLinks();
  for (vtkIdType c = 0; c < result->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    result->GetCellPoints(c, npts, pts);
    Eigen::Vector3d mid = Eigen::Vector3d::Zero();
    for (vtkIdType i = 0; i < npts; ++i)
    {
      Eigen::Vector3d p;
      result->GetPoint(pts[i], p.data());
      mid += p / static_cast<double>(npts);
    }
    for (size_t k = 0; k < centers.size(); ++k)
    {
      if ((mid - centers[k]).norm() < radii[k])
      {
        result->DeleteCell(c);
        break;
      }
    }
  }
  result->RemoveDeletedCells();
  return fc::PrepareSurface(result, what);
}

// `surface` with the wall triangles removed whose centers lie within
// `holeRadius` of each of `count` wall points (chosen by seed, away from the
// phantom's ends, from each other and from narrowings): holes in the side of the wall, as an
// export or a hand edit leaves them. Cell data (ModelFaceID) is kept.
inline vtkSmartPointer<vtkPolyData> WithWallHoles(vtkPolyData* surface, const fc::Phantom& phantom, int count,
  double holeRadius, unsigned int seed)
{
  std::mt19937 random(seed);
  const vtkIdType n = surface->GetNumberOfPoints();
  std::uniform_int_distribution<vtkIdType> pick(0, n - 1);
  std::vector<Eigen::Vector3d> centers;
  for (int attempt = 0; static_cast<int>(centers.size()) < count && attempt < 10000; ++attempt)
  {
    Eigen::Vector3d c;
    surface->GetPoint(pick(random), c.data());
    // Where the vessel has its full radius: a hole as wide as a stenosis's
    // throat opens the vessel across, it is no hole in the wall.
    bool clear = phantom.TrueRadiusAt(c) >= 0.9 * phantom.NominalRadius;
    for (const Eigen::Vector3d& end : phantom.Endpoints) clear = clear && (c - end).norm() > 3 * phantom.NominalRadius;
    for (const Eigen::Vector3d& other : centers) clear = clear && (c - other).norm() > 6 * holeRadius;
    if (clear) centers.push_back(c);
  }
  return WithTrianglesRemovedNear(surface, centers, std::vector<double>(centers.size(), holeRadius),
    "phantom with holes in the wall");
}

// Voxel access on an image of unsigned char labels.
struct VoxelGrid {
  vtkImageData* Image;
  int Dims[3];
  explicit VoxelGrid(vtkImageData* image) : Image(image) { image->GetDimensions(this->Dims); }
  bool Inside(int i, int j, int k) const
  {
    return i >= 0 && j >= 0 && k >= 0 && i < this->Dims[0] && j < this->Dims[1] && k < this->Dims[2];
  }
  unsigned char& At(int i, int j, int k)
  {
    auto* values = vtkUnsignedCharArray::SafeDownCast(this->Image->GetPointData()->GetScalars());
    return *values->GetPointer((static_cast<vtkIdType>(k) * this->Dims[1] + j) * this->Dims[0] + i);
  }
  unsigned char Get(int i, int j, int k) { return this->Inside(i, j, k) ? this->At(i, j, k) : 0; }
  // Lumen voxels within `reach` voxels (cube) of (i, j, k).
  int LumenNear(int i, int j, int k, int reach)
  {
    int count = 0;
    for (int dk = -reach; dk <= reach; ++dk)
      for (int dj = -reach; dj <= reach; ++dj)
        for (int di = -reach; di <= reach; ++di)
          count += this->Get(i + di, j + dj, k + dk) ? 1 : 0;
    return count;
  }
};

// The labels with `margin` more empty voxels on every side (room for specks
// and blobs beside the vessel).
inline vtkSmartPointer<vtkImageData> Padded(vtkImageData* labels, int margin)
{
  int dims[3];
  labels->GetDimensions(dims);
  double origin[3], spacing[3];
  labels->GetOrigin(origin);
  labels->GetSpacing(spacing);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0] + 2 * margin, dims[1] + 2 * margin, dims[2] + 2 * margin);
  image->SetSpacing(spacing);
  image->SetOrigin(origin[0] - margin * spacing[0], origin[1] - margin * spacing[1], origin[2] - margin * spacing[2]);
  vtkNew<vtkUnsignedCharArray> values;
  values->SetNumberOfValues(image->GetNumberOfPoints());
  values->FillValue(0);
  vtkDataArray* in = labels->GetPointData()->GetScalars();
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const vtkIdType from = (static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i;
        const vtkIdType to = (static_cast<vtkIdType>(k + margin) * (dims[1] + 2 * margin) + j + margin) * (dims[0] + 2 * margin) + i + margin;
        values->SetValue(to, in->GetComponent(from, 0) != 0 ? 1 : 0);
      }
  image->GetPointData()->SetScalars(values);
  return image;
}

// Isolated specks: single voxels and 2x2x2 blobs at least 3 voxels from the lumen.
inline int AddSpecks(vtkImageData* image, int count, unsigned int seed)
{
  VoxelGrid grid(image);
  std::mt19937 random(seed);
  int added = 0;
  for (int attempt = 0; added < count && attempt < 100000; ++attempt)
  {
    const int i = static_cast<int>(random() % grid.Dims[0]), j = static_cast<int>(random() % grid.Dims[1]),
              k = static_cast<int>(random() % grid.Dims[2]);
    if (grid.LumenNear(i, j, k, 4) > 0)
    {
      continue;
    }
    const int size = added % 2 ? 2 : 1;
    for (int dk = 0; dk < size; ++dk)
      for (int dj = 0; dj < size; ++dj)
        for (int di = 0; di < size; ++di)
          if (grid.Inside(i + di, j + dj, k + dk))
            grid.At(i + di, j + dj, k + dk) = 1;
    ++added;
  }
  return added;
}

// Lumen voxels with a background face neighbour in direction (di, dj, dk).
inline std::vector<std::array<int, 3>> WallVoxels(VoxelGrid& grid)
{
  std::vector<std::array<int, 3>> wall;
  for (int k = 1; k + 1 < grid.Dims[2]; ++k)
    for (int j = 1; j + 1 < grid.Dims[1]; ++j)
      for (int i = 1; i + 1 < grid.Dims[0]; ++i)
        if (grid.Get(i, j, k) && (!grid.Get(i + 1, j, k) || !grid.Get(i - 1, j, k) || !grid.Get(i, j + 1, k) ||
                                   !grid.Get(i, j - 1, k) || !grid.Get(i, j, k + 1) || !grid.Get(i, j, k - 1)))
          wall.push_back({ i, j, k });
  return wall;
}

// Voxels (and short chains of them) that touch the lumen only across an edge
// or a corner: separate pieces in 6-connectivity, one with it in 26.
inline int AddDiagonalContacts(vtkImageData* image, int count, unsigned int seed)
{
  VoxelGrid grid(image);
  std::vector<std::array<int, 3>> wall = WallVoxels(grid);
  std::mt19937 random(seed);
  std::shuffle(wall.begin(), wall.end(), random);
  int added = 0;
  const int diagonals[][3] = { { 1, 1, 0 }, { 1, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 }, { -1, 1, 0 }, { 1, -1, 1 }, { -1, -1, 1 },
    { -1, 0, -1 }, { 0, -1, -1 }, { -1, -1, -1 }, { 1, 0, -1 }, { 0, 1, -1 }, { -1, 1, -1 }, { 1, -1, 0 } };
  for (const auto& v : wall)
  {
    if (added >= count)
    {
      break;
    }
    for (const auto& d : diagonals)
    {
      // A chain of one to three voxels running diagonally away from the wall.
      const int length = 1 + added % 3;
      bool free = true;
      for (int s = 1; s <= length && free; ++s)
      {
        const int i = v[0] + s * d[0], j = v[1] + s * d[1], k = v[2] + s * d[2];
        free = grid.Inside(i, j, k) && !grid.Get(i, j, k) && !grid.Get(i + 1, j, k) && !grid.Get(i - 1, j, k) &&
          !grid.Get(i, j + 1, k) && !grid.Get(i, j - 1, k) && !grid.Get(i, j, k + 1) && !grid.Get(i, j, k - 1);
      }
      if (!free)
      {
        continue;
      }
      for (int s = 1; s <= length; ++s)
      {
        grid.At(v[0] + s * d[0], v[1] + s * d[1], v[2] + s * d[2]) = 1;
      }
      ++added;
      break;
    }
  }
  return added;
}

// Blobs (3x3x3 cubes) hanging on the wall by a one-voxel-thick bridge of four voxels.
inline int AddBridgedBlobs(vtkImageData* image, int count, unsigned int seed)
{
  VoxelGrid grid(image);
  std::vector<std::array<int, 3>> wall = WallVoxels(grid);
  std::mt19937 random(seed);
  std::shuffle(wall.begin(), wall.end(), random);
  const int directions[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  int added = 0;
  for (const auto& v : wall)
  {
    if (added >= count)
    {
      break;
    }
    for (const auto& d : directions)
    {
      const int bridge = 4;
      const int ci = v[0] + (bridge + 2) * d[0], cj = v[1] + (bridge + 2) * d[1], ck = v[2] + (bridge + 2) * d[2];
      if (!grid.Inside(ci - 2, cj - 2, ck - 2) || !grid.Inside(ci + 2, cj + 2, ck + 2) || grid.LumenNear(ci, cj, ck, 3) > 0)
      {
        continue;
      }
      bool clear = true;
      for (int s = 1; s <= bridge && clear; ++s)
      {
        clear = grid.LumenNear(v[0] + s * d[0], v[1] + s * d[1], v[2] + s * d[2], 1) <= (s == 1 ? 9 : 0);
      }
      if (!clear)
      {
        continue;
      }
      for (int s = 1; s <= bridge; ++s)
      {
        grid.At(v[0] + s * d[0], v[1] + s * d[1], v[2] + s * d[2]) = 1;
      }
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di)
            grid.At(ci + di, cj + dj, ck + dk) = 1;
      ++added;
      break;
    }
  }
  return added;
}

// Empty voxels deep inside the lumen (at least 2 voxels from the wall).
inline int AddHoles(vtkImageData* image, int count, unsigned int seed)
{
  VoxelGrid grid(image);
  std::mt19937 random(seed);
  int added = 0;
  for (int attempt = 0; added < count && attempt < 1000000; ++attempt)
  {
    const int i = static_cast<int>(random() % grid.Dims[0]), j = static_cast<int>(random() % grid.Dims[1]),
              k = static_cast<int>(random() % grid.Dims[2]);
    if (grid.LumenNear(i, j, k, 2) == 125)
    {
      grid.At(i, j, k) = 0;
      ++added;
    }
  }
  return added;
}

// A contrast CT of the labelmap: 300 HU in the lumen, 0 outside, Gaussian
// noise of sigma HU, and salt-and-pepper specks (bright voxels outside, dark
// ones inside) at the given rate.
inline vtkSmartPointer<vtkImageData> GreyImage(vtkImageData* labels, double sigma, double speckRate, unsigned int seed)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(labels->GetDimensions());
  image->SetOrigin(labels->GetOrigin());
  image->SetSpacing(labels->GetSpacing());
  vtkNew<vtkShortArray> values;
  const vtkIdType count = labels->GetNumberOfPoints();
  values->SetNumberOfValues(count);
  vtkDataArray* in = labels->GetPointData()->GetScalars();
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0, sigma);
  std::uniform_real_distribution<double> unit(0, 1);
  for (vtkIdType v = 0; v < count; ++v)
  {
    const bool lumen = in->GetComponent(v, 0) != 0;
    double value = (lumen ? 300 : 0) + noise(random);
    if (unit(random) < speckRate)
    {
      value = lumen ? -50 : 350;
    }
    values->SetValue(v, static_cast<short>(std::lround(value)));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

} // namespace fctest
