#pragma once
// Accuracy figures of a whole-pipeline centerline: against VMTK's reference
// polylines (real data) and against a phantom's analytic centerline.
#include "CenterlineResult.h"
#include "LumenCheck.h"
#include "Phantom.h"
#include "TetMesh.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fctest {

using Polyline = std::vector<Eigen::Vector3d>;

struct ReferenceCenterline {
  std::vector<Polyline> Lines;
  double MeanRadius = 0; // mean MaximumInscribedSphereRadius over all points
};

inline ReferenceCenterline ReadReferenceCenterline(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  ReferenceCenterline reference;
  vtkNew<vtkIdList> ids;
  data->GetLines()->InitTraversal();
  while (data->GetLines()->GetNextCell(ids))
  {
    Polyline line;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      double p[3];
      data->GetPoint(ids->GetId(i), p);
      line.emplace_back(p[0], p[1], p[2]);
    }
    reference.Lines.push_back(line);
  }
  vtkDataArray* radius = data->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  if (radius && radius->GetNumberOfTuples() > 0)
  {
    double sum = 0;
    for (vtkIdType i = 0; i < radius->GetNumberOfTuples(); ++i) sum += radius->GetTuple1(i);
    reference.MeanRadius = sum / radius->GetNumberOfTuples();
  }
  return reference;
}

// Nearest point of a polyline: distance, and whether the foot falls past
// either end (clamped to an end point).
struct Projection {
  double Distance = std::numeric_limits<double>::infinity();
  bool AtEnd = true;
};

inline Projection Project(const Eigen::Vector3d& p, const Polyline& line)
{
  Projection best;
  if (line.size() == 1)
  {
    best.Distance = (p - line[0]).norm();
    return best;
  }
  for (size_t i = 0; i + 1 < line.size(); ++i)
  {
    const Eigen::Vector3d ab = line[i + 1] - line[i];
    const double t = std::clamp((p - line[i]).dot(ab) / std::max(ab.squaredNorm(), 1e-24), 0.0, 1.0);
    const double d = (line[i] + t * ab - p).norm();
    if (d < best.Distance)
    {
      best.Distance = d;
      best.AtEnd = (i == 0 && t <= 0) || (i + 2 == line.size() && t >= 1);
    }
  }
  return best;
}

inline std::vector<double> ArcLengths(const Polyline& line)
{
  std::vector<double> s(line.size(), 0);
  for (size_t i = 1; i < line.size(); ++i) s[i] = s[i - 1] + (line[i] - line[i - 1]).norm();
  return s;
}

struct PathComparison {
  double MeanDistance = 0;   // over reference points farther than endMargin from both ends
  double MaxDistance = 0;    // same points
  double Coverage = 0;       // share of reference length whose points project inside the path
  double ReferenceLength = 0;
  double PathLength = 0;
};

// Reference line against our path: distances from each reference point to
// the path, away from the ends (the two codes end differently at the caps).
inline PathComparison ComparePath(const Polyline& reference, const Polyline& path, double endMargin)
{
  PathComparison c;
  const std::vector<double> s = ArcLengths(reference);
  c.ReferenceLength = s.back();
  c.PathLength = ArcLengths(path).back();
  std::vector<Projection> projections;
  int counted = 0;
  for (size_t i = 0; i < reference.size(); ++i)
  {
    projections.push_back(Project(reference[i], path));
    if (s[i] > endMargin && s[i] < s.back() - endMargin)
    {
      c.MeanDistance += projections.back().Distance;
      c.MaxDistance = std::max(c.MaxDistance, projections.back().Distance);
      ++counted;
    }
  }
  c.MeanDistance /= std::max(1, counted);
  double covered = 0;
  for (size_t i = 1; i < reference.size(); ++i)
  {
    if (!projections[i].AtEnd && !projections[i - 1].AtEnd) covered += s[i] - s[i - 1];
  }
  c.Coverage = covered / std::max(c.ReferenceLength, 1e-12);
  return c;
}

// The path (inlet to an outlet) whose two ends are nearest the reference
// line's two ends (either orientation).
inline Polyline NearestPath(const fc::CenterlineResult& result, const Polyline& reference)
{
  Polyline best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const fc::Boundary& b : result.Boundaries)
  {
    if (b.Id < fc::FirstOutletId) continue;
    Polyline path = result.PathPoints(b.Id);
    if (path.empty()) continue;
    const double d = std::min((path.front() - reference.front()).norm() + (path.back() - reference.back()).norm(),
      (path.front() - reference.back()).norm() + (path.back() - reference.front()).norm());
    if (d < bestDistance)
    {
      bestDistance = d;
      best = path;
    }
  }
  return best;
}

