#include "Markups.h"
#include "MarkupsFcsv.h"
#include "AtomicFile.h"
#include "BranchMeasurements.h"
#include "Errors.h"
#include "TextFile.h"

#include <cmath>
#include <cstdio>

namespace fc {

const char* const MarkupsSchemaUrl =
  "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/"
  "markups-schema-v1.0.3.json#";

namespace {
JsonValue Vector(const Eigen::Vector3d& v)
{
  return JsonValue::MakeArray({ v.x(), v.y(), v.z() });
}

JsonValue Color(double r, double g, double b)
{
  return JsonValue::MakeArray({ r, g, b });
}

// LPS file coordinates of Slicer's identity orientation (x and y axes negated).
JsonValue LpsIdentityOrientation()
{
  return JsonValue::MakeArray({ -1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0 });
}

JsonValue ControlPoint(int number, const std::string& label, const std::string& description,
  const Eigen::Vector3d& position, bool selected)
{
  JsonValue point = JsonValue::MakeObject();
  point.Set("id", std::to_string(number));
  point.Set("label", label);
  point.Set("description", description);
  point.Set("associatedNodeID", "");
  point.Set("position", Vector(position));
  point.Set("orientation", LpsIdentityOrientation());
  point.Set("selected", selected);
  point.Set("locked", false);
  point.Set("visibility", true);
  point.Set("positionStatus", "defined");
  return point;
}

// The display properties Slicer writes, with its defaults.
JsonValue Display(bool pointLabels, const JsonValue& color)
{
  JsonValue display = JsonValue::MakeObject();
  display.Set("visibility", true);
  display.Set("opacity", 1.0);
  display.Set("color", color);
  display.Set("selectedColor", Color(1.0, 0.5000076295109483, 0.5000076295109483));
  display.Set("activeColor", Color(0.4, 1.0, 0.0));
  display.Set("propertiesLabelVisibility", false);
  display.Set("pointLabelsVisibility", pointLabels);
  display.Set("pointLabelsDistanceScale", 7.5);
  display.Set("textScale", 3.0);
  display.Set("glyphType", "Sphere3D");
  display.Set("glyphScale", 1.0);
  display.Set("glyphSize", 5.0);
  display.Set("useGlyphScale", true);
  display.Set("sliceProjection", false);
  display.Set("sliceProjectionUseFiducialColor", true);
  display.Set("sliceProjectionOutlinedBehindSlicePlane", false);
  display.Set("sliceProjectionColor", Color(1.0, 1.0, 1.0));
  display.Set("sliceProjectionOpacity", 0.6);
  display.Set("lineThickness", 0.2);
  display.Set("lineColorFadingStart", 1.0);
  display.Set("lineColorFadingEnd", 10.0);
  display.Set("lineColorFadingSaturation", 1.0);
  display.Set("lineColorFadingHueOffset", 0.0);
  display.Set("handlesInteractive", false);
  display.Set("translationHandleVisibility", true);
  display.Set("rotationHandleVisibility", true);
  display.Set("scaleHandleVisibility", true);
  display.Set("interactionHandleScale", 3.0);
  display.Set("snapMode", "toVisibleSurface");
  return display;
}

JsonValue Markup(const char* type, const std::string& name, JsonValue controlPoints, JsonValue measurements,
  JsonValue display)
{
  JsonValue markup = JsonValue::MakeObject();
  markup.Set("type", type);
  markup.Set("coordinateSystem", "LPS");
  markup.Set("coordinateUnits", "mm");
  markup.Set("locked", false);
  markup.Set("fixedNumberOfControlPoints", false);
  markup.Set("labelFormat", "%N-%d");
  markup.Set("lastUsedControlPointNumber", static_cast<int>(controlPoints.Size()));
  if (!name.empty())
  {
    markup.Set("name", name);
  }
  markup.Set("controlPoints", std::move(controlPoints));
  markup.Set("measurements", std::move(measurements));
  markup.Set("display", std::move(display));
  return markup;
}

JsonValue Document(JsonValue markup)
{
  JsonValue document = JsonValue::MakeObject();
  document.Set("@schema", MarkupsSchemaUrl);
  JsonValue markups = JsonValue::MakeArray();
  markups.Append(std::move(markup));
  document.Set("markups", std::move(markups));
  return document;
}

const std::vector<double>* PerPointRadius(const CenterlineBranch& branch)
{
  if (!branch.Radius.empty() && branch.Radius.size() == branch.Points.size()) { return &branch.Radius; }
  if (!branch.EquivalentRadius.empty() && branch.EquivalentRadius.size() == branch.Points.size())
  {
    return &branch.EquivalentRadius;
  }
  return nullptr;
}
} // namespace

std::vector<size_t> CurveControlPointIndices(const CenterlineBranch& branch)
{
  std::vector<size_t> indices;
  const size_t n = branch.Points.size();
  if (n == 0)
  {
    return indices;
  }
  const double length = branch.Length();
  const double fallback = BranchScaleRadius(branch);
  const std::vector<double>* radius = PerPointRadius(branch);
  // At most ~500 control points however thin the vessel.
  const double minimumSpacing = std::max(length / 500.0, 1e-6);
  const auto spacingAt = [&](size_t i) {
    const double r = radius ? (*radius)[i] : fallback;
    return std::max(std::isfinite(r) && r > 0 ? r : fallback, minimumSpacing);
  };
  indices.push_back(0);
  double sinceLast = 0;
  for (size_t i = 1; i < n; ++i)
  {
    sinceLast += (branch.Points[i] - branch.Points[i - 1]).norm();
    if (sinceLast >= spacingAt(indices.back()) && i + 1 < n)
    {
      indices.push_back(i);
      sinceLast = 0;
    }
  }
  if (n > 1)
  {
    // The last point always; drop a control point crowding it.
    if (indices.size() > 1 && sinceLast < 0.5 * spacingAt(indices.back()))
    {
      indices.pop_back();
    }
    indices.push_back(n - 1);
  }
  return indices;
}

JsonValue BuildBranchCurveMarkups(const CenterlineBranch& branch, const std::string& name)
{
  const std::vector<size_t> indices = CurveControlPointIndices(branch);
  const std::vector<double>* radius = PerPointRadius(branch);
  JsonValue controlPoints = JsonValue::MakeArray();
  std::vector<double> radii;
  for (size_t k = 0; k < indices.size(); ++k)
  {
    const int number = static_cast<int>(k) + 1;
    controlPoints.Append(ControlPoint(number, name + "-" + std::to_string(number), "", branch.Points[indices[k]], true));
    if (radius)
    {
      radii.push_back((*radius)[indices[k]]);
    }
  }
  JsonValue measurements = JsonValue::MakeArray();
  JsonValue length = JsonValue::MakeObject();
  length.Set("name", "length");
  length.Set("enabled", true);
  length.Set("value", branch.Length());
  length.Set("units", "mm");
  length.Set("printFormat", "%-#4.4g%s");
  measurements.Append(std::move(length));
  if (radius)
  {
    JsonValue radiusMeasurement = JsonValue::MakeObject();
    radiusMeasurement.Set("name", "Radius");
    radiusMeasurement.Set("enabled", true);
    radiusMeasurement.Set("units", "mm");
    radiusMeasurement.Set("description", radius == &branch.Radius
        ? "Maximum inscribed sphere radius at each control point"
        : "Equivalent radius sqrt(area/pi) of the lumen cross-section at each control point");
    radiusMeasurement.Set("controlPointValues", JsonValue::MakeArray(radii));
    measurements.Append(std::move(radiusMeasurement));
  }
  return Document(Markup("Curve", name, std::move(controlPoints), std::move(measurements),
    Display(false, Color(0.4, 1.0, 1.0))));
}

JsonValue BuildPointListMarkups(const std::vector<MarkupsControlPoint>& points)
{
  JsonValue controlPoints = JsonValue::MakeArray();
  for (size_t k = 0; k < points.size(); ++k)
  {
    controlPoints.Append(ControlPoint(static_cast<int>(k) + 1, points[k].Label, points[k].Description,
      points[k].Position, points[k].Selected));
  }
  return Document(Markup("Fiducial", "", std::move(controlPoints), JsonValue::MakeArray(),
    Display(true, Color(0.4, 1.0, 1.0))));
}

std::vector<MarkupsControlPoint> EndpointControlPoints(const CenterlineResult& result)
{
  std::vector<MarkupsControlPoint> points;
  for (const Boundary& boundary : result.Boundaries)
  {
    MarkupsControlPoint point;
    const bool inlet = boundary.Id == InletId;
    point.Label = !boundary.Name.empty() ? boundary.Name : (inlet ? "inlet" : "outlet " + std::to_string(boundary.Id - 1));
    point.Description = inlet ? "inlet (source)" : "outlet (target), boundary id " + std::to_string(boundary.Id);
    point.Position = boundary.Center;
    point.Selected = !inlet;
    points.push_back(point);
  }
  return points;
}

void WriteJsonFile(const JsonValue& document, const std::string& path)
{
  WriteTextFile(FormatJson(document, 4), path);
}

std::vector<std::string> WriteBranchCurveMarkups(const CenterlineResult& result, const std::string& curvesFolder)
{
  MakeDirectories(curvesFolder);
  std::vector<std::string> paths;
  for (size_t id = 0; id < result.Branches.size(); ++id)
  {
    if (result.Branches[id].Points.empty())
    {
      continue;
    }
    const std::string path = curvesFolder + "/branch-" + std::to_string(id) + ".mrk.json";
    WriteJsonFile(BuildBranchCurveMarkups(result.Branches[id], "branch " + std::to_string(id)), path);
    paths.push_back(path);
  }
  return paths;
}

void WriteEndpointMarkups(const CenterlineResult& result, const std::string& path)
{
  WriteJsonFile(BuildPointListMarkups(EndpointControlPoints(result)), path);
}

// ---------------------------------------------------------------- reader

namespace {
[[noreturn]] void Invalid(const std::string& source, const std::string& where, const std::string& problem)
{
  throw InputError(source + ": " + where + " " + problem);
}

const std::string* OptionalString(const JsonValue& object, const char* key, const std::string& source,
  const std::string& where)
{
  const JsonValue* value = object.Find(key);
  if (!value)
  {
    return nullptr;
  }
  if (!value->IsString())
  {
    Invalid(source, where + "." + key, "must be a string");
  }
  return &value->AsString();
}
} // namespace

std::vector<MarkupsControlPoint> ParsePointListMarkups(const JsonValue& document, const std::string& source)
{
  if (!document.IsObject())
  {
    Invalid(source, "the document", "is not a JSON object (not a Slicer markups file)");
  }
  const JsonValue* markups = document.Find("markups");
  if (!markups || !markups->IsArray())
  {
    Invalid(source, "the document", "has no \"markups\" array (not a Slicer markups file)");
  }
  OptionalString(document, "@schema", source, "the document");
  std::vector<MarkupsControlPoint> points;
  bool foundPointList = false;
  std::string otherTypes;
  for (size_t k = 0; k < markups->Size(); ++k)
  {
    const std::string where = "markups[" + std::to_string(k) + "]";
    const JsonValue& markup = markups->AsArray()[k];
    if (!markup.IsObject())
    {
      Invalid(source, where, "is not an object");
    }
    const std::string* type = OptionalString(markup, "type", source, where);
    if (!type)
    {
      Invalid(source, where, "has no \"type\"");
    }
    if (*type != "Fiducial")
    {
      otherTypes += (otherTypes.empty() ? "" : ", ") + *type;
      continue;
    }
    foundPointList = true;
    bool ras = false;
    if (const std::string* system = OptionalString(markup, "coordinateSystem", source, where))
    {
      if (*system != "LPS" && *system != "RAS")
      {
        Invalid(source, where + ".coordinateSystem", "is \"" + *system + "\"; expected \"LPS\" or \"RAS\"");
      }
      ras = *system == "RAS";
    }
    double scale = 1.0;
    if (const JsonValue* units = markup.Find("coordinateUnits"))
    {
      std::string code;
      if (units->IsString()) { code = units->AsString(); }
      else if (units->IsArray() && units->Size() == 3 && units->AsArray()[0].IsString()) { code = units->AsArray()[0].AsString(); }
      if (code == "um") { scale = 1e-3; }
      else if (code != "mm")
      {
        Invalid(source, where + ".coordinateUnits", "must be \"mm\" or \"um\"");
      }
    }
    const JsonValue* controlPoints = markup.Find("controlPoints");
    if (!controlPoints)
    {
      continue;
    }
    if (!controlPoints->IsArray())
    {
      Invalid(source, where + ".controlPoints", "is not an array");
    }
    for (size_t i = 0; i < controlPoints->Size(); ++i)
    {
      const std::string pointWhere = where + ".controlPoints[" + std::to_string(i) + "]";
      const JsonValue& item = controlPoints->AsArray()[i];
      if (!item.IsObject())
      {
        Invalid(source, pointWhere, "is not an object");
      }
      if (const std::string* status = OptionalString(item, "positionStatus", source, pointWhere))
      {
        if (*status != "defined" && *status != "preview" && *status != "undefined")
        {
          Invalid(source, pointWhere + ".positionStatus", "is \"" + *status + "\"; expected defined, preview or undefined");
        }
        if (*status != "defined")
        {
          continue;
        }
      }
      const JsonValue* position = item.Find("position");
      if (!position || (position->IsString() && position->AsString().empty()))
      {
        continue; // Slicer writes "" for a point without a position
      }
      if (!position->IsArray() || position->Size() != 3)
      {
        Invalid(source, pointWhere + ".position", "must be an array of 3 numbers");
      }
      MarkupsControlPoint point;
      for (int c = 0; c < 3; ++c)
      {
        const JsonValue& coordinate = position->AsArray()[c];
        if (!coordinate.IsNumber() || !std::isfinite(coordinate.AsNumber()))
        {
          Invalid(source, pointWhere + ".position", "must be an array of 3 finite numbers");
        }
        point.Position[c] = coordinate.AsNumber() * scale;
      }
      if (ras)
      {
        point.Position.x() = -point.Position.x();
        point.Position.y() = -point.Position.y();
      }
      if (const JsonValue* selected = item.Find("selected"))
      {
        if (!selected->IsBool())
        {
          Invalid(source, pointWhere + ".selected", "must be true or false");
        }
        point.Selected = selected->AsBool();
      }
      if (const std::string* label = OptionalString(item, "label", source, pointWhere)) { point.Label = *label; }
      if (const std::string* text = OptionalString(item, "description", source, pointWhere)) { point.Description = *text; }
      points.push_back(point);
    }
  }
  if (!foundPointList)
  {
    Invalid(source, "the document", "holds no point list (\"Fiducial\" markup)" +
      (otherTypes.empty() ? std::string() : "; found " + otherTypes));
  }
  return points;
}

std::vector<MarkupsControlPoint> ReadPointListMarkups(const std::string& path)
{
  const bool fcsv = path.size() >= 5 && (path.compare(path.size() - 5, 5, ".fcsv") == 0 || path.compare(path.size() - 5, 5, ".FCSV") == 0);
  return fcsv ? ReadPointListFcsv(path)
              : ParsePointListMarkups(ReadJsonFile(path, DefaultJsonMaximumDepth, JsonNonFinite::Accept), path);
}

} // namespace fc
