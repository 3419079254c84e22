#include "isph/core/config.hpp"
#include "isph/core/types.hpp"
#include <cmath>
#include <fmt/format.h>

namespace isph {

void validate(const SimulationConfig& c) {
  auto fail = [](const std::string& key, const std::string& why) { throw ConfigError(key, why); };
  if (c.dim != 2 && c.dim != 3) fail("dimension", "must be 2 or 3");
  if (!(c.dx > 0)) fail("dx", "must be positive");
  if (!(c.h_over_dx >= 0.8 && c.h_over_dx <= 2.0)) fail("h_over_dx", "must lie in [0.8, 2]");
  double nodes = 1.0; // lattice nodes over the domain: a bound on the particle count
  for (int a = 0; a < c.dim; ++a) {
    const double L = c.domain_hi[a] - c.domain_lo[a];
    if (!(L > 0)) fail("domain", fmt::format("hi must exceed lo along axis {}", a));
    if (c.dx > L)
      fail("dx", fmt::format("{} m is larger than the domain ({} m along axis {})", c.dx, L, a));
    nodes *= L / c.dx;
    if (c.periodic[a] && L < 2.0 * 3.0 * c.h())
      fail("domain.periodic",
           fmt::format("a periodic axis must be at least two kernel supports long ({} m)",
                       6.0 * c.h()));
  }
  // Particle ids are 32-bit; a domain of more lattice nodes than that is a typo in dx or domain.
  if (nodes > 4.0e9)
    fail("dx", fmt::format("{} m makes a lattice of {:.3g} nodes over the domain, more than the "
                           "4e9 particles isph can number: coarsen dx or shrink `domain`",
                           c.dx, nodes));
  if (!(c.water.density > 0)) fail("materials.water.density", "must be positive");
  if (!(c.water.viscosity >= 0)) fail("materials.water.viscosity", "must not be negative");
  const auto& so = c.soil;
  if (!(so.density > 0)) fail("materials.soil.density", "must be positive");
  if (!(so.viscosity >= 0)) fail("materials.soil.viscosity", "must not be negative");
  if (!(so.viscosity_max >= so.viscosity))
    fail("materials.soil.viscosity_max",
         fmt::format("must be at least the post-yield viscosity materials.soil.viscosity ({} Pa s)",
                     so.viscosity));
  if (!(so.cohesion >= 0)) fail("materials.soil.cohesion", "must not be negative");
  if (!(so.friction_angle >= 0 && so.friction_angle < 90))
    fail("materials.soil.friction_angle",
         "must lie in [0, 90) degrees (tan(phi) is the yield stress per unit pressure)");
  const auto& el = so.elastic;
  if (!(el.youngs_modulus > 0)) fail("materials.soil.youngs_modulus", "must be positive");
  if (!(el.poisson_ratio >= 0 && el.poisson_ratio < 0.5))
    fail("materials.soil.poisson_ratio", "must lie in [0, 0.5) (0.5 is incompressible)");
  if (!(el.alpha >= 0)) fail("materials.soil.artificial_viscosity", "must not be negative");
  if (!(c.suspension.friction >= 0)) fail("suspension.friction", "must not be negative");
  if (!(c.viscosity.tolerance > 0 && c.viscosity.tolerance < 1))
    fail("viscosity.tolerance", "must lie in (0, 1)");
  if (c.viscosity.max_iterations < 1) fail("viscosity.max_iterations", "must be at least 1");
  if (!(c.structure.density > 0)) fail("materials.structure.density", "must be positive");
  const auto& p = c.pressure;
  if (!(p.density_error > 0 && p.density_error < 1))
    fail("pressure.density_error", "must lie in (0, 1) (a relative density change a step)");
  if (p.max_iterations < 1) fail("pressure.max_iterations", "must be at least 1");
  if (!(p.gamma >= 0 && p.gamma <= 1)) fail("pressure.gamma", "must lie in [0, 1] (Eq. 18)");
  if (p.amg_reuse.max_solves < 1)
    fail("pressure.amg_max_solves", "must be at least 1 (1: a new AMG hierarchy every solve)");
  if (!(p.amg_reuse.iteration_rise >= 0)) fail("pressure.amg_iteration_rise", "must be at least 0");
  if (!(p.surface_threshold > 0 && p.surface_threshold < 1))
    fail("pressure.surface_threshold", "must lie in (0, 1)");
  if (p.solver == LinearSolver::CG && p.preconditioner == Preconditioner::IncompleteLU)
    fail("pressure.preconditioner", "ilu goes with bicgstab; cg takes jacobi, ic or amg");
  if (p.solver == LinearSolver::BiCGSTAB &&
      (p.preconditioner == Preconditioner::IncompleteCholesky ||
       p.preconditioner == Preconditioner::AMG))
    fail("pressure.preconditioner", "ic and amg go with cg; bicgstab takes jacobi or ilu");
  const auto& t = c.time;
  if (!(t.end > 0)) fail("time.end", "must be positive");
  if (!(t.output_interval > 0)) fail("time.output_interval", "must be positive");
  if (!(t.cfl > 0 && t.cfl <= 1)) fail("time.cfl", "must lie in (0, 1]");
  if (!(t.viscous > 0 && t.viscous <= 0.5)) fail("time.viscous", "must lie in (0, 0.5]");
  if (!(t.force > 0 && t.force <= 1)) fail("time.force", "must lie in (0, 1]");
  if (!(t.dt_max > t.dt_min && t.dt_min > 0)) fail("time.dt_max", "must exceed time.dt_min > 0");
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
  const auto& s = c.shifting;
  if (!(s.coefficient >= 0)) fail("shifting.coefficient", "must not be negative");
  if (!(s.tensile >= 0)) fail("shifting.tensile", "must not be negative");
  if (!(s.max_over_dx > 0 && s.max_over_dx <= 0.5))
    fail("shifting.max_over_dx", "must lie in (0, 0.5]");
  const auto& k = c.coupling;
  if (!(k.tolerance > 0)) fail("coupling.tolerance", "must be positive");
  if (!(k.max_iterations >= 1)) fail("coupling.max_iterations", "must be at least 1");
  if (!(k.relaxation > 0 && k.relaxation <= 1)) fail("coupling.relaxation", "must lie in (0, 1]");
  if (!(k.history >= 1)) fail("coupling.history", "must be at least 1");
  if (!(k.cfl > 0 && k.cfl <= 3))
    fail("coupling.cfl", "must lie in (0, 3] (above about 3 the coupled steps grow)");
  const auto& ct = c.contact;
  if (!(ct.friction >= 0)) fail("contact.friction", "must not be negative");
  if (!(ct.period_steps >= 5))
    fail("contact.period_steps", "must be at least 5 (a shorter contact is not resolved)");
  if (!(ct.damping >= 0 && ct.damping <= 2)) fail("contact.damping", "must lie in [0, 2]");
  if (!(c.turbulence.cs >= 0)) fail("turbulence.cs", "must not be negative");
  if (!(c.turbulence.length_over_h > 0)) fail("turbulence.length_over_h", "must be positive");
}

} // namespace isph