// Branch nodes: points where a branch has two or more children.
inline int CountSplits(const fc::CenterlineResult& result)
{
  int splits = 0;
  for (const fc::CenterlineBranch& b : result.Branches)
  {
    if (!b.ChildIds.empty()) ++splits;
  }
  return splits;
}

inline int CountPaths(const fc::CenterlineResult& result)
{
  int paths = 0;
  for (const fc::Boundary& b : result.Boundaries)
  {
    if (b.Id >= fc::FirstOutletId && !result.PathToOutlet(b.Id).empty()) ++paths;
  }
  return paths;
}

struct PhantomError {
  double Mean = 0, Max = 0;
  int Points = 0;
};

// Distance of the spline points to the analytic centerline, skipping points
// within `junctionMargin` of any of `junctions` (branch points of the truth)
// and within `endMargin` of the inlet and outlet cap centers.
inline PhantomError MeasurePhantomError(const fc::CenterlineResult& result, const fc::Phantom& phantom,
  const std::vector<Eigen::Vector3d>& junctions, double junctionMargin, double endMargin = 0)
{
  PhantomError e;
  for (const fc::CenterlineBranch& branch : result.Branches)
  {
    for (const Eigen::Vector3d& p : branch.Points)
    {
      bool skip = false;
      for (const Eigen::Vector3d& j : junctions) skip = skip || (p - j).norm() < junctionMargin;
      for (const Eigen::Vector3d& q : phantom.Endpoints) skip = skip || (p - q).norm() < endMargin;
      if (skip) continue;
      const double d = phantom.DistanceToTrueCenterline(p);
      e.Mean += d;
      e.Max = std::max(e.Max, d);
      ++e.Points;
    }
  }
  e.Mean /= std::max(1, e.Points);
  return e;
}

} // namespace fctest

#include "FlowCenterlinePipeline.h"

namespace fctest {

// The whole pipeline on a phantom's closed surface with its cap centers as
// endpoints; a coarse lumen mesh keeps tests fast (the assertion stays the
// issue's). The phantom surfaces are clean: no self-intersection check.
inline fc::PipelineResult RunPhantom(const fc::Phantom& phantom, double cellsAcrossDiameter,
  const fc::CenterlineParameters& centerline = fc::CenterlineParameters())
{
  fc::PipelineParameters parameters;
  parameters.Endpoints = phantom.Endpoints;
  parameters.Mesh.CellsAcrossDiameter = cellsAcrossDiameter;
  parameters.Mesh.MinimumCellsAcrossDiameter = 2; // keep the phantom surface as it is (TetGen -Y): fast
  parameters.Mesh.CheckSelfIntersections = false;
  parameters.Centerline = centerline;
  fc::FlowCenterlinePipeline pipeline;
  return pipeline.Run(phantom.ClosedSurface, parameters);
}

// The branching acceptance of issue 3: as many paths as outlets, one branch
// node per split, every point inside the lumen, and the error away from the
// junctions below maxMeanError (fraction of the nominal radius). Prints the
// figures; returns false with a message on failure.
inline bool CheckBranchingResult(const char* name, const fc::PipelineResult& run, const fc::Phantom& phantom,
  int expectedSplits, const std::vector<Eigen::Vector3d>& junctions, double junctionMargin, double maxMeanError)
{
  const fc::CenterlineResult& result = run.Centerline;
  const int outlets = static_cast<int>(phantom.Endpoints.size()) - 1;
  const PhantomError e = MeasurePhantomError(result, phantom, junctions, junctionMargin);
  const size_t outside = fc::FindPointsOutsideLumen(result, run.Mesh).size();
  const double r = phantom.NominalRadius;
  for (const auto& [stage, seconds] : run.StageSeconds) std::printf("%s %.2f s; ", stage.c_str(), seconds);
  std::printf("\n%s: %d tets, %d paths / %d outlets, %d splits, %zu points outside; error away from junctions: "
              "mean %.3f %% R, max %.3f %% R (%d points)\n",
    name, run.Mesh.NumberOfTetrahedra(), CountPaths(result), outlets, CountSplits(result), outside, 100 * e.Mean / r,
    100 * e.Max / r, e.Points);
  bool ok = true;
  auto require = [&](bool condition, const char* what) {
    if (!condition)
    {
      std::fprintf(stderr, "%s: %s\n", name, what);
      ok = false;
    }
  };
  require(CountPaths(result) == outlets, "not one path per outlet");
  require(CountSplits(result) == expectedSplits, "wrong number of branch nodes");
  require(outside == 0, "centerline points outside the lumen");
  require(e.Points > 0 && e.Mean <= maxMeanError * r, "mean error above the bound");
  return ok;
}

} // namespace fctest
