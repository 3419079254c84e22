#pragma once
/// \file water_load.hpp
/// The water's pressure force on a boundary particle (elastic soil, structure, wall).
#include "isph/core/sph.hpp"

namespace isph {

/// The water's pressure force on boundary particle i in the symmetric (pairwise equal and
/// opposite) form -sum_w V_i V_w (p_i + p_w) grad_i W_iw: its sum over a flat bed is the water's
/// weight (the corrector's difference form would give only the local part of the gradient: its
/// pairs do not cancel) [N, or N/m in 2D]. water_only: from the water's particles alone (not the
/// flowing soil's). A dry wall carries none (the fluid's pressure gradient leaves it out).
template <int D>
Vec<D> water_load(const SphContext<D>& c, std::size_t i, bool water_only = false) {
  const auto& P = c.particles;
  Vec<D> f = Vec<D>::Zero();
  if (c.dry_wall(i)) return f;
  c.for_each_pair(i, [&](const Pair<D>& q) {
    if (water_only ? P.phase[q.j] == Phase::Water : is_fluid(P.phase[q.j]))
      f -= c.volume(q.j) * (P.p[i] + P.p[q.j]) * q.gradW();
  });
  return c.volume(i) * f;
}

/// The water's pressure force on the particles seeded from scene body `body`, the sum of
/// water_load() over them [N, or N/m in 2D].
template <int D>
Vec<D> body_load(const SphContext<D>& c, int body, bool water_only = false) {
  const auto& P = c.particles;
  Vec<D> f = Vec<D>::Zero();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.body[i] == body && !is_fluid(P.phase[i])) f += water_load(c, i, water_only);
  return f;
}

} // namespace isph
