#include "BranchMeasurements.h"
#include "CurveGeometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace fc {

namespace {
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Pi = 3.14159265358979323846;

double Median(std::vector<double> values)
{
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !(std::isfinite(v) && v > 0); }),
    values.end());
  if (values.empty())
  {
    return NaN;
  }
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  return values[mid];
}

void MinMeanMax(const std::vector<double>& values, size_t numberOfPoints, double& minimum, double& mean, double& maximum)
{
  minimum = mean = maximum = NaN;
  if (values.empty() || values.size() != numberOfPoints)
  {
    return;
  }
  double sum = 0;
  size_t count = 0;
  for (double v : values)
  {
    if (!std::isfinite(v))
    {
      continue;
    }
    minimum = count == 0 ? v : std::min(minimum, v);
    maximum = count == 0 ? v : std::max(maximum, v);
    sum += v;
    ++count;
  }
  if (count > 0)
  {
    mean = sum / count;
  }
}

double AngleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  // atan2 of |a x b| and a.b is accurate for small and near-straight angles.
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / Pi;
}

// The parent's typical radius: its radius at the junction itself is not a
// lumen radius (the cross-section there spans both daughters).
double JunctionRadius(const CenterlineBranch& parent);
} // namespace

double BranchScaleRadius(const CenterlineBranch& branch)
{
  for (const std::vector<double>* values : { &branch.EquivalentRadius, &branch.Radius })
  {
    const double median = Median(*values);
    if (std::isfinite(median))
    {
      return median;
    }
  }
  return std::max(1e-3, 0.05 * branch.Length());
}

namespace {
double JunctionRadius(const CenterlineBranch& parent)
{
  return BranchScaleRadius(parent);
}
} // namespace

Eigen::Vector3d PointAtArcLength(const std::vector<Eigen::Vector3d>& points, double arcLength)
{
  if (points.empty())
  {
    return Eigen::Vector3d::Zero();
  }
  double walked = 0;
  for (size_t i = 1; i < points.size(); ++i)
  {
    const double segment = (points[i] - points[i - 1]).norm();
    if (walked + segment >= arcLength && segment > 0)
    {
      const double t = std::clamp((arcLength - walked) / segment, 0.0, 1.0);
      return points[i - 1] + t * (points[i] - points[i - 1]);
    }
    walked += segment;
  }
  return arcLength <= 0 ? points.front() : points.back();
}

BranchMeasurements MeasureBranch(const CenterlineResult& result, int branchId, const MeasurementOptions& options)
{
  const CenterlineBranch& branch = result.Branches.at(branchId);
  BranchMeasurements m;
  m.BranchId = branchId;
  m.ParentBranchId = branch.ParentId;
  for (const CenterlineBranch& other : result.Branches)
  {
    if (other.ParentId == branchId && &other != &branch)
    {
      m.ChildBranchIds.push_back(static_cast<int>(&other - result.Branches.data()));
    }
  }
  m.EndBoundaryId = branch.EndBoundaryId;
  for (const Boundary& boundary : result.Boundaries)
  {
    if (branch.EndBoundaryId >= 0 && boundary.Id == branch.EndBoundaryId)
    {
      m.EndBoundaryName = boundary.Name;
    }
  }
  const std::vector<Eigen::Vector3d>& points = branch.Points;
  m.NumberOfPoints = static_cast<int>(points.size());
  MinMeanMax(branch.Radius, points.size(), m.MinRadius, m.MeanRadius, m.MaxRadius);
  MinMeanMax(branch.EquivalentRadius, points.size(), m.MinEquivalentRadius, m.MeanEquivalentRadius,
    m.MaxEquivalentRadius);
  if (points.empty())
  {
    return m;
  }
  m.StartPoint = points.front();
  m.EndPoint = points.back();
  m.Length = branch.Length();
  m.ChordLength = (points.back() - points.front()).norm();
  if (m.Length > 0)
  {
    // A closed loop has no chord: its tortuosity is unbounded.
    m.Tortuosity = m.ChordLength > 1e-12 * m.Length ? m.Length / m.ChordLength - 1.0
                                                    : std::numeric_limits<double>::infinity();
    m.Tortuosity = std::max(0.0, m.Tortuosity);
  }

  m.FitWindowHalfWidth = options.WindowRadiusFactor * BranchScaleRadius(branch);
  const CurveGeometry geometry = ComputeCurveGeometry(points, m.FitWindowHalfWidth);
  m.Curvature = geometry.Curvature;
  m.Torsion = geometry.Torsion;

  // Arc-length weights (half of each adjacent segment), away from the ends.
  const std::vector<double>& s = geometry.ArcLength;
  const bool trimEnds = m.Length > 4 * m.FitWindowHalfWidth;
  double weightSum = 0, curvatureSum = 0, torsionSum = 0;
  for (size_t i = 0; i < points.size(); ++i)
  {
    if (trimEnds && (s[i] < m.FitWindowHalfWidth || s[i] > m.Length - m.FitWindowHalfWidth))
    {
      continue;
    }
    const double weight = 0.5 * ((i > 0 ? s[i] - s[i - 1] : 0.0) + (i + 1 < points.size() ? s[i + 1] - s[i] : 0.0));
    weightSum += weight;
    curvatureSum += weight * geometry.Curvature[i];
    torsionSum += weight * geometry.Torsion[i];
    m.MaxCurvature = std::max(m.MaxCurvature, geometry.Curvature[i]);
  }
  if (weightSum > 0)
  {
    m.MeanCurvature = curvatureSum / weightSum;
    m.MeanTorsion = torsionSum / weightSum;
  }
  return m;
}

