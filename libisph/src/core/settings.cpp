#include "isph/core/settings.hpp"
#include <fmt/format.h>

namespace isph {

std::string number_text(double v) {
  return fmt::format("{}", v);
}

std::string Bounds::interval() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return fmt::format("{}{}, {}{}", lo_open ? '(' : '[', number_text(lo), number_text(hi),
                       hi_open ? ')' : ']');
  if (has_lo) return fmt::format("{} {}", lo_open ? ">" : ">=", number_text(lo));
  if (has_hi) return fmt::format("{} {}", hi_open ? "<" : "<=", number_text(hi));
  return "";
}

std::string Bounds::rule(bool integer, std::string_view unit) const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string r;
  if (has_lo && has_hi && integer && !lo_open && !hi_open && hi == lo + 1)
    r = fmt::format("must be {} or {}", number_text(lo), number_text(hi));
  else if (has_lo && has_hi)
    r = "must lie in " + interval() + (unit.empty() ? "" : fmt::format(" {}", unit));
  else if (has_lo && lo == 0.0)
    r = lo_open ? "must be positive" : "must not be negative";
  else if (has_lo)
    r = fmt::format("{} {}", lo_open ? "must exceed" : "must be at least", number_text(lo));
  else if (has_hi)
    r = fmt::format("{} {}", hi_open ? "must be below" : "must be at most", number_text(hi));
  if ((has_lo && lo != 0.0 && !has_hi) || (has_hi && !has_lo))
    r += unit.empty() ? "" : fmt::format(" {}", unit);
  if (!why.empty()) r += fmt::format(" ({})", why);
  return r;
}

