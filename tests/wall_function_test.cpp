// The wall shear stress the fluid feels on a no-slip floor (viscous_acceleration() against the
// walls, wall_viscosity()): over a periodic floor, with the velocity profile of the law of the wall
// u(y) = u* y+ in the viscous sublayer and (u* / kappa) ln(E y+) above it, the fluid's total
// viscous force per unit length of floor must be rho u*^2, and the walls' reaction
// (viscous_reaction()) its opposite. Fluid-fluid pairs cancel in the total (Morris's coupling is
// symmetric), so the sum is the walls' alone.
#include "isph/viscosity/viscosity.hpp"
#include "support.hpp"
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

struct FloorStress {
  double fluid, walls; ///< the viscous force on the fluid and on the walls over rho u*^2 L
};

FloorStress floor_stress(double dx, double h_over_dx, double u_star) {
  const double L = 40 * dx, depth = 20 * dx, nu = 1e-6, rho = 1000, kappa = 0.41, E = 9.8;
  isph::LatticeCase<2> lattice(dx);
  auto& c = lattice.config();
  c.h_over_dx = h_over_dx;
  c.gravity = {0, 0, 0};
  c.periodic = {true, false, false};
  c.water.viscosity = rho * nu;
  lattice.domain({0, -4 * dx}, {L, depth + 4 * dx});
  lattice.box(isph::Region::Wall, {{0, -4 * dx}, {L, 0}});
  lattice.box(isph::Region::Water, {{0, 0}, {L, depth}});
  auto sim = testing_support::simulation_of(lattice);
  const auto ctx = sim->context();
  auto& P = sim->particles();
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool water = P.phase[i] == isph::Phase::Water;
    P.mu[i] = water ? rho * nu : 0.0;
    P.mu_t[i] = 0.0;
    if (!water) continue;
    const double y_plus = P.x[i][1] * u_star / nu;
    P.v[i] = {u_star * (y_plus <= 11.225 ? y_plus : std::log(E * y_plus) / kappa), 0.0};
  }
  const auto wall_v = isph::wall_velocities(ctx);
  double fluid = 0.0, walls = 0.0, drag = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] == isph::Phase::Water)
      fluid += P.m[i] * isph::viscous_acceleration(ctx, wall_v.no_slip, i, true, dx)[0];
    else
      walls += isph::viscous_reaction(ctx, wall_v.no_slip, i, true, dx, drag)[0];
  }
  const double expected = rho * u_star * u_star * L;
  return {-fluid / expected, walls / expected};
}

void expect_law_of_the_wall_stress(double u_star) {
  for (const double dx : {0.02, 0.01, 0.005})
    for (const double h_over_dx : {1.0, 1.3}) {
      const FloorStress s = floor_stress(dx, h_over_dx, u_star);
      fmt::print("u* = {} m/s, dx = {} m, h = {} dx: stress on the fluid {:.4f}, on the walls "
                 "{:.4f} rho u*^2\n",
                 u_star, dx, h_over_dx, s.fluid, s.walls);
      EXPECT_NEAR(s.fluid, 1.0, 0.02) << dx << " " << h_over_dx;
      EXPECT_NEAR(s.walls, s.fluid, 1e-9) << dx << " " << h_over_dx;
    }
}

// u* = 0.05 m/s puts the first layer at y+ = 125-500: the log law's stress, through the wall
// viscosity rho u*^2 y / u_t.
TEST(WallFunction, LogLayerFeelsTheLawOfTheWallStress) {
  expect_law_of_the_wall_stress(0.05);
}

// u* = 1e-4 m/s keeps the kernel's reach in the viscous sublayer (y+ < 8): the constitutive
// viscosity's mu du/dy at the wall, which the Morris operator with the no-slip ghosts resolves.
TEST(WallFunction, ViscousSublayerFeelsTheConstitutiveStress) {
  expect_law_of_the_wall_stress(1e-4);
}

} // namespace
