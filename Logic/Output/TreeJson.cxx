#include "TreeJson.h"
#include "Markups.h"
#include "PathProfile.h"

namespace fc {

namespace {
JsonValue Vector(const Eigen::Vector3d& v)
{
  return JsonValue::MakeArray({ v.x(), v.y(), v.z() });
}

JsonValue IntArray(const std::vector<int>& values)
{
  JsonValue array = JsonValue::MakeArray();
  for (int v : values) { array.Append(v); }
  return array;
}

JsonValue OptionalId(int id)
{
  return id >= 0 ? JsonValue(id) : JsonValue();
}

JsonValue Range(double minimum, double mean, double maximum)
{
  JsonValue range = JsonValue::MakeObject();
  range.Set("min", minimum);
  range.Set("mean", mean);
  range.Set("max", maximum);
  return range;
}

JsonValue Stenosis(const StenosisMeasurement& s)
{
  JsonValue stenosis = JsonValue::MakeObject();
  stenosis.Set("valid", s.Valid);
  stenosis.Set("radius_array", s.RadiusArrayName);
  stenosis.Set("definition", StenosisDefinition);
  stenosis.Set("percent_diameter_reduction", s.Valid ? JsonValue(s.PercentDiameterReduction) : JsonValue());
  stenosis.Set("minimum_radius_mm", s.Valid ? JsonValue(s.MinimumRadius) : JsonValue());
  stenosis.Set("reference_radius_mm", s.Valid ? JsonValue(s.ReferenceRadius) : JsonValue());
  stenosis.Set("proximal_reference_radius_mm", s.Valid ? JsonValue(s.ProximalReferenceRadius) : JsonValue());
  stenosis.Set("distal_reference_radius_mm", s.Valid ? JsonValue(s.DistalReferenceRadius) : JsonValue());
  stenosis.Set("point", s.Valid ? Vector(s.Point) : JsonValue());
  stenosis.Set("abscissa_mm", s.Valid ? JsonValue(s.Abscissa) : JsonValue());
  stenosis.Set("branch_id", s.Valid ? OptionalId(s.BranchId) : JsonValue());
  stenosis.Set("point_index", s.Valid ? OptionalId(s.PointIndex) : JsonValue());
  return stenosis;
}
} // namespace

JsonValue BuildTreeJson(const CenterlineResult& result, const CenterlineMeasurements& measurements)
{
  JsonValue tree = JsonValue::MakeObject();
  tree.Set("format", "SlicerFlowCenterline centerline tree");
  tree.Set("version", 1);
  tree.Set("coordinates", "file coordinates of the input surface, mm");

  JsonValue boundaries = JsonValue::MakeArray();
  for (const Boundary& b : result.Boundaries)
  {
    JsonValue boundary = JsonValue::MakeObject();
    boundary.Set("id", b.Id);
    boundary.Set("name", b.Name);
    boundary.Set("role", b.Id == InletId ? "inlet" : "outlet");
    boundary.Set("center", Vector(b.Center));
    boundary.Set("normal", Vector(b.Normal));
    boundary.Set("radius_mm", b.Radius);
    boundary.Set("area_mm2", b.Area);
    boundaries.Append(std::move(boundary));
  }
  tree.Set("boundaries", std::move(boundaries));

  JsonValue branches = JsonValue::MakeArray();
  for (const BranchMeasurements& m : measurements.Branches)
  {
    JsonValue branch = JsonValue::MakeObject();
    branch.Set("id", m.BranchId);
    branch.Set("parent", OptionalId(m.ParentBranchId));
    branch.Set("children", IntArray(m.ChildBranchIds));
    branch.Set("start_point", Vector(m.StartPoint));
    branch.Set("end_point", Vector(m.EndPoint));
    branch.Set("end_outlet_id", OptionalId(m.EndBoundaryId));
    branch.Set("end_outlet_name", m.EndBoundaryId >= 0 ? JsonValue(m.EndBoundaryName) : JsonValue());
    branch.Set("number_of_points", m.NumberOfPoints);
    branch.Set("length_mm", m.Length);
    branch.Set("chord_mm", m.ChordLength);
    branch.Set("tortuosity", m.Tortuosity);
    branch.Set("mean_curvature_per_mm", m.MeanCurvature);
    branch.Set("max_curvature_per_mm", m.MaxCurvature);
    branch.Set("mean_torsion_per_mm", m.MeanTorsion);
    branch.Set("fit_window_half_width_mm", m.FitWindowHalfWidth);
    branch.Set("radius_mm", Range(m.MinRadius, m.MeanRadius, m.MaxRadius));
    branch.Set("equivalent_radius_mm", Range(m.MinEquivalentRadius, m.MeanEquivalentRadius, m.MaxEquivalentRadius));
    branches.Append(std::move(branch));
  }
  tree.Set("branches", std::move(branches));

  JsonValue bifurcations = JsonValue::MakeArray();
  for (const BifurcationMeasurements& b : measurements.Bifurcations)
  {
    JsonValue bifurcation = JsonValue::MakeObject();
    bifurcation.Set("parent", b.ParentBranchId);
    bifurcation.Set("daughters", IntArray(b.DaughterBranchIds));
    bifurcation.Set("point", Vector(b.Point));
    bifurcation.Set("direction_distance_mm", b.DirectionDistance);
    bifurcation.Set("daughter_parent_angles_deg", JsonValue::MakeArray(b.DaughterParentAngles));
    JsonValue pairs = JsonValue::MakeArray();
    for (size_t k = 0; k < b.DaughterPairs.size(); ++k)
    {
      JsonValue pair = JsonValue::MakeObject();
      pair.Set("daughters", IntArray({ b.DaughterPairs[k].first, b.DaughterPairs[k].second }));
      pair.Set("angle_deg", b.DaughterPairAngles[k]);
      pairs.Append(std::move(pair));
    }
    bifurcation.Set("daughter_pair_angles", std::move(pairs));
    bifurcations.Append(std::move(bifurcation));
  }
  tree.Set("bifurcations", std::move(bifurcations));

  JsonValue paths = JsonValue::MakeArray();
  for (const Boundary& b : result.Boundaries)
  {
    if (b.Id == InletId)
    {
      continue;
    }
    JsonValue path = JsonValue::MakeObject();
    path.Set("outlet_id", b.Id);
    path.Set("outlet_name", b.Name);
    const PathProfile profile = BuildPathProfile(result, b.Id);
    path.Set("branch_ids", IntArray(profile.BranchIds));
    path.Set("length_mm", profile.Length());
    for (const StenosisMeasurement& s : measurements.Stenoses)
    {
      if (s.OutletId == b.Id)
      {
        path.Set("stenosis", Stenosis(s));
      }
    }
    paths.Append(std::move(path));
  }
  tree.Set("paths", std::move(paths));
  return tree;
}

void WriteTreeJson(const CenterlineResult& result, const CenterlineMeasurements& measurements, const std::string& path)
{
  WriteJsonFile(BuildTreeJson(result, measurements), path);
}

} // namespace fc
