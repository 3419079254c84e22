#pragma once
/// \file damping_zone.hpp
/// A sponge that absorbs the waves reaching the end of a flume, so that regular waves run for
/// tens of periods without coming back: inside the zone the fluid's velocity is relaxed towards
/// rest at a rate that grows from 0 where the zone starts to `strength` where it ends, as
/// DualSPHysics' damping zones do (Altomare et al. 2017, Coastal Eng. 127:37-54, Section 2.3).
#include "isph/core/config.hpp"
#include "isph/core/particles.hpp"
#include <vector>

namespace isph {

/// The zone's weight s^2 at coordinate x along its axis: s in [0, 1] the fraction of the way
/// from `from` to `to` (0 before `from`, 1 beyond `to`). Over a step dt the fluid's velocity there
/// is multiplied by exp(-strength s^2 dt).
double damping_weight(const DampingZone& zone, double x);

/// Relaxes the fluid particles' velocities within the zones over a step dt (the first `count`
/// slots of P).
template <int D>
void damp(const std::vector<DampingZone>& zones, Particles<D>& P, std::size_t count, double dt);

} // namespace isph
