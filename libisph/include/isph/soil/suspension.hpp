#pragma once
/// \file suspension.hpp
/// Fictitious suspension layers between water and soil (Section 2.2.2, Eq. 22-23).
#include "isph/core/config.hpp"
#include "isph/core/material_interface.hpp"

namespace isph {

/// Eq. 23 with the paper's missing factor c restored (method.md): the viscosity of a particle of
/// soil fraction c from the water's mu_f = mu + mu_T, the Chezy mu_c and the soil's mu_s:
///   c <= 0.2: mu_f + (mu_c - mu_f) c / 0.2;  0.2 < c < 0.6: mu_c;
///   c >= 0.6: mu_c + (mu_s - mu_c) (c - 0.6) / 0.4.
/// Continuous in c, mu_f at c = 0 and mu_s at c = 1.
inline double suspension_blend(double c, double mu_f, double mu_c, double mu_s) {
  if (c <= 0.2) return mu_f + (mu_c - mu_f) * c / 0.2;
  if (c < 0.6) return mu_c;
  return mu_c + (mu_s - mu_c) * (c - 0.6) / 0.4;
}

/// Eq. 22: mu_c = rho_s C_f |v|^2 / |S| + mu_T, capped at the soil's viscosity_max where a moving
/// particle sees no shear (|S| -> 0); mu_T where it does not move (the Chezy stress
/// rho_s C_f |v|^2 is zero: taking the cap there made a layer at rest a thousand times stiffer
/// than its surroundings at the first step).
inline double chezy_viscosity(const Soil& soil, double friction, double speed2, double shear,
                              double mu_T) {
  const double chezy = soil.density * friction * speed2;
  if (chezy <= 0.0) return mu_T;
  if (!(shear * soil.viscosity_max > chezy)) return soil.viscosity_max + mu_T;
  return chezy / shear + mu_T;
}

/// Sets mu (and mu_t = 0: the blend holds the eddy viscosity) of every fluid particle whose support
/// holds both water and soil (0 < c < 1, c from the interface's soil fraction, Eq. 22's
/// concentration), after water_viscosity() and soil_viscosity(): the shear rate from the no-slip
/// wall velocities, mu_T = rho0 (Cs Delta)^2 |S| (Eq. 5-6, zero with turbulence off), mu_s the
/// Bingham viscosity at the particle's pressure.
template <int D>
void suspension_viscosity(const SphContext<D>& c, const std::vector<Vec<D>>& v_no_slip,
                          const MaterialInterface<D>& interface, const SimulationConfig& cfg);

} // namespace isph
