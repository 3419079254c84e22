#pragma once
/// \file viscosity.hpp
/// Water viscosity: Smagorinsky eddy viscosity (Eq. 5-6) and the Morris viscous term (Eq. 33).
#include "isph/core/config.hpp"
#include "isph/core/operators.hpp"

namespace isph {

/// |S| = sqrt(2 S:S), S = (grad v + grad v^T) / 2, from the velocity gradient.
template <int D>
double strain_rate_magnitude(const Mat<D>& grad_v) {
  const Mat<D> S = 0.5 * (grad_v + grad_v.transpose());
  return std::sqrt(2.0 * S.squaredNorm());
}

/// Sets the constitutive viscosity mu_i = mu and the Smagorinsky eddy viscosity
/// mu_t,i = rho (Cs Delta)^2 |S| (zero when turbulence is off) on every water particle
/// (Eq. 5-6). `v_slip` carries the fluid's own velocity into the walls (WallVelocities::slip), so
/// that |S| is the resolved shear of the flow and not the jump across a no-slip wall: a boundary
/// layer thinner than dx is not resolved, and the jump would make mu_t a spurious wall drag.
template <int D>
void water_viscosity(const SphContext<D>& c, const std::vector<Vec<D>>& v_slip,
                     const Material& water, const TurbulenceSettings& t);

/// Velocity fields extended into the walls. A wall particle w with fluid neighbours gets the
/// Shepard average v_f of the fluid velocity around it (`slip`: zero gradient across the wall) or
/// the no-slip ghost 2 v_w - v_f (`no_slip`, Adami et al. 2012: the velocity extrapolates to v_w
/// at the wall surface). Fluid particles keep their own velocity in both.
template <int D>
struct WallVelocities {
  std::vector<Vec<D>> slip, no_slip;
};

template <int D>
WallVelocities<D> wall_velocities(const SphContext<D>& c);

/// Friction velocity u* of the law of the wall for a tangential speed u_t at distance y from a
/// no-slip wall, kinematic viscosity nu: u_t / u* = y+ = y u* / nu in the viscous sublayer
/// (y+ <= 11.225), u_t / u* = ln(E y+) / kappa above it (kappa = 0.41, E = 9.8).
double log_law_friction_velocity(double u_t, double y, double nu);

/// The viscosity with which particle i rubs on the walls. With `log_law` (turbulence on), the one
/// that makes the discrete wall shear mu_w u_t / y equal the law-of-the-wall stress rho u*^2
/// (Launder & Spalding 1974 wall function; y from i to the wall surface, dx/2 beyond the nearest
/// wall particle; u_t the tangential velocity relative to that particle), never below the
/// constitutive mu_i: mu_i itself in the viscous sublayer, where the no-slip wall is resolved.
/// Without it mu_i.
template <int D>
double wall_viscosity(const SphContext<D>& c, std::size_t i, bool log_law, double dx);

/// The Morris coupling k_ij <= 0 of viscous_acceleration(), a_i = sum_j k_ij (v_i - v_j):
/// k_ij = m_j mu_sum / (rho_i rho_j) (r_ij . grad W_ij) / (r_ij^2 + eta^2). Within a material
/// mu_sum is Morris's mu_i + mu_j (constitutive + eddy), the consistent form where the viscosity
/// varies smoothly; between water and soil it is twice the harmonic mean, 4 mu_i mu_j /
/// (mu_i + mu_j), which keeps the shear stress continuous across the jump: with the sum, water next
/// to soil at its Bingham cap (1000 Pa s) took half the soil's viscosity and stuck to the bed; with
/// the harmonic mean within water too, the dry dam break's front ran 10 % fast (its eddy viscosity
/// varies by orders of magnitude near the surface). Against a wall it is 2 mu_w. `mu_i` is i's
/// constitutive + eddy viscosity, `mu_w` its wall viscosity (wall_viscosity()).
template <int D>
double viscous_coefficient(const SphContext<D>& c, std::size_t i, const Pair<D>& q, double mu_i,
                           double mu_w) {
  const auto& P = c.particles;
  double mu_sum = 2.0 * mu_w;
  if (is_fluid(P.phase[q.j])) {
    const double mu_j = P.mu[q.j] + P.mu_t[q.j];
    mu_sum = P.phase[q.j] == P.phase[i] ? mu_i + mu_j
             : mu_i + mu_j > 0.0        ? 4.0 * mu_i * mu_j / (mu_i + mu_j)
                                        : 0.0;
  }
  const double eta2 = laplacian_eta2(c.kernel);
  return P.m[q.j] * mu_sum / (P.rho0[i] * P.rho0[q.j]) * q.r * q.r * q.F / (q.r * q.r + eta2);
}

/// Morris et al. (1997) viscous acceleration (Eq. 33, without the paper's extra m_j / rho_j):
/// a_i = sum_j m_j (mu_i + mu_j) / (rho_i rho_j) (r_ij . grad W_ij) / (r_ij^2 + eta^2) (v_i - v_j),
/// mu = constitutive + eddy viscosity between fluid particles. Against a wall (no-slip ghost
/// velocities) the wall viscosity of i acts, twice (wall_viscosity()): the Smagorinsky viscosity
/// models the resolved turbulence of the bulk, and at a wall whose boundary layer is thinner than
/// dx it over-predicts the shear (LES damps it there, van Driest) and holds the fluid on walls.
template <int D>
Vec<D> viscous_acceleration(const SphContext<D>& c, const std::vector<Vec<D>>& v_no_slip,
                            std::size_t i, bool log_law, double dx);

/// The viscous force [N, or N/m in 2D] of the fluid on boundary particle w (a free structure's):
/// minus the sum of what w does to each fluid neighbour i in viscous_acceleration(),
/// -sum_i m_i c_iw (v_i - v_w), so that action equals reaction pair by pair. With the implicit
/// predictor the fluid feels its wall at the new velocity; this reaction is taken at v_n.
/// `drag` receives -d f / d v_w = -2 sum_i m_i c_iw >= 0 [kg/s, or kg/(m s) in 2D], with which
/// the body can take the force implicitly in its own velocity (RigidBodies::set_drag), as the
/// fluid takes its viscous term with soil (implicit_predictor).
template <int D>
Vec<D> viscous_reaction(const SphContext<D>& c, const std::vector<Vec<D>>& v_no_slip, std::size_t w,
                        bool log_law, double dx, double& drag);

} // namespace isph
