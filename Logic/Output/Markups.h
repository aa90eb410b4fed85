#pragma once
// 3D Slicer Markups JSON (.mrk.json, schema markups-schema-v1.0.3): one curve
// per branch, the endpoints as a point list, and a point-list reader for the
// endpoints users place in Slicer. Files are written in LPS millimetres, the
// file coordinates the surfaces come in (Slicer writes models in LPS too).
#include "CenterlineResult.h"
#include "Json.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace fc {

// The schema URL Slicer writes in "@schema" (with the trailing '#').
extern const char* const MarkupsSchemaUrl;

struct MarkupsControlPoint {
  std::string Label;
  Eigen::Vector3d Position = Eigen::Vector3d::Zero(); // LPS, mm
  bool Selected = true;
  std::string Description;
};

// A Slicer "Curve" markup of one branch: control points every ~radius along
// it (always its first and last point), a "length" measurement (the branch
// polyline length) and a per-point "Radius" measurement (controlPointValues:
// the inscribed Radius, else the EquivalentRadius, at each control point).
JsonValue BuildBranchCurveMarkups(const CenterlineBranch& branch, const std::string& name);
// Indices of the branch points used as curve control points.
std::vector<size_t> CurveControlPointIndices(const CenterlineBranch& branch);

// A Slicer point list ("Fiducial") holding the given points.
JsonValue BuildPointListMarkups(const std::vector<MarkupsControlPoint>& points);
// The inlet (unselected: SlicerVMTK takes unselected points as sources) and
// the outlets (selected: targets) at the centers of their caps.
std::vector<MarkupsControlPoint> EndpointControlPoints(const CenterlineResult& result);

// Writers: JSON text to a temporary file, renamed into place on success.
void WriteJsonFile(const JsonValue& document, const std::string& path);
// curves/branch-<id>.mrk.json for every branch with at least one point; the
// folder is created when missing. Returns the paths written.
std::vector<std::string> WriteBranchCurveMarkups(const CenterlineResult& result, const std::string& curvesFolder);
void WriteEndpointMarkups(const CenterlineResult& result, const std::string& path);

// Control points of every point list ("Fiducial") markup in the document, in
// LPS millimetres: RAS files have x and y negated, "um" files are scaled to mm.
// Points without a defined position are skipped. Throws InputError naming
// sourceName on anything that is not a valid point list.
std::vector<MarkupsControlPoint> ParsePointListMarkups(const JsonValue& document, const std::string& sourceName);
// A .fcsv file (Slicer's older point-list format) is read as such.
std::vector<MarkupsControlPoint> ReadPointListMarkups(const std::string& path);

} // namespace fc
