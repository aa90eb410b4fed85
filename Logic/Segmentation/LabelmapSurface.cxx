#include "LabelmapSurface.h"
#include "SurfaceCheck.h"
#include "Errors.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDecimatePro.h>
#include <vtkDiscreteFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fc {

std::vector<int> LabelConnectedPieces(const BinaryLabelmap& labelmap, std::vector<size_t>& pieceSizes)
{
  int dims[3];
  labelmap.Mask->GetDimensions(dims);
  auto* mask = vtkUnsignedCharArray::SafeDownCast(labelmap.Mask->GetPointData()->GetScalars());
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  std::vector<int> piece(static_cast<size_t>(count), -1);
  pieceSizes.clear();
  std::vector<vtkIdType> stack;
  const vtkIdType strideY = dims[0], strideZ = static_cast<vtkIdType>(dims[0]) * dims[1];
  for (vtkIdType seed = 0; seed < count; ++seed)
  {
    if (!mask->GetValue(seed) || piece[seed] >= 0)
    {
      continue;
    }
    const int id = static_cast<int>(pieceSizes.size());
    size_t size = 0;
    stack.assign(1, seed);
    piece[seed] = id;
    while (!stack.empty())
    {
      const vtkIdType v = stack.back();
      stack.pop_back();
      ++size;
      const int i = static_cast<int>(v % strideY), j = static_cast<int>((v / strideY) % dims[1]), k = static_cast<int>(v / strideZ);
      const vtkIdType neighbors[6] = { i > 0 ? v - 1 : -1, i + 1 < dims[0] ? v + 1 : -1, j > 0 ? v - strideY : -1,
        j + 1 < dims[1] ? v + strideY : -1, k > 0 ? v - strideZ : -1, k + 1 < dims[2] ? v + strideZ : -1 };
      for (vtkIdType n : neighbors)
      {
        if (n >= 0 && mask->GetValue(n) && piece[n] < 0)
        {
          piece[n] = id;
          stack.push_back(n);
        }
      }
    }
    pieceSizes.push_back(size);
  }
  return piece;
}