namespace {

using C = SimulationConfig;
using P = PressureSettings;
using T = TimeSettings;

std::vector<Setting<C>> make_table() {
  return {
      required(setting<C, &C::dim>("dimension", "", "2 or 3", within(2, 3))),
      required(setting<C, &C::dx>("dx", "m", "the particle spacing", positive())),
      setting<C, &C::h_over_dx>("h_over_dx", "", "smoothing length h = h_over_dx dx",
                                within(0.8, 2.0)),
      setting<C, &C::kernel>("kernel", "",
                             "quintic (support 3h, Eq. 30) or wendland (C2, support 2h)"),
      setting<C, &C::water, &Material::density>("materials.water.density", "kg/m^3", "rest density",
                                                positive()),
      setting<C, &C::water, &Material::viscosity>("materials.water.viscosity", "Pa s",
                                                  "dynamic viscosity", at_least(0)),
      setting<C, &C::soil, &Soil::model>(
          "materials.soil.model", "",
          "bingham (Eq. 19-21), newtonian (of `viscosity`, for tests) or elastic (Hooke, "
          "Eq. 24-26)"),
      setting<C, &C::soil, &Soil::density>("materials.soil.density", "kg/m^3",
                                           "saturated bulk density", positive()),
      setting<C, &C::soil, &Soil::viscosity>("materials.soil.viscosity", "Pa s",
                                             "post-yield viscosity mu_so (Eq. 19)", at_least(0)),
      setting<C, &C::soil, &Soil::viscosity_max>(
          "materials.soil.viscosity_max", "Pa s",
          "cap mu_smax of the Bingham viscosity (Eq. 21), at least `viscosity`"),
      setting<C, &C::soil, &Soil::cohesion>("materials.soil.cohesion", "Pa",
                                            "Mohr-Coulomb cohesion c (Eq. 20)", at_least(0)),
      setting<C, &C::soil, &Soil::friction_angle>(
          "materials.soil.friction_angle", "deg", "Mohr-Coulomb friction angle phi (Eq. 20)",
          within(0, 90, false, true, "tan(phi) is the yield stress per unit pressure")),
      setting<C, &C::soil, &Soil::elastic, &Elasticity::youngs_modulus>(
          "materials.soil.youngs_modulus", "Pa", "elastic soil: Young's modulus E (Eq. 24-26)",
          positive()),
      setting<C, &C::soil, &Soil::elastic, &Elasticity::poisson_ratio>(
          "materials.soil.poisson_ratio", "", "elastic soil: Poisson's ratio (the paper's lambda)",
          within(0, 0.5, false, true, "0.5 is incompressible")),
      setting<C, &C::soil, &Soil::elastic, &Elasticity::artificial_viscosity>(
          "materials.soil.artificial_viscosity", "",
          "elastic soil: Monaghan's artificial viscosity, linear term alpha (Eq. 39-40)",
          at_least(0)),
      setting<C, &C::soil, &Soil::elastic, &Elasticity::initial_stress>(
          "materials.soil.initial_stress", "",
          "elastic soil at t = 0: geostatic (in equilibrium with its weight and the water at "
          "rest), self_weight (its own weight only) or none (stress-free)"),
      setting<C, &C::structure, &Material::density>("materials.structure.density", "kg/m^3",
                                                    "the mass of the free structures", positive()),
      setting<C, &C::time, &T::end>("time.end", "s", "simulated end time", positive()),
      setting<C, &C::time, &T::output_interval>("time.output_interval", "s",
                                                "time between output frames", positive()),
      setting<C, &C::time, &T::cfl>("time.cfl", "", "dt <= cfl h / max|v|",
                                    within(0, 1, true, false)),
      setting<C, &C::time, &T::viscous>("time.viscous", "",
                                        "dt <= viscous rho h^2 / mu (explicit viscosity)",
                                        within(0, 0.5, true, false)),
      setting<C, &C::time, &T::force>(
          "time.force", "",
          "dt <= force sqrt(h / max|a|) (0.25, the WCSPH value, lets still "
          "water in a tank drift)",
          within(0, 1, true, false)),
      setting<C, &C::time, &T::dt_max>("time.dt_max", "s", "longest step, above time.dt_min",
                                       positive()),
      setting<C, &C::time, &T::dt_min>("time.dt_min", "s", "a step below it is a blow-up",
                                       positive()),
      setting<C, &C::time, &T::speed_limit>(
          "time.speed_limit", "",
          "a fluid particle faster than this many times sqrt(v0^2 + 2 g H) (the fastest start, "
          "and a fall from the fluid's top to the domain's floor) plus the fastest moving wall's "
          "speed is a blow-up",
          at_least(1)),
      setting<C, &C::pressure, &P::solver>(
          "pressure.solver", "",
          "the PPE's solver: cg, bicgstab (iterative), cholmod, umfpack "
          "(direct)"),
      setting<C, &C::pressure, &P::preconditioner>(
          "pressure.preconditioner", "",
          "amg (one BoomerAMG V-cycle), jacobi, ic (with cg) or ilu (with bicgstab)"),
      setting<C, &C::pressure, &P::density_error>(
          "pressure.density_error", "",
          "the iterative solve stops when the density change a step it leaves (RMS of dt^2 "
          "times the residual) is below it (docs/method.md)",
          within(0, 1, true, true, "a relative density change a step")),
      setting<C, &C::pressure, &P::max_iterations>(
          "pressure.max_iterations", "",
          "an iterative solve that reaches it without converging is a blow-up", at_least(1)),
      setting<C, &C::pressure, &P::gamma>("pressure.gamma", "",
                                          "density-invariance relaxation of the PPE (Eq. 18)",
                                          within(0, 1, false, false, "Eq. 18")),
      setting<C, &C::pressure, &P::surface_threshold>(
          "pressure.surface_threshold", "", "beta: free surface where sum_j V_j W_ij < beta",
          within(0, 1, true, true)),
      setting<C, &C::pressure, &P::gradient>(
          "pressure.gradient", "",
          "the corrector's pressure gradient: corrected (first-order consistent) or symmetric "
          "(Eq. 29)"),
      setting<C, &C::pressure, &P::divergence>(
          "pressure.divergence", "",
          "the PPE's velocity divergence: difference (Eq. 28) or split (the linear part so, the "
          "remainder in the sum form, which damps the free surface's noise; docs/method.md)"),
      setting<C, &C::pressure, &P::clamp_negative>(
          "pressure.clamp_negative", "",
          "free-surface flows: negative pressures set to 0 after the solve (not in closed "
          "domains)"),
      setting<C, &C::pressure, &P::amg_max_solves>(
          "pressure.amg_max_solves", "", "an AMG hierarchy serves at most this many solves",
          at_least(1, "1: a new AMG hierarchy every solve")),
      setting<C, &C::pressure, &P::amg_iteration_rise>(
          "pressure.amg_iteration_rise", "",
          "a new AMG hierarchy once a solve needs (1 + rise) x the first one's iterations + 1",
          at_least(0)),
      setting<C, &C::turbulence, &TurbulenceSettings::enabled>(
          "turbulence.enabled", "", "Smagorinsky's sub-particle-scale viscosity (Eq. 6)"),
      setting<C, &C::turbulence, &TurbulenceSettings::cs>(
          "turbulence.cs", "", "Smagorinsky constant (Eq. 6)", at_least(0)),
      setting<C, &C::turbulence, &TurbulenceSettings::length_over_h>(
          "turbulence.length_over_h", "", "filter width Delta / h (3: the kernel support)",
          positive()),
      setting<C, &C::turbulence, &TurbulenceSettings::wall_function>(
          "turbulence.wall_function", "", "law-of-the-wall friction on no-slip walls"),
      setting<C, &C::viscosity, &ViscositySettings::solve>(
          "viscosity.solve", "",
          "the predictor's viscous term: explicit, implicit (backward Euler), or auto (implicit "
          "where there is soil)"),
      setting<C, &C::viscosity, &ViscositySettings::tolerance>(
          "viscosity.tolerance", "", "relative residual of the implicit viscous solve",
          within(0, 1, true, true)),
      setting<C, &C::viscosity, &ViscositySettings::max_iterations>(
          "viscosity.max_iterations", "", "iterations of the implicit viscous solve", at_least(1)),
      setting<C, &C::suspension, &SuspensionSettings::enabled>(
          "suspension.enabled", "", "suspension layers between water and soil (Eq. 22-23)"),
      setting<C, &C::suspension, &SuspensionSettings::friction>(
          "suspension.friction", "", "Chezy friction coefficient C_f of the suspension layers",
          at_least(0)),
      setting<C, &C::shifting, &ShiftingSettings::enabled>(
          "shifting.enabled", "", "Fickian particle shifting (Lind et al. 2012)"),
      setting<C, &C::shifting, &ShiftingSettings::coefficient>(
          "shifting.coefficient", "", "A in the shifting's D = A h |v| dt", at_least(0)),
      setting<C, &C::shifting, &ShiftingSettings::tensile>(
          "shifting.tensile", "", "R in the anti-clustering factor 1 + R (W_ij / W(dx))^4",
          at_least(0)),
      setting<C, &C::shifting, &ShiftingSettings::max_over_dx>(
          "shifting.max_over_dx", "", "a shift is at most max_over_dx dx a step",
          within(0, 0.5, true, false)),
      setting<C, &C::coupling, &CouplingSettings::tolerance>(
          "coupling.tolerance", "",
          "elastic soil and free structures: the coupling stops when the velocity mismatch is "
          "below tolerance |g| dt",
          positive()),
      setting<C, &C::coupling, &CouplingSettings::max_iterations>(
          "coupling.max_iterations", "",
          "coupling iterations a step; beyond them a mismatch over 10 tolerances is a blow-up",
          at_least(1)),
      setting<C, &C::coupling, &CouplingSettings::relaxation>(
          "coupling.relaxation", "", "relaxation of the coupling's first iterate",
          within(0, 1, true, false)),
      setting<C, &C::coupling, &CouplingSettings::history>(
          "coupling.history", "", "iterates kept by the coupling's quasi-Newton update",
          at_least(1)),
      setting<C, &C::coupling, &CouplingSettings::cfl>(
          "coupling.cfl", "", "dt <= cfl h / c_p (c_p the elastic soil's P-wave speed)",
          within(0, 3, true, false, "above about 3 the coupled steps grow")),
      setting<C, &C::contact, &ContactSettings::friction>(
          "contact.friction", "", "Coulomb friction of the free structures' contacts", at_least(0)),
      setting<C, &C::contact, &ContactSettings::period_steps>(
          "contact.period_steps", "", "a contact's period, in time steps",
          at_least(5, "a shorter contact is not resolved")),
      setting<C, &C::contact, &ContactSettings::damping>(
          "contact.damping", "", "a contact's damping ratio (1: critical)", within(0, 2)),
      setting<C, &C::neighbours, &NeighbourSettings::reorder_every>(
          "neighbours.reorder_every", "", "Morton renumbering after this many steps",
          at_least(0, "0: never")),
  };
}

} // namespace

const std::vector<Setting<SimulationConfig>>& simulation_settings() {
  static const std::vector<Setting<SimulationConfig>> table = make_table();
  return table;
}

} // namespace isph