std::vector<BifurcationMeasurements> MeasureBifurcations(const CenterlineResult& result,
  const MeasurementOptions& options)
{
  std::vector<BifurcationMeasurements> bifurcations;
  const int numberOfBranches = static_cast<int>(result.Branches.size());
  for (int parentId = 0; parentId < numberOfBranches; ++parentId)
  {
    const CenterlineBranch& parent = result.Branches[parentId];
    BifurcationMeasurements b;
    b.ParentBranchId = parentId;
    for (int id = 0; id < numberOfBranches; ++id)
    {
      if (id != parentId && result.Branches[id].ParentId == parentId && !result.Branches[id].Points.empty())
      {
        b.DaughterBranchIds.push_back(id);
      }
    }
    if (b.DaughterBranchIds.size() < 2 || parent.Points.size() < 2)
    {
      continue;
    }
    b.Point = parent.Points.back();
    b.DirectionDistance = options.BifurcationDirectionRadii * JunctionRadius(parent);
    const double parentLength = parent.Length();
    // Directions are chords from one to two direction distances away from the
    // junction: the centerline bends between the branches right at the
    // junction, where the cross-section spans both daughters.
    const double parentFar = std::max(0.0, parentLength - 2 * b.DirectionDistance);
    const double parentNear = std::max(parentFar, parentLength - b.DirectionDistance);
    Eigen::Vector3d parentDirection =
      PointAtArcLength(parent.Points, parentNear) - PointAtArcLength(parent.Points, parentFar);
    parentDirection = parentDirection.norm() > 0 ? parentDirection.normalized() : Eigen::Vector3d::Zero();

    std::vector<Eigen::Vector3d> daughterDirections;
    for (int id : b.DaughterBranchIds)
    {
      const std::vector<Eigen::Vector3d>& points = result.Branches[id].Points;
      const double length = result.Branches[id].Length();
      const double far = std::min(length, 2 * b.DirectionDistance);
      const double near = std::min(b.DirectionDistance, 0.5 * far);
      Eigen::Vector3d direction = PointAtArcLength(points, far) - PointAtArcLength(points, near);
      daughterDirections.push_back(direction.norm() > 0 ? direction.normalized() : Eigen::Vector3d::Zero());
      b.DaughterParentAngles.push_back(
        parentDirection.norm() > 0 && direction.norm() > 0 ? AngleDegrees(parentDirection, direction) : NaN);
    }
    for (size_t i = 0; i < daughterDirections.size(); ++i)
    {
      for (size_t j = i + 1; j < daughterDirections.size(); ++j)
      {
        b.DaughterPairs.emplace_back(b.DaughterBranchIds[i], b.DaughterBranchIds[j]);
        const bool defined = daughterDirections[i].norm() > 0 && daughterDirections[j].norm() > 0;
        b.DaughterPairAngles.push_back(defined ? AngleDegrees(daughterDirections[i], daughterDirections[j]) : NaN);
      }
    }
    bifurcations.push_back(std::move(b));
  }
  return bifurcations;
}

} // namespace fc