namespace {

// The piece of the mask within 3 voxels of point (nearest voxel), or -1.
int PieceNear(const BinaryLabelmap& labelmap, const std::vector<int>& piece, const int dims[3], const Eigen::Vector3d& point)
{
  const Eigen::Vector3d index = labelmap.PhysicalToIndex(point);
  double best = 9.0 + 1e-9;
  int found = -1;
  const int reach = 3;
  for (int dk = -reach; dk <= reach; ++dk)
    for (int dj = -reach; dj <= reach; ++dj)
      for (int di = -reach; di <= reach; ++di)
      {
        const long long i = std::llround(index[0]) + di, j = std::llround(index[1]) + dj, k = std::llround(index[2]) + dk;
        if (i < 0 || j < 0 || k < 0 || i >= dims[0] || j >= dims[1] || k >= dims[2])
        {
          continue;
        }
        const size_t v = static_cast<size_t>((k * dims[1] + j) * dims[0] + i);
        const double d2 = (Eigen::Vector3d(double(i), double(j), double(k)) - index).squaredNorm();
        if (piece[v] >= 0 && d2 < best)
        {
          best = d2;
          found = piece[v];
        }
      }
  return found;
}

// A grid with a one-voxel empty border: values[v] for v = (k * ny + j) * nx + i.
struct PaddedGrid {
  int Dims[3];
  std::vector<unsigned char> Values;
  vtkIdType Index(int i, int j, int k) const { return (static_cast<vtkIdType>(k) * this->Dims[1] + j) * this->Dims[0] + i; }
};

// Labels the 6-connected pieces of the voxels where inside(v) holds (or, with
// full, the 26-connected ones); -1 elsewhere. Sizes in sizes.
template <typename Inside>
std::vector<int> FloodPieces(const PaddedGrid& grid, Inside inside, bool full, std::vector<size_t>& sizes)
{
  const vtkIdType count = static_cast<vtkIdType>(grid.Values.size());
  std::vector<int> piece(grid.Values.size(), -1);
  sizes.clear();
  struct Step {
    int Di, Dj, Dk;
    vtkIdType Offset;
  };
  std::vector<Step> steps;
  const vtkIdType sy = grid.Dims[0], sz = static_cast<vtkIdType>(grid.Dims[0]) * grid.Dims[1];
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
      {
        const int order = std::abs(di) + std::abs(dj) + std::abs(dk);
        if (order > 0 && (full || order == 1))
        {
          steps.push_back({ di, dj, dk, di + dj * sy + dk * sz });
        }
      }
  std::vector<vtkIdType> stack;
  for (vtkIdType seed = 0; seed < count; ++seed)
  {
    if (!inside(seed) || piece[seed] >= 0)
    {
      continue;
    }
    const int id = static_cast<int>(sizes.size());
    size_t size = 0;
    stack.assign(1, seed);
    piece[seed] = id;
    while (!stack.empty())
    {
      const vtkIdType v = stack.back();
      stack.pop_back();
      ++size;
      const int i = static_cast<int>(v % sy), j = static_cast<int>((v / sy) % grid.Dims[1]), k = static_cast<int>(v / sz);
      for (const Step& step : steps)
      {
        const int ni = i + step.Di, nj = j + step.Dj, nk = k + step.Dk;
        if (ni < 0 || nj < 0 || nk < 0 || ni >= grid.Dims[0] || nj >= grid.Dims[1] || nk >= grid.Dims[2])
        {
          continue;
        }
        const vtkIdType n = v + step.Offset;
        if (inside(n) && piece[n] < 0)
        {
          piece[n] = id;
          stack.push_back(n);
        }
      }
    }
    sizes.push_back(size);
  }
  return piece;
}

std::string Voxels(size_t count)
{
  return FormatCount(static_cast<long long>(count)) + (count == 1 ? " voxel" : " voxels");
}

// Background voxels enclosed by the lumen (dark noise inside a thresholded
// vessel) would each give the surface an inner piece: they become lumen.
void FillEnclosedHoles(PaddedGrid& grid, LabelmapSurface& result)
{
  std::vector<size_t> sizes;
  // 6-connected background: a pit touching the outside only at an edge or a
  // corner is filled too; flying edges would close it into a speck of its own.
  const std::vector<int> background = FloodPieces(grid, [&](vtkIdType v) { return grid.Values[v] == 0; }, false, sizes);
  const int outside = background[0]; // the border
  size_t filled = 0;
  for (size_t v = 0; v < grid.Values.size(); ++v)
  {
    if (background[v] >= 0 && background[v] != outside)
    {
      grid.Values[v] = 1;
      ++filled;
    }
  }
  if (filled > 0)
  {
    result.Notes.push_back("filled " + std::to_string(sizes.size() - 1) + " hole(s) enclosed in the lumen (" + Voxels(filled) + ")");
    result.KeptVoxels += filled;
  }
}

// Blobs that hang on the lumen by a bridge one or two voxels thick (noise
// beside a thresholded vessel touching it through a voxel or two) are
// dropped: a thread like that gives a mesh nothing can flow through. A blob is
// a piece of the mask eroded by one voxel other than the main one, reached
// only through voxels more than two voxels from the main one, and meeting the
// rest of the lumen in at most four voxel faces (a bridge at least three
// voxels long); kept when it is large (at
// least 5 % of the lumen: the vessel beyond a tight stenosis) or holds an
// endpoint.
void DropBridgedBlobs(PaddedGrid& grid, const std::vector<vtkIdType>& endpointVoxels, LabelmapSurface& result)
{
  const vtkIdType sy = grid.Dims[0], sz = static_cast<vtkIdType>(grid.Dims[0]) * grid.Dims[1];
  const vtkIdType faceOffsets[6] = { -1, 1, -sy, sy, -sz, sz };
  auto inside = [&](vtkIdType v) { return grid.Values[v] != 0; };
  // The border is empty, so every inside voxel has six neighbours on the grid.
  auto core = [&](vtkIdType v) {
    if (!inside(v))
    {
      return false;
    }
    for (vtkIdType o : faceOffsets)
    {
      if (!inside(v + o))
      {
        return false;
      }
    }
    return true;
  };
  std::vector<size_t> coreSizes;
  const std::vector<int> corePiece = FloodPieces(grid, core, false, coreSizes);
  if (coreSizes.size() < 2)
  {
    return;
  }
  // The main core: the largest.
  const int main = static_cast<int>(std::max_element(coreSizes.begin(), coreSizes.end()) - coreSizes.begin());
  // Lumen voxels within two face steps of the main core: every wall voxel of
  // the vessel, its staircase included, is; a blob beyond a bridge is not.
  std::vector<unsigned char> nearMain(grid.Values.size(), 0);
  for (size_t v = 0; v < grid.Values.size(); ++v)
  {
    nearMain[v] = corePiece[v] == main ? 1 : 0;
  }
  for (unsigned char step = 2; step <= 3; ++step)
  {
    for (size_t v = 0; v < grid.Values.size(); ++v)
    {
      if (nearMain[v] && nearMain[v] < step)
      {
        for (vtkIdType o : faceOffsets)
        {
          const vtkIdType n = static_cast<vtkIdType>(v) + o;
          if (inside(n) && !nearMain[n])
          {
            nearMain[n] = step;
          }
        }
      }
    }
  }
  std::vector<size_t> restSizes;
  const std::vector<int> rest = FloodPieces(grid, [&](vtkIdType v) { return inside(v) && !nearMain[v]; }, false, restSizes);
  std::vector<char> drop(restSizes.size(), 0);
  std::vector<size_t> contact(restSizes.size(), 0);
  for (size_t v = 0; v < grid.Values.size(); ++v)
  {
    if (rest[v] < 0)
    {
      continue;
    }
    if (corePiece[v] >= 0 && corePiece[v] != main)
    {
      drop[rest[v]] = 1; // holds a core of its own: a blob, not a bump of the wall
    }
    for (vtkIdType o : faceOffsets)
    {
      const vtkIdType n = static_cast<vtkIdType>(v) + o;
      contact[rest[v]] += inside(n) && nearMain[n] ? 1 : 0;
    }
  }
  for (size_t r = 0; r < restSizes.size(); ++r)
  {
    // A bridge meets the lumen in one to four voxel faces; a thin stretch of
    // vessel (3 voxels across, its core broken) in more.
    drop[r] = drop[r] && contact[r] <= 4;
  }
  for (vtkIdType v : endpointVoxels)
  {
    if (v >= 0 && rest[v] >= 0)
    {
      drop[rest[v]] = 0;
    }
  }
  size_t lumen = 0;
  for (unsigned char value : grid.Values)
  {
    lumen += value ? 1 : 0;
  }
  size_t dropped = 0, blobs = 0;
  for (size_t r = 0; r < restSizes.size(); ++r)
  {
    if (drop[r] && restSizes[r] < 0.05 * lumen)
    {
      ++blobs;
      dropped += restSizes[r];
    }
    else
    {
      drop[r] = 0;
    }
  }
  if (blobs == 0)
  {
    return;
  }
  for (size_t v = 0; v < grid.Values.size(); ++v)
  {
    if (rest[v] >= 0 && drop[rest[v]])
    {
      grid.Values[v] = 0;
    }
  }
  result.KeptVoxels -= dropped;
  result.Notes.push_back("dropped " + std::to_string(blobs) + " blob(s) joined to the lumen only by a bridge one or two voxels thick (" +
    Voxels(dropped) + ")");
}

} // namespace

