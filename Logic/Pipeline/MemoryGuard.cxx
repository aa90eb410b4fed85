#include "MemoryGuard.h"
#include "Errors.h"
#include "SizeField.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>
#include <vtksys/SystemInformation.hxx>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace fc {

namespace {
// TetGen's quality mesh with LumenMesher's size field holds about 3.3 times
// as many tetrahedra as regular ones of the local edge length would fill:
// measured 0.29-0.33 x on the straight tube (10 and 16 cells across), the Y
// bifurcation, the stenosis and the aorta (48k estimated uncalibrated, 163k at 10 cells across
// meshed). Coarse runs that keep the input surface (-Y) get up to twice the
// estimate, but those are small.
const double RegularTetrahedronVolume = 1.0 / (6.0 * std::sqrt(2.0));
constexpr double CountCalibration = 3.3;

std::atomic<double> ProcessLimit{ 0 };
} // namespace

MemoryEstimate MemoryGuard::Estimate(const CappedSurface& capped, const MeshParameters& mesh)
{
  MemoryEstimate estimate;
  vtkPolyData* surface = capped.Surface;
  if (!surface || surface->GetNumberOfCells() == 0)
  {
    return estimate;
  }
  vtkDataArray* tags = surface->GetCellData()->GetArray(BoundaryIdArrayName);
  const vtkIdType numberOfCells = surface->GetNumberOfCells();
  std::vector<int> boundaryIds(numberOfCells, WallId);
  for (vtkIdType c = 0; tags && c < numberOfCells; ++c)
  {
    boundaryIds[c] = static_cast<int>(tags->GetTuple1(c));
  }
  const WallSizes sizes = ComputeWallSizes(surface, boundaryIds, capped.Boundaries, mesh);
  const std::vector<double>& radius = sizes.LocalRadius;

  // Lumen volume by the divergence theorem; the density of tetrahedra
  // (1 / volume of one) weighted over the lumen, each wall triangle standing
  // for the wedge of lumen between it and the axis (area x radius / 2).
  double volume = 0, weight = 0, weightedDensity = 0;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    if (npts != 3)
    {
      continue;
    }
    Eigen::Vector3d p[3];
    for (int i = 0; i < 3; ++i)
    {
      surface->GetPoint(pts[i], p[i].data());
    }
    volume += p[0].dot(p[1].cross(p[2])) / 6.0;
    if (boundaryIds[c] != WallId)
    {
      continue;
    }
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    const double r = (radius[pts[0]] + radius[pts[1]] + radius[pts[2]]) / 3.0;
    // The interior grows from the wall size toward the axis size.
    double edge = 0;
    for (int i = 0; i < 3; ++i)
    {
      edge += 0.5 * (sizes.EdgeLength[pts[i]] + sizes.AxisEdgeLength[pts[i]]) / 3.0;
    }
    const double w = area * r;
    if (!(w > 0) || !(edge > 0))
    {
      continue;
    }
    weight += w;
    weightedDensity += w / (RegularTetrahedronVolume * edge * edge * edge);
  }
  estimate.LumenVolume = std::fabs(volume);
  const double density = weight > 0 ? weightedDensity / weight : 0;
  estimate.Tetrahedra = CountCalibration * estimate.LumenVolume * density;
  estimate.Bytes = BaseBytes + BytesPerTetrahedron * estimate.Tetrahedra;
  return estimate;
}

void MemoryGuard::CheckOrThrow(const CappedSurface& surface, const MeshParameters& mesh, double maxBytes)
{
  if (!(maxBytes > 0))
  {
    return;
  }
  const MemoryEstimate estimate = Estimate(surface, mesh);
  if (std::isfinite(estimate.Bytes) && estimate.Bytes <= maxBytes)
  {
    return;
  }
  char count[64];
  std::snprintf(count, sizeof(count), "%.3g", estimate.Tetrahedra);
  std::string advice;
  const double fitting = (maxBytes - BaseBytes) / (estimate.Bytes - BaseBytes);
  if (std::isfinite(estimate.Bytes) && fitting > 0)
  {
    // The count grows with the cube of the cells across the diameter.
    const double cells = std::floor(10 * mesh.CellsAcrossDiameter * std::cbrt(fitting)) / 10;
    char text[160];
    if (cells >= 1)
    {
      std::snprintf(text, sizeof(text), "lower --cells-across (now %g; %g or less fits)", mesh.CellsAcrossDiameter, cells);
    }
    else
    {
      std::snprintf(text, sizeof(text), "the vessel is too large for any mesh in this limit; check the surface's units");
    }
    advice = text;
  }
  else
  {
    advice = "check the surface for stray points and its units (millimetres)";
  }
  throw InputError("the lumen mesh would have about " + std::string(count) + " tetrahedra and need about " +
    FormatSize(estimate.Bytes) + " of memory, more than the limit of " + FormatSize(maxBytes) +
    " (--max-memory): " + advice + ", or raise --max-memory");
}

double MemoryGuard::DefaultLimitBytes()
{
  // kwsys asks the operating system (Linux, Windows, macOS alike).
  vtksys::SystemInformation system;
  system.RunMemoryCheck();
  const double mebibytes = static_cast<double>(system.GetTotalPhysicalMemory());
  return mebibytes > 0 ? 0.5 * mebibytes * 1024 * 1024 : 0;
}

void MemoryGuard::SetLimitBytes(double bytes)
{
  ProcessLimit = bytes;
}

double MemoryGuard::LimitBytes()
{
  const double limit = ProcessLimit.load();
  return limit > 0 ? limit : DefaultLimitBytes();
}

double MemoryGuard::ParseSize(const std::string& option, const std::string& text)
{
  const std::string problem = option + ": '" + text + "' is not a memory size (e.g. 8G, 512M, 2000000)";
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || !std::isfinite(value) || !(value > 0))
  {
    throw InputError(problem);
  }
  std::string unit(end);
  std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  double scale = 0;
  if (unit.empty() || unit == "B") scale = 1;
  else if (unit == "K" || unit == "KB" || unit == "KIB") scale = 1024.0;
  else if (unit == "M" || unit == "MB" || unit == "MIB") scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "GB" || unit == "GIB") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "TB" || unit == "TIB") scale = 1024.0 * 1024 * 1024 * 1024;
  else throw InputError(problem);
  return value * scale;
}

std::string MemoryGuard::FormatSize(double bytes)
{
  if (!std::isfinite(bytes))
  {
    return "an unbounded amount";
  }
  const char* units[] = { "bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB" };
  int unit = 0;
  while (bytes >= 1024 && unit < 6)
  {
    bytes /= 1024;
    ++unit;
  }
  char text[64];
  if (bytes >= 1e6)
  {
    std::snprintf(text, sizeof(text), "%.3g %s", bytes, units[unit]);
  }
  else
  {
    std::snprintf(text, sizeof(text), unit == 0 ? "%.0f %s" : "%.1f %s", bytes, units[unit]);
  }
  return text;
}

} // namespace fc
