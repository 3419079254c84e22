#pragma once
/// \file bingham.hpp
/// Soil as a Bingham fluid with a Mohr-Coulomb yield stress (Section 2.2.1, Eq. 19-21).
#include "isph/core/config.hpp"
#include "isph/core/sph.hpp"
#include <algorithm>
#include <cmath>
#include <numbers>

namespace isph {

/// Eq. 20: tau_y = c + p tan(phi), with p clipped at 0 (a soil under suction has no frictional
/// strength, only its cohesion).
inline double yield_stress(const Soil& s, double pressure) {
  return s.cohesion + std::max(pressure, 0.0) * std::tan(s.friction_angle * std::numbers::pi / 180);
}

/// Eq. 19 and 21: the apparent viscosity of tau = mu_so gamma_dot + tau_y, capped:
/// mu_s = min(mu_so + tau_y / gamma_dot, mu_max); mu_max where gamma_dot = 0 (the unyielded soil is
/// a very viscous fluid, the regularisation of the cap).
inline double bingham_viscosity(const Soil& s, double pressure, double shear_rate) {
  const double tau_y = yield_stress(s, pressure);
  if (s.model == SoilModel::Newtonian || tau_y <= 0.0) return s.viscosity;
  if (!(shear_rate > tau_y / (s.viscosity_max - s.viscosity))) return s.viscosity_max;
  return s.viscosity + tau_y / shear_rate;
}

/// Sets mu (and mu_t = 0) on every soil particle from its shear rate |S| = sqrt(2 S:S) (the
/// velocity gradient with the no-slip ghost velocities of the walls, whose shear is real here) and
/// its pressure of the last step.
template <int D>
void soil_viscosity(const SphContext<D>& c, const std::vector<Vec<D>>& v_no_slip, const Soil& s);

} // namespace isph
