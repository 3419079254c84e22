#pragma once
/// \file implicit_viscosity.hpp
/// The predictor (Eq. 12-13) with the viscous term taken at the new velocity (backward Euler), so
/// that the Bingham cap mu_max does not force dt down to the explicit limit rho h^2 / (8 mu).
#include "isph/core/config.hpp"
#include "isph/core/sph.hpp"

namespace isph {

class Ranks;

struct ViscousStats {
  int iterations = 0; ///< CG iterations, all components
  double seconds = 0.0;
};

/// The predictor v*_i = v_i + dt (g + a_visc(u)_i), the viscous acceleration taken implicitly at
/// the velocity u the step is heading for:
///   u_i = v_i + dt (g - (grad p / rho)_i) + dt sum_j k_ij (u_i - u_j),   v* = u + dt grad p / rho,
/// with the last step's pressure p (the corrector's gradient) and Morris's coefficients k_ij of
/// viscous_coefficient() (the explicit predictor's operator). Taking the viscous term at
/// v_i + dt g instead (the textbook backward Euler of the predictor) would make it act on the
/// gravity increment that the projection removes: next to a no-slip wall it drags on it at a rate
/// dt nu / h^2, which set a still tank in motion. Against a wall the ghost velocity is the mirror
/// 2 v_w - u_i (the explicit predictor's 2 v_w - v_f with i standing for the fluid around the
/// wall), so the wall term stays on the diagonal. Multiplied by m_i the system is symmetric (m_i
/// k_ij = m_j k_ji) and positive definite (the mass on the diagonal): CG per component from v as
/// the guess, preconditioned by BoomerAMG where the viscous coupling dominates the mass (dt nu /
/// h^2 of order one or more: soil at its Bingham cap) and by the diagonal otherwise. Walls and
/// structures keep their velocity in v_star. Over several ranks (`ranks`, else null): the rows of
/// the owned fluid particles, numbered over all ranks, solved over them; v_star is then this
/// rank's owned particles' (the ghosts' from their owners: Ranks::share).
template <int D>
ViscousStats implicit_predictor(const SphContext<D>& c, const Vec<D>& gravity, double dt,
                                bool log_law, double dx, const ViscositySettings& s,
                                std::vector<Vec<D>>& v_star, const Ranks* ranks = nullptr);

} // namespace isph