LabelmapSurface ExtractLabelmapSurface(const BinaryLabelmap& labelmap, const LabelmapSurfaceParameters& parameters,
  const std::optional<Eigen::Vector3d>& keepNear, const Progress& progress)
{
  std::vector<Eigen::Vector3d> points;
  if (keepNear)
  {
    points.push_back(*keepNear);
  }
  return ExtractLabelmapSurface(labelmap, parameters, points, progress);
}

LabelmapSurface ExtractLabelmapSurface(const BinaryLabelmap& labelmap, const LabelmapSurfaceParameters& parameters,
  const std::vector<Eigen::Vector3d>& keepNear, const Progress& progress)
{
  LabelmapSurface result;
  if (!labelmap.Mask || !vtkUnsignedCharArray::SafeDownCast(labelmap.Mask->GetPointData()->GetScalars()))
  {
    throw InputError("labelmap: no mask");
  }
  progress.Report("Labelmap surface", 0.0, "connected pieces");
  int dims[3];
  labelmap.Mask->GetDimensions(dims);
  std::vector<size_t> sizes;
  const std::vector<int> piece = LabelConnectedPieces(labelmap, sizes);
  if (sizes.empty())
  {
    throw InputError("labelmap: the lumen is empty (no voxel selected)");
  }
  size_t total = 0;
  for (size_t s : sizes)
  {
    total += s;
  }
  int keep = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  if (!keepNear.empty())
  {
    // The piece most endpoints are in; the inlet (the first) must be in one
    // and breaks ties.
    std::vector<int> votes(sizes.size(), 0);
    int inletPiece = -1;
    for (size_t k = 0; k < keepNear.size(); ++k)
    {
      const int found = PieceNear(labelmap, piece, dims, keepNear[k]);
      if (k == 0 && found < 0)
      {
        const double p[3] = { keepNear[0][0], keepNear[0][1], keepNear[0][2] };
        throw InputError("labelmap: the inlet " + FormatPoint(p) + " is not inside or within 3 voxels of the lumen");
      }
      if (k == 0)
      {
        inletPiece = found;
      }
      if (found >= 0)
      {
        ++votes[found];
      }
    }
    keep = inletPiece;
    for (size_t k = 0; k < votes.size(); ++k)
    {
      keep = votes[k] > votes[keep] ? static_cast<int>(k) : keep;
    }
    if (sizes.size() > 1)
    {
      result.Notes.push_back(std::string("kept the piece of the lumen that holds the ") + (keepNear.size() > 1 ? "endpoints" : "inlet") +
        " (" + std::to_string(sizes[keep]) + " voxels; " + std::to_string(sizes.size() - 1) + " other piece(s) of " +
        std::to_string(total - sizes[keep]) + " voxels dropped)");
    }
  }
  else if (sizes.size() > 1)
  {
    result.Notes.push_back("the lumen has " + std::to_string(sizes.size()) + " separate pieces; kept the largest (" +
      std::to_string(sizes[keep]) + " of " + std::to_string(total) + " voxels)");
  }
  result.KeptVoxels = sizes[keep];
  progress.Check();

  // The kept piece's bounding box with a one-voxel empty border, so the
  // surface closes where the lumen touches the image bounds.
  int low[3] = { dims[0], dims[1], dims[2] }, high[3] = { -1, -1, -1 };
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        if (piece[(static_cast<size_t>(k) * dims[1] + j) * dims[0] + i] == keep)
        {
          const int ijk[3] = { i, j, k };
          for (int d = 0; d < 3; ++d)
          {
            low[d] = std::min(low[d], ijk[d]);
            high[d] = std::max(high[d], ijk[d]);
          }
        }
      }
  PaddedGrid grid;
  for (int d = 0; d < 3; ++d)
  {
    grid.Dims[d] = high[d] - low[d] + 3;
  }
  grid.Values.assign(static_cast<size_t>(grid.Dims[0]) * grid.Dims[1] * grid.Dims[2], 0);
  for (int k = low[2]; k <= high[2]; ++k)
    for (int j = low[1]; j <= high[1]; ++j)
      for (int i = low[0]; i <= high[0]; ++i)
      {
        if (piece[(static_cast<size_t>(k) * dims[1] + j) * dims[0] + i] == keep)
        {
          grid.Values[grid.Index(i - low[0] + 1, j - low[1] + 1, k - low[2] + 1)] = 1;
        }
      }
  std::vector<vtkIdType> endpointVoxels;
  for (const Eigen::Vector3d& point : keepNear)
  {
    const Eigen::Vector3d index = labelmap.PhysicalToIndex(point);
    const long long i = std::llround(index[0]) - low[0] + 1, j = std::llround(index[1]) - low[1] + 1, k = std::llround(index[2]) - low[2] + 1;
    const bool on = i > 0 && j > 0 && k > 0 && i + 1 < grid.Dims[0] && j + 1 < grid.Dims[1] && k + 1 < grid.Dims[2];
    endpointVoxels.push_back(on ? grid.Index(int(i), int(j), int(k)) : -1);
  }
  FillEnclosedHoles(grid, result);
  DropBridgedBlobs(grid, endpointVoxels, result);
  progress.Check();

  vtkNew<vtkImageData> padded;
  padded->SetDimensions(grid.Dims);
  padded->SetOrigin(low[0] - 1, low[1] - 1, low[2] - 1);
  vtkNew<vtkUnsignedCharArray> values;
  values->SetNumberOfValues(static_cast<vtkIdType>(grid.Values.size()));
  std::copy(grid.Values.begin(), grid.Values.end(), values->GetPointer(0));
  padded->GetPointData()->SetScalars(values);

  progress.Report("Labelmap surface", 0.3, "flying edges");
  vtkNew<vtkDiscreteFlyingEdges3D> edges;
  edges->SetInputData(padded);
  edges->SetValue(0, 1);
  edges->ComputeNormalsOff();
  edges->ComputeGradientsOff();
  edges->ComputeScalarsOff();
  edges->Update();
  vtkSmartPointer<vtkPolyData> surface = edges->GetOutput();
  if (surface->GetNumberOfPolys() == 0)
  {
    throw InputError("labelmap: no surface could be extracted from the lumen");
  }
  progress.Check();

  // Smoothing in index space, then every vertex pulled back to within
  // MaximumDisplacement voxels of its flying-edges position,
  // which lies on the labelmap boundary.
  vtkSmartPointer<vtkPoints> original = vtkSmartPointer<vtkPoints>::New();
  original->DeepCopy(surface->GetPoints());
  if (parameters.SmoothingIterations > 0)
  {
    progress.Report("Labelmap surface", 0.5, "smoothing");
    vtkNew<vtkWindowedSincPolyDataFilter> smoother;
    smoother->SetInputData(surface);
    smoother->SetNumberOfIterations(parameters.SmoothingIterations);
    smoother->SetPassBand(parameters.SmoothingPassBand);
    smoother->BoundarySmoothingOff();
    smoother->FeatureEdgeSmoothingOff();
    smoother->NonManifoldSmoothingOn();
    smoother->NormalizeCoordinatesOn();
    smoother->Update();
    surface = vtkSmartPointer<vtkPolyData>::New();
    surface->DeepCopy(smoother->GetOutput());
    vtkPoints* points = surface->GetPoints();
    const double limit = parameters.MaximumDisplacement;
    for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
    {
      double a[3], b[3];
      original->GetPoint(p, a);
      points->GetPoint(p, b);
      const double move = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
      const double scale = move > limit ? limit / move : 1.0;
      if (scale < 1)
      {
        for (int c = 0; c < 3; ++c)
        {
          b[c] = a[c] + scale * (b[c] - a[c]);
        }
        points->SetPoint(p, b);
      }
    }
  }
  progress.Check();

  const vtkIdType triangles = surface->GetNumberOfPolys();
  if (parameters.TargetTriangles > 0 && triangles > parameters.TargetTriangles)
  {
    progress.Report("Labelmap surface", 0.7, "decimation");
    // DecimatePro removes vertices and never moves the ones it keeps, so
    // the half-voxel bound holds at every vertex. Its collapses can still,
    // rarely, leave an edge shared by four triangles where two vessels run
    // close (a generated tree labelmap: the same edge at 100 to 80 % of the
    // reduction, none at 70 %): then a smaller reduction, in the end none.
    const double reduction = 1.0 - static_cast<double>(parameters.TargetTriangles) / triangles;
    bool decimated = false;
    for (double factor : { 1.0, 0.9, 0.8, 0.7, 0.5 })
    {
      vtkNew<vtkDecimatePro> decimate;
      decimate->SetInputData(surface);
      decimate->SetTargetReduction(factor * reduction);
      decimate->PreserveTopologyOn();
      decimate->SplittingOff();
      decimate->BoundaryVertexDeletionOff();
      decimate->SetErrorIsAbsolute(1);
      decimate->SetAbsoluteError(parameters.DecimationError);
      decimate->SetFeatureAngle(60);
      decimate->Update();
      const SurfaceDefects defects = AnalyseSurface(decimate->GetOutput());
      if (defects.IsClosedManifoldSingleComponent() && defects.NumberOfInconsistentEdges == 0)
      {
        surface = vtkSmartPointer<vtkPolyData>::New();
        surface->DeepCopy(decimate->GetOutput());
        decimated = true;
        break;
      }
      progress.Check();
    }
    if (!decimated)
    {
      result.Notes.push_back("the lumen surface was kept at full resolution (" + FormatCount(triangles) +
        " triangles): decimating it broke its topology");
    }
  }
  progress.Check();

  // Index space to physical space.
  vtkPoints* points = surface->GetPoints();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    const Eigen::Vector3d physical = labelmap.IndexToPhysical(Eigen::Vector3d(x[0], x[1], x[2]));
    points->SetPoint(p, physical.data());
  }
  surface->GetPointData()->Initialize();
  surface->GetCellData()->Initialize();
  result.Surface = surface;
  progress.Report("Labelmap surface", 1.0);
  return result;
}

} // namespace fc
