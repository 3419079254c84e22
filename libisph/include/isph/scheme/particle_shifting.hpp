#pragma once
/// \file particle_shifting.hpp
/// Fickian particle shifting (Lind, Xu, Stansby & Rogers 2012, J. Comput. Phys. 231:1499-1523).
#include "isph/core/config.hpp"
#include "isph/core/sph.hpp"

namespace isph {

/// The shift dr_i = -D_i grad C_i of every fluid particle, D_i = A h |v_i| dt, with the
/// anti-clustering gradient grad C_i = sum_j V_j (1 + R (W_ij / W(dx))^4) grad_i W_ij over fluid
/// and wall neighbours (walls push particles off them, so the shift never carries one into a wall).
/// At the free surface (a particle at_free_surface, or with such a neighbour) only the
/// tangential part is kept: the normal part would spread the fluid into the void, since C drops
/// there by truncation and not by disorder. |dr| is capped at max_over_dx dx. Walls get zero.
template <int D>
std::vector<Vec<D>> particle_shift(const SphContext<D>& c, const ShiftingSettings& s, double dx,
                                   double dt);

} // namespace isph
