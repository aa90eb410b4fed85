#pragma once
// One inlet-to-outlet path of a centerline tree with its per-point attributes,
// concatenated branch by branch the way CenterlineResult::PathPoints joins the
// points (a junction point shared by two branches appears once).
#include "CenterlineResult.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace fc {

struct PathProfile {
  int OutletId = -1;                  // boundary id of the outlet
  std::string OutletName;
  std::vector<int> BranchIds;         // inlet branch first
  std::vector<Eigen::Vector3d> Points;
  // Attribute arrays have one value per point, or are empty when a branch on
  // the path lacks that attribute.
  std::vector<double> Radius;
  std::vector<double> EquivalentRadius;
  std::vector<double> Pressure;
  std::vector<double> Abscissa;
  std::vector<int> PointBranchIds;    // branch each point came from
  std::vector<int> PointIndices;      // index of the point within that branch

  double Length() const;
};

// Empty profile (no points) when no branch ends at that outlet.
PathProfile BuildPathProfile(const CenterlineResult& result, int outletBoundaryId);

// Profiles of every outlet in result.Boundaries (boundaries other than the inlet).
std::vector<PathProfile> BuildPathProfiles(const CenterlineResult& result);

} // namespace fc
