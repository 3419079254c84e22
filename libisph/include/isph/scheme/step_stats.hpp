#pragma once
/// \file step_stats.hpp
/// What one step reports (a row of diagnostics.csv).
#include "isph/pressure/pressure_poisson.hpp"
#include "isph/viscosity/implicit_viscosity.hpp"

namespace isph {

/// What one step did and measured (one row of diagnostics.csv).
struct StepStats {
  long step = 0;
  double time = 0.0; ///< simulated time after the step [s]
  double dt = 0.0;   ///< [s]
  std::size_t particles = 0;
  std::size_t dormant = 0; ///< walls far from any fluid, left out of the step (this rank's)
  PressureStats ppe;
  ViscousStats viscous;        ///< the implicit viscous solve (zero when explicit)
  double max_speed = 0.0;      ///< max |v| over fluid particles [m/s]
  double kinetic_energy = 0.0; ///< sum m |v|^2 / 2 over fluid particles [J, or J/m in 2D]
  double total_mass = 0.0;     ///< fluid mass [kg, or kg/m in 2D]
  double soil_mass = 0.0;      ///< of the soil particles alone (flowing or elastic) [kg, or kg/m]
  std::size_t soil_particles = 0;
  int solid_substeps = 0;         ///< explicit sub-steps of the elastic soil in this step
  int coupling_iterations = 0;    ///< projections of water and elastic soil (coupled_projection)
  double coupling_residual = 0.0; ///< the soil's last velocity mismatch [m/s]
  /// Fluid particles removed since t = 0 as they left the domain through its open top (the side
  /// gravity points away from), and their mass [kg, or kg/m in 2D] (Simulation::remove_escaped)
  std::size_t removed_particles = 0;
  double removed_mass = 0.0;
  double neighbour_seconds = 0.0;
  double other_seconds = 0.0; ///< everything but neighbour search, the PPE and the viscous solve
  double wall_seconds = 0.0;  ///< whole step
};

} // namespace isph
