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

LabelmapSurface ExtractLabelmapSurface(const BinaryLabelmap& labelmap, const LabelmapSurfaceParameters& parameters,
  const std::optional<Eigen::Vector3d>& keepNear, const Progress& progress)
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
  int keep = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  if (keepNear)
  {
    // The lumen voxel nearest the point, searched within 3 voxels.
    const Eigen::Vector3d index = labelmap.PhysicalToIndex(*keepNear);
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
    if (found < 0)
    {
      const double p[3] = { (*keepNear)[0], (*keepNear)[1], (*keepNear)[2] };
      throw InputError("labelmap: the inlet " + FormatPoint(p) + " is not inside or within 3 voxels of the lumen");
    }
    keep = found;
    if (sizes.size() > 1)
    {
      result.Notes.push_back("kept the piece of the lumen that holds the inlet (" + std::to_string(sizes[keep]) +
        " voxels; " + std::to_string(sizes.size() - 1) + " other piece(s) dropped)");
    }
  }
  else if (sizes.size() > 1)
  {
    size_t total = 0;
    for (size_t s : sizes)
    {
      total += s;
    }
    result.Notes.push_back("the lumen has " + std::to_string(sizes.size()) + " separate pieces; kept the largest (" +
      std::to_string(sizes[keep]) + " of " + std::to_string(total) + " voxels)");
  }
  result.KeptVoxels = sizes[keep];
  progress.Check();

  // The kept piece with a one-voxel empty border, so the surface closes where
  // the lumen touches the image bounds.
  vtkNew<vtkImageData> padded;
  padded->SetDimensions(dims[0] + 2, dims[1] + 2, dims[2] + 2);
  padded->SetOrigin(-1, -1, -1);
  vtkNew<vtkUnsignedCharArray> values;
  values->SetNumberOfValues(static_cast<vtkIdType>(dims[0] + 2) * (dims[1] + 2) * (dims[2] + 2));
  values->FillValue(0);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const size_t v = (static_cast<size_t>(k) * dims[1] + j) * dims[0] + i;
        if (piece[v] == keep)
        {
          values->SetValue((static_cast<vtkIdType>(k + 1) * (dims[1] + 2) + (j + 1)) * (dims[0] + 2) + (i + 1), 1);
        }
      }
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
