#include "isph/core/config.hpp"
#include "isph/core/settings.hpp"
#include "isph/core/types.hpp"
#include <cmath>
#include <fmt/format.h>

namespace isph {

void validate(const SimulationConfig& c) {
  auto fail = [](const std::string& key, const std::string& why) { throw ConfigError(key, why); };
  // Each setting's own bounds, from its declaration (settings.cpp).
  check_bounds(simulation_settings(), c);
  // The rules that tie settings together.
  double nodes = 1.0; // lattice nodes over the domain: a bound on the particle count
  for (int a = 0; a < c.dim; ++a) {
    const double L = c.domain_hi[a] - c.domain_lo[a];
    if (!(L > 0)) fail("domain", fmt::format("hi must exceed lo along axis {}", a));
    if (c.dx > L)
      fail("dx", fmt::format("{} m is larger than the domain ({} m along axis {})", c.dx, L, a));
    nodes *= L / c.dx;
    if (c.periodic[a] && L < 2.0 * c.support())
      fail("domain.periodic",
           fmt::format("a periodic axis must be at least two kernel supports long ({} m)",
                       2.0 * c.support()));
  }
  // Particle ids are 32-bit; a domain of more lattice nodes than that is a typo in dx or domain.
  if (nodes > 4.0e9)
    fail("dx", fmt::format("{} m makes a lattice of {:.3g} nodes over the domain, more than the "
                           "4e9 particles isph can number: coarsen dx or shrink `domain`",
                           c.dx, nodes));
  const auto& so = c.soil;
  if (!(so.viscosity_max >= so.viscosity))
    fail("materials.soil.viscosity_max",
         fmt::format("must be at least the post-yield viscosity materials.soil.viscosity ({} Pa s)",
                     so.viscosity));
  const auto& p = c.pressure;
  if (p.solver == LinearSolver::CG && p.preconditioner == Preconditioner::IncompleteLU)
    fail("pressure.preconditioner", "ilu goes with bicgstab; cg takes jacobi, ic or amg");
  if (p.solver == LinearSolver::BiCGSTAB &&
      (p.preconditioner == Preconditioner::IncompleteCholesky ||
       p.preconditioner == Preconditioner::AMG))
    fail("pressure.preconditioner", "ic and amg go with cg; bicgstab takes jacobi or ilu");
  const auto& t = c.time;
  if (!(t.dt_max > t.dt_min)) fail("time.dt_max", "must exceed time.dt_min > 0");
  // Steps that could never be as long as the floor: every one would stop the run.
  const double g = std::sqrt(c.gravity[0] * c.gravity[0] + c.gravity[1] * c.gravity[1] +
                             c.gravity[2] * c.gravity[2]);
  if (g > 0 && t.dt_min > t.force * std::sqrt(c.h() / g))
    fail("time.dt_min",
         fmt::format("{:.3g} s exceeds the longest step gravity allows at h = {:.3g} m "
                     "(time.force sqrt(h / |g|) = {:.3g} s): every step would stop the run",
                     t.dt_min, c.h(), t.force * std::sqrt(c.h() / g)));
  if (t.output_interval < 2.0 * t.dt_min)
    fail("time.output_interval",
         fmt::format("{:.3g} s is less than two steps of time.dt_min ({:.3g} s): the steps that "
                     "land on the output times would stop the run",
                     t.output_interval, t.dt_min));
  for (std::size_t k = 0; k < c.damping.size(); ++k) {
    const auto& z = c.damping[k];
    const auto key = [&](const char* m) { return fmt::format("damping.{}.{}", k, m); };
    if (z.axis < 0 || z.axis >= c.dim)
      fail(key("axis"), fmt::format("must be one of the {} axes", c.dim));
    if (!std::isfinite(z.from) || !std::isfinite(z.to) || z.from == z.to)
      fail(key("to"), "must differ from 'from': the zone runs from 'from' (no damping) to 'to'");
    if (!(z.strength > 0) || !std::isfinite(z.strength))
      fail(key("strength"), "must be > 0 (the relaxation rate at the zone's end, 1/s)");
  }
}

} // namespace isph
