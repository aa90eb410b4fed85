#pragma once
// Fluid, boundary conditions and solver controls for the steady flow stage.
//
// Units: geometry in millimetres, velocity in mm/s, viscosity in Pa*s,
// density in kg/m^3, pressure in Pa. With lengths in mm and speeds in mm/s the
// viscous stress mu * du/dx is already in Pa, so the Stokes part needs no
// conversion; only the convective term scales the density (1e-6 * rho).
namespace fc {

struct FlowParameters {
  enum class Model { Stokes, NavierStokes };
  enum class InletProfile { Uniform, Parabolic };
  enum class Solver {
    Coupled, // Schur-complement CG on pressure, exact velocity solves (default)
    Simple   // segregated SIMPLE pressure correction, the classic FVM scheme
  };

  Model FlowModel = Model::Stokes;
  InletProfile Profile = InletProfile::Uniform;
  Solver LinearScheme = Solver::Coupled;

  double Viscosity = 3.5e-3;   // Pa*s (blood)
  double Density = 1060.0;     // kg/m^3 (blood)
  double InletSpeed = 100.0;   // mean inlet speed, mm/s
  double Reynolds = -1.0;      // > 0: Navier-Stokes with InletSpeed = Re * mu / (rho * D_inlet)

  // Pressure stabilisation tau = StabilizationFactor * h^2 / mu per tetrahedron.
  double StabilizationFactor = 0.1;

  // Relative residual of each pressure solve. 1e-6 leaves the mass imbalance
  // near 1e-8 and moves the aorta's centerline by < 1e-6 mm (measured against
  // 1e-9), with 30 % fewer iterations.
  double LinearTolerance = 1e-6;
  double PressureTolerance = 1e-6;  // relative pressure change between outer iterations
  double ResidualTolerance = 1e-6;  // relative momentum residual (Navier-Stokes)
  int MaxIterations = 200;          // outer (Picard / SIMPLE) iterations
  int MaxLinearIterations = 2000;   // Krylov iterations per pressure solve
};

// Throws InputError naming the first parameter out of range.
void CheckFlowParameters(const FlowParameters& parameters);

} // namespace fc
