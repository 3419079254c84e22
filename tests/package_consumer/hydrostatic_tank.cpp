// Still water 0.5 m deep in a 0.5 m wide tank, built on the particle lattice with the installed
// libisph alone (isph::LatticeCase): after 1 s the pressure fitted over the water is hydrostatic, p = rho g (H - y), its value
// at the floor within 2 % of rho g H and its slope within 2 % of -rho g. Exit code 0 when it is.
#include "isph/core/lattice_case.hpp"
#include "isph/scheme/simulation.hpp"
#include "isph/scheme/time_loop.hpp"
#include "isph/version.hpp"
#include <cmath>
#include <cstdio>

int main() {
  const double H = 0.5, rho = 1000.0, g = 9.81;
  isph::LatticeCase<2> tank(0.0125);
  tank.container({{0, 0}, {0.5, 1.5 * H}});
  tank.box(isph::Region::Water, {{0, 0}, {0.5, H}});
  auto [cfg, P] = tank.build();
  isph::Simulation<2> sim(cfg, std::move(P));
  isph::run_until<2>(sim, 1.0, {});
  // Least squares p = a + b y over the water off the free surface.
  double n = 0, sy = 0, sp = 0, syy = 0, syp = 0;
  const auto& Q = sim.particles();
  for (std::size_t i = 0; i < Q.size(); ++i) {
    if (Q.phase[i] != isph::Phase::Water ||
        Q.pressure_condition[i] != isph::PressureCondition::Solved)
      continue;
    const double y = Q.x[i][1];
    n += 1, sy += y, sp += Q.p[i], syy += y * y, syp += y * Q.p[i];
  }
  const double b = (n * syp - sy * sp) / (n * syy - sy * sy), a = (sp - b * sy) / n;
  const double floor_error = std::abs(a - rho * g * H) / (rho * g * H);
  const double slope_error = std::abs(b + rho * g) / (rho * g);
  std::printf("isph %s (%s): %ld steps; floor pressure %.1f Pa against %.1f (%.2f %%), slope "
              "%.1f Pa/m against %.1f (%.2f %%)\n",
              isph::version(), isph::revision(), sim.steps(), a, rho * g * H, 100 * floor_error, b,
              -rho * g, 100 * slope_error);
  return floor_error < 0.02 && slope_error < 0.02 ? 0 : 1;
}
