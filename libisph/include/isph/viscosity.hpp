#pragma once
/// \file viscosity.hpp
/// Water viscosity: Smagorinsky eddy viscosity (Eq. 5-6) and the Morris viscous term (Eq. 33).
#include "isph/config.hpp"
#include "isph/sph.hpp"

namespace isph {

/// |S| = sqrt(2 S:S), S = (grad v + grad v^T) / 2, from the velocity gradient.
template <int D>
double strain_rate_magnitude(const Mat<D>& grad_v) {
  const Mat<D> S = 0.5 * (grad_v + grad_v.transpose());
  return std::sqrt(2.0 * S.squaredNorm());
}

/// Sets mu_i = mu + rho (Cs Delta)^2 |S| on every water particle (Eq. 5-6); molecular only when
/// turbulence is off. `v` is the velocity field with the walls' no-slip ghost velocities.
template <int D>
void water_viscosity(const SphContext<D>& c, const std::vector<Vec<D>>& v, const Material& water,
                     const TurbulenceSettings& t);

/// No-slip ghost velocities of wall particles (Adami et al. 2012): 2 v_w - (Shepard average of the
/// fluid velocity around w), so that the fluid velocity extrapolates to v_w at the wall surface.
/// Fluid particles keep their own velocity.
template <int D>
std::vector<Vec<D>> ghost_velocities(const SphContext<D>& c);

/// Morris et al. (1997) viscous acceleration (Eq. 33, without the paper's extra m_j / rho_j):
/// a_i = sum_j m_j (mu_i + mu_j) / (rho_i rho_j) (r_ij . grad W_ij) / (r_ij^2 + eta^2) (v_i - v_j).
/// Walls take the viscosity of the fluid particle they face.
template <int D>
Vec<D> viscous_acceleration(const SphContext<D>& c, const std::vector<Vec<D>>& v, std::size_t i);

} // namespace isph
