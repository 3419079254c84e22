#include "isph/waves/damping_zone.hpp"
#include <algorithm>
#include <cmath>

namespace isph {

double damping_weight(const DampingZone& zone, double x) {
  const double s = std::clamp((x - zone.from) / (zone.to - zone.from), 0.0, 1.0);
  return s * s;
}

template <int D>
void damp(const std::vector<DampingZone>& zones, Particles<D>& P, std::size_t count, double dt) {
  for (const auto& z : zones) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < count; ++i)
      if (is_fluid(P.phase[i]))
        P.v[i] *= std::exp(-z.strength * damping_weight(z, P.x[i][z.axis]) * dt);
  }
}

template void damp<2>(const std::vector<DampingZone>&, Particles<2>&, std::size_t, double);
template void damp<3>(const std::vector<DampingZone>&, Particles<3>&, std::size_t, double);

} // namespace isph
