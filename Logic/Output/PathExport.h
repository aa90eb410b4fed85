#pragma once
// Path planning export: the inlet-to-outlet route of one outlet, resampled at
// a fixed step with a rotation-minimising frame (Measurements/PathResampling),
// as JSON (schema Resources/Schema/path-v1.json), CSV, a VMTK-style polyline
// (.vtp) or a Slicer curve (.mrk.json).
#include "CenterlineResult.h"
#include "Json.h"
#include "PathResampling.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <string>
#include <vector>

namespace fc {

enum class PathFormat { Json, Csv, Markups, PolyData };

// "json", "csv", "mrk", "vtp" -> format; InputError naming the value otherwise.
PathFormat ParsePathFormat(const std::string& name);
// File ending of each format: ".json", ".csv", ".mrk.json", ".vtp".
const char* PathFormatExtension(PathFormat format);

// The outlet named by text: a boundary id ("2") or a boundary name
// ("outlet 1", case-insensitive). InputError listing the outlets otherwise.
int FindOutlet(const CenterlineResult& result, const std::string& text);

struct PlanningPath {
  int OutletId = -1;
  std::string OutletName;
  std::vector<int> BranchIds;
  double Step = 1.0;                  // mm
  std::vector<PathSample> Samples;
  std::vector<double> Torsion;        // 1/mm, per sample
  std::vector<Eigen::Vector3d> FrenetNormal;   // unit; the transported normal where the curve is straight
  std::vector<Eigen::Vector3d> FrenetBinormal; // tangent x Frenet normal
};

// Throws InputError when the outlet has no path or step is not positive.
PlanningPath BuildPlanningPath(const CenterlineResult& result, int outletId, double step);

// The JSON document of schema path-v1 (see the README, "Path planning export").
JsonValue BuildPathJson(const PlanningPath& path);
// Header row with units, one row per sample.
std::string FormatPathCsv(const PlanningPath& path);
// One polyline with VMTK's point arrays: MaximumInscribedSphereRadius,
// Abscissas, ParallelTransportNormals, FrenetTangent, FrenetNormal,
// FrenetBinormal, Curvature, Torsion; cell data OutletId, and Length (VMTK).
vtkSmartPointer<vtkPolyData> BuildPathPolyData(const PlanningPath& path);
// A Slicer curve through the path with its length and per-point radius.
JsonValue BuildPathMarkups(const PlanningPath& path);

// Writes the path in the given format (written whole or not at all).
void WritePlanningPath(const PlanningPath& path, PathFormat format, const std::string& fileName);

} // namespace fc
