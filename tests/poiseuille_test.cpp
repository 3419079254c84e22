// Plane Poiseuille flow in a periodic channel (Morris et al. 1997): walls at y = 0 and y = L,
// body force F along x; the steady profile u(y) = F y (L - y) / (2 nu) must be reproduced within
// 2 % of u_max at every particle.
#include "isph/io/probes.hpp"
#include "support.hpp"
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

double poiseuille_error(double h_over_dx, const std::string& kernel,
                        const std::string& solve = "explicit") {
  const double L = 1e-3, nu = 1e-6, F = 1e-4, dx = L / 20;
  const double umax = F * L * L / (8 * nu);
  isph::LatticeCase<2> lattice(dx);
  auto& c = lattice.config();
  c.h_over_dx = h_over_dx;
  c.kernel = *isph::from_word<isph::KernelType>(kernel);
  c.gravity = {F, 0, 0};
  c.periodic = {true, false, false};
  c.water.viscosity = 1000 * nu;
  c.turbulence.enabled = false;
  c.viscosity.solve = *isph::from_word<isph::ViscousSolve>(solve);
  lattice.domain({0, -4 * dx}, {L, L + 4 * dx});
  lattice.box(isph::Region::Wall, {{0, -4 * dx}, {L, 0}});
  lattice.box(isph::Region::Wall, {{0, L}, {L, L + 4 * dx}});
  lattice.box(isph::Region::Water, {{0, 0}, {L, L}});
  auto sim = testing_support::simulation_of(lattice);
  testing_support::run_until(*sim, 1.0);
  const auto& P = sim->particles();
  double worst = 0.0;
  auto csv =
      testing_support::result_csv(fmt::format("poiseuille_{}_h{}_{}.csv", kernel, h_over_dx, solve),
                                  "plane Poiseuille, t = 1 s; u_exact = F y (L - y) / (2 nu)");
  csv << "y,u_sim,u_exact\n";
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != isph::Phase::Water) continue;
    const double y = P.x[i][1];
    const double exact = F * y * (L - y) / (2 * nu);
    worst = std::max(worst, std::abs(P.v[i][0] - exact) / umax);
    worst = std::max(worst, std::abs(P.v[i][1]) / umax);
    csv << y << "," << P.v[i][0] << "," << exact << "\n";
  }
  fmt::print("Poiseuille ({}, h = {} dx, {} viscosity): worst error {:.3f} % of u_max\n", kernel,
             h_over_dx, solve, 100 * worst);
  // Velocity probes (probes.hpp) across the channel, the walls' surfaces included, against the
  // exact profile. Linear moving least squares leaves the profile's curvature: an error of
  // |u''| m2 / 2, m2 the weighted mean of (y_j - y)^2 over the support, that is 4 m2 / L^2 of
  // u_max; m2 stays below 3 h^2 (the support's radius is at most 3h, and a fit at a wall's
  // surface is one-sided), so the bound is 12 (h / L)^2 u_max: 3 % at h = L / 20, 12 % at L / 10.
  isph::ProbeSettings probes;
  for (const double y : {0.0, 0.25, 0.5, 0.75, 1.0})
    probes.velocity.push_back({fmt::format("u{}", y), {0.5 * L, y * L, 0.0}});
  const std::vector<double> u = isph::Probes<2>(probes, sim->config()).measure(sim->context());
  for (std::size_t k = 0; k < probes.velocity.size(); ++k) {
    const double y = probes.velocity[k].at[1];
    const double exact = F * y * (L - y) / (2 * nu);
    fmt::print("  velocity probe at y = {:.2f} L: {:.4g} m/s, exact {:.4g} ({:+.2f} % of u_max)\n",
               y / L, u[2 * k], exact, 100 * (u[2 * k] - exact) / umax);
    EXPECT_NEAR(u[2 * k], exact, 12.0 * std::pow(h_over_dx * dx / L, 2) * umax) << y;
    EXPECT_NEAR(u[2 * k + 1], 0.0, 0.01 * umax) << y;
  }
  return worst;
}

TEST(Poiseuille, QuinticSteadyProfile) {
  EXPECT_LT(poiseuille_error(1.0, "quintic"), 0.02);
}
// The backward-Euler predictor (implicit_viscosity.hpp, used with soil) on the same flow.
TEST(Poiseuille, QuinticImplicitViscosity) {
  EXPECT_LT(poiseuille_error(1.0, "quintic", "implicit"), 0.02);
}
TEST(Poiseuille, WendlandSteadyProfile) {
  EXPECT_LT(poiseuille_error(2.0, "wendland"), 0.02);
}

} // namespace
