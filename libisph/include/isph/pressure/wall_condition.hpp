#pragma once
/// \file wall_condition.hpp
/// The wall condition of the pressure Poisson equation (docs/method.md, "The wall condition's
/// rules"): the normal along which a wet wall stops the flow, the pressure rise its row
/// extrapolates, and where a wall is at the water line (where the active set may hold it at
/// p = 0; PressurePoisson::solve).
#include "isph/core/sph.hpp"
#include <cstdint>
#include <vector>

namespace isph {

/// The unit normal of the boundary next to fluid particle i, pointing from the boundary into the
/// fluid: -sum_b V_b grad_i W_ib over its non-fluid neighbours b (into `normal`; left untouched
/// where there are none). Returns whether those neighbours all belong to one scene body.
/// Seen from the fluid, the normal is that of the boundary's geometry: a floor's is vertical
/// wherever the water is. Seen from a wall (sum_f V_f grad_w W_wf), it tilts towards where the
/// water is, and at a wet front or a water line the flow along the wall then reads as flow into
/// it (docs/method.md, "The wall condition's rules").
template <int D>
bool boundary_normal(const SphContext<D>& c, std::size_t i, Vec<D>& normal);

/// The wall-row target of fluid neighbour f = q.j of wall particle w: the pressure rise
/// grad p . (x_w - x_f) from f to w, with the pressure gradient the projection needs at the wall
/// (the pair's density times an acceleration, pair_density()): along the boundary's normal n
/// (pointing into the fluid), the one that stops the flow through the wall,
/// rho ((v*_f - v_w) . n) / dt; along the wall, where the flow is free, the one that balances the
/// predictor's acceleration a*_f = (v*_f - v_f) / dt (gravity and viscosity; at rest this is the
/// hydrostatic extrapolation of Adami et al. 2012). n is the one f sees (boundary_normal, in
/// `normal`) where f borders one body only (`sees_one_body`); between bodies (water between a
/// structure and the floor), where f's normal is that of neither, the wall's own.
template <int D>
double wall_target(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                   const std::vector<Vec<D>>& normal,
                   const std::vector<std::uint8_t>& sees_one_body, std::size_t w, const Pair<D>& q,
                   double dt);

/// Whether wall particle w is at the water line, where a wall that the solve finds sucking is held
/// at p = 0: its nearest fluid particle is on the free surface (the surface
/// touches the wall there), so that the floor under a thin surge and a wall under water are not;
/// beside a structure, where the water pinched in a gap is held at p = 0
/// (Simulation::density_and_free_surface), any free-surface particle within its support.
template <int D>
bool at_water_line(const SphContext<D>& c, std::size_t w);

} // namespace isph
