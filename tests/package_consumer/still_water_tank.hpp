#pragma once
/// \file still_water_tank.hpp
/// A tank of still water built from particles with libisph alone (no scene reader, no seeding
/// from meshes), for the hydrostatic tests and the package's consumer.
#include "isph/core/config.hpp"
#include "isph/core/particles.hpp"

namespace tank {

/// Water `H` deep and `width` wide on a lattice of spacing `dx` (1000 kg/m^3) in a container of
/// three wall layers (the quintic kernel's support) open `H` above the water; sets `cfg`'s dx and
/// domain to hold it.
inline isph::Particles<2> still_water(double dx, double H, double width,
                                      isph::SimulationConfig& cfg) {
  const double rho = 1000.0, mass = rho * dx * dx;
  const int layers = 3, nx = static_cast<int>(width / dx + 0.5),
            ny = static_cast<int>(H / dx + 0.5);
  cfg.dx = dx;
  cfg.domain_lo = {-(layers + 3) * dx, -(layers + 3) * dx, 0.0};
  cfg.domain_hi = {width + (layers + 3) * dx, 3 * H, 0.0};
  isph::Particles<2> P;
  for (int i = -layers; i < nx + layers; ++i)
    for (int j = -layers; j < 2 * ny; ++j) {
      const isph::Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
      const bool inside = i >= 0 && i < nx && j >= 0;
      if (!inside)
        P.add(x, isph::Vec<2>::Zero(), mass, rho, isph::Phase::Wall, 1);
      else if (j < ny)
        P.add(x, isph::Vec<2>::Zero(), mass, rho, isph::Phase::Water, 0);
    }
  return P;
}

} // namespace tank
