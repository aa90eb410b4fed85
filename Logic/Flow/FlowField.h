#pragma once
// The result of the flow stage: pressure and velocity at every mesh point,
// plus what a user checks to trust it (mass balance, convergence history).
#include <Eigen/Core>
#include <map>
#include <vector>

namespace fc {

struct FlowField {
  std::vector<double> Pressure;            // Pa, per mesh point
  std::vector<Eigen::Vector3d> Velocity;   // mm/s, per mesh point

  // Volume flux through each boundary (mm^3/s), positive out of the lumen:
  // the inlet's is negative, the outlets' positive, the wall's ~0.
  std::map<int, double> BoundaryFlux;
  std::map<int, double> BoundaryMeanPressure; // area-weighted mean, Pa

  double InletSpeed = 0;        // the mean inlet speed actually imposed, mm/s
  double ReynoldsNumber = 0;    // rho * U * D_inlet / mu
  int OuterIterations = 0;      // Picard (Navier-Stokes) or SIMPLE iterations
  int LinearIterations = 0;     // Krylov iterations, summed
  std::vector<double> ResidualHistory; // relative residual per outer iteration

  double Inflow() const;        // -flux through the inlet
  double Outflow() const;       // sum of outlet fluxes
};

} // namespace fc
