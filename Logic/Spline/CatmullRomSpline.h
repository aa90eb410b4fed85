#pragma once
// Catmull-Rom interpolation through the centerline nodes (paper 3.5).
#include <Eigen/Core>
#include <vector>

namespace fc {

enum class CatmullRomVariant {
  Uniform,     // the paper's: uniform knots
  Centripetal  // knots spaced by sqrt(chord): no cusps or self-loops
};

enum class SplineSampling {
  PerSegment,    // Samples points on each node-to-node segment
  PerCurve,      // Samples points on the whole curve (the paper uses 50), even in the spline parameter
  PerMillimetre  // about Samples points per mm of chord on each segment
};

struct SplineParameters {
  CatmullRomVariant Variant = CatmullRomVariant::Centripetal;
  SplineSampling Sampling = SplineSampling::PerSegment;
  double Samples = 10;
};

// A point on the spline and where it sits: on segment Segment (nodes
// Segment and Segment + 1) at local parameter T in [0, 1].
struct SplineSample {
  Eigen::Vector3d Point;
  int Segment = 0;
  double T = 0;
};

// Samples the curve through `nodes` (at least 1; consecutive nodes must
// differ). The first and last samples are the end nodes; the curve passes
// through every node. The missing neighbours at the ends are phantom points
// reflected through the end nodes (P(-1) = 2 P(0) - P(1)).
// Throws fc::InputError for Samples out of range (< 1 or non-finite; PerCurve < 2).
std::vector<SplineSample> SampleCatmullRom(const std::vector<Eigen::Vector3d>& nodes, const SplineParameters& parameters);

// The point at local parameter t in [0, 1] of the segment p1 -> p2 with
// neighbours p0 and p3; alpha 0 is uniform, 0.5 centripetal.
Eigen::Vector3d CatmullRomPoint(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
  const Eigen::Vector3d& p2, const Eigen::Vector3d& p3, double alpha, double t);

} // namespace fc
