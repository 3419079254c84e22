// The PPE's wall condition (wall_condition.hpp, pressure_poisson.hpp) against exact answers: flow
// along a wall is free, so water sliding over a floor without gravity keeps its velocity with p = 0
// everywhere. The condition stops the flow through the wall along the boundary's normal; taken from
// the wall's side (the sum of the fluid's kernel gradients around a wall particle) that normal
// tilts towards where the water is, and ahead of a film's front or behind its tail the sliding
// reads as flow into or out of the floor.
#include "isph/pressure/wall_condition.hpp"
#include "support.hpp"
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace {

// A case of water of 1e-6 Pa s without turbulence at spacing dx under `gravity`, at a CFL number of
// 0.2, for the regions the test adds.
isph::LatticeCase<2> inviscid_tank(double dx, const std::array<double, 3>& gravity) {
  isph::LatticeCase<2> lattice(dx);
  auto& c = lattice.config();
  c.gravity = gravity;
  c.water.viscosity = 1.0e-6;
  c.time.cfl = 0.2;
  c.turbulence.enabled = false;
  return lattice;
}

} // namespace

// A film 4 particles thick and 60 long slides at U = 1 m/s over the floor of a tank, without
// gravity, for 0.06 s (12 spacings): exact, uniform motion at U and p = 0. Measured with the
// wall's own normal (before boundary_normal): the floor ahead of the front pushed the tip back
// and up (its normals there at about 45 degrees): |v_y| up to 0.89 m/s, v_x down to 0.61 m/s,
// 16 kPa.
TEST(WallCondition, FilmSlidesOverTheFloorUndisturbed) {
  constexpr double U = 1.0, rho = 1000.0;
  auto lattice = inviscid_tank(0.005, {0, 0});
  lattice.domain({-0.02, -0.02}, {0.62, 0.2});
  lattice.container({{0, 0}, {0.6, 0.15}});
  lattice.box(isph::Region::Water, {{0.1, 0}, {0.4, 0.02}}, {U, 0});
  auto sim = testing_support::simulation_of(lattice);
  const auto& P = sim->particles();
  double vertical = 0.0, slowest = U, pressure = 0.0;
  testing_support::run_until(*sim, 0.06, [&](const isph::StepStats&) {
    for (std::size_t i = 0; i < P.size(); ++i) {
      pressure = std::max(pressure, std::abs(P.p[i]));
      if (P.phase[i] != isph::Phase::Water) continue;
      vertical = std::max(vertical, std::abs(P.v[i][1]));
      slowest = std::min(slowest, P.v[i][0]);
    }
  });
  std::printf("film: largest |v_y| %.4f m/s, slowest v_x %.4f m/s, largest |p| %.1f Pa\n", vertical,
              slowest, pressure);
  // Allowed: 2 % of U in each velocity component, and 2 % of the stagnation pressure rho U^2 / 2.
  EXPECT_LT(vertical, 0.02 * U);
  EXPECT_GT(slowest, 0.98 * U);
  EXPECT_LT(pressure, 0.02 * 0.5 * rho * U * U);
}

// A block of water 20 x 20 particles falls freely beside a vertical wall for 0.1 s (it starts
// 0.1 m above the floor and falls 4.9 cm): exact, every particle at v = (0, -g t) and p = 0.
// With the wall's own normal the walls at the block's top and bottom corners saw the fall as
// flow into or out of the wall (measured: |v_x| up to 0.56 m/s, |v_y + g t| 0.30 m/s, 15 kPa).
TEST(WallCondition, BlockFallsFreelyBesideAWall) {
  constexpr double g = 9.81, rho = 1000.0, end = 0.1;
  auto lattice = inviscid_tank(0.005, {0, -g});
  lattice.domain({-0.02, -0.02}, {0.32, 0.4});
  lattice.container({{0, 0}, {0.3, 0.35}});
  lattice.box(isph::Region::Water, {{0, 0.1}, {0.1, 0.2}});
  auto sim = testing_support::simulation_of(lattice);
  const auto& P = sim->particles();
  double sideways = 0.0, vertical_error = 0.0, pressure = 0.0, wall_pressure = 0.0;
  testing_support::run_until(*sim, end, [&](const isph::StepStats& s) {
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.phase[i] != isph::Phase::Water) {
        wall_pressure = std::max(wall_pressure, std::abs(P.p[i]));
        continue;
      }
      pressure = std::max(pressure, std::abs(P.p[i]));
      sideways = std::max(sideways, std::abs(P.v[i][0]));
      vertical_error = std::max(vertical_error, std::abs(P.v[i][1] + g * s.time));
    }
  });
  std::printf("falling block: largest |v_x| %.4f m/s, largest |v_y + g t| %.4f m/s, largest |p| "
              "%.1f Pa (water), %.1f Pa (walls)\n",
              sideways, vertical_error, pressure, wall_pressure);
  // Allowed: 2 % of the final speed g t in each component; the water's pressure, 2 % of the
  // hydrostatic pressure of the block's height at rest (rho g 0.1 m). The walls' own pressures
  // are not held to p = 0: along the wall the condition extrapolates with the predictor's
  // acceleration (hydrostatically, as Adami et al. 2012), which is right for water at rest on a
  // wall and not for water falling past it, so the walls below the block's lower corner carry up
  // to 98 Pa (rho g times the kernel support, 147 Pa, bounds it); they act on the water only
  // through its pressure gradient, which the velocities measure.
  EXPECT_LT(sideways, 0.02 * g * end);
  EXPECT_LT(vertical_error, 0.02 * g * end);
  EXPECT_LT(pressure, 0.02 * rho * g * 0.1);
}

namespace {

// Water at rest 0.1 m deep in a tank 0.2 m wide, after one step (so that the free surface is
// flagged): the wall condition's pieces (wall_condition.hpp) against exact answers.
std::unique_ptr<isph::Simulation<2>> still_tank() {
  auto lattice = inviscid_tank(0.01, {0, -9.81});
  lattice.domain({-0.05, -0.05}, {0.25, 0.3});
  lattice.container({{0, 0}, {0.2, 0.25}});
  lattice.box(isph::Region::Water, {{0, 0}, {0.2, 0.1}});
  auto sim = testing_support::simulation_of(lattice);
  testing_support::run_until(*sim, 1e-4);
  return sim;
}

// The particle of `phase` nearest to x.
std::size_t nearest(const isph::Particles<2>& P, isph::Phase phase, const isph::Vec<2>& x) {
  std::size_t best = 0;
  double d = 1e300;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == phase && (P.x[i] - x).norm() < d) d = (P.x[i] - x).norm(), best = i;
  return best;
}

} // namespace

// Seen from the fluid the boundary's normal is the geometry's: vertical over a flat floor, on the
// diagonal in the tank's corner (both exact by the lattice's symmetry; one body, the tank).
TEST(WallCondition, BoundaryNormalIsTheGeometrysFromTheFluid) {
  auto sim = still_tank();
  const auto c = sim->context();
  const auto& P = sim->particles();
  isph::Vec<2> n = isph::Vec<2>::Zero();
  EXPECT_TRUE(isph::boundary_normal(c, nearest(P, isph::Phase::Water, {0.105, 0.005}), n));
  EXPECT_NEAR(n[0], 0.0, 1e-3);
  EXPECT_NEAR(n[1], 1.0, 1e-6);
  EXPECT_TRUE(isph::boundary_normal(c, nearest(P, isph::Phase::Water, {0.005, 0.005}), n));
  EXPECT_NEAR(n[0], std::sqrt(0.5), 1e-3);
  EXPECT_NEAR(n[1], std::sqrt(0.5), 1e-3);
  // Deep in the water there is no boundary: the normal is left as it was, and no body is seen.
  n = isph::Vec<2>(3.0, 4.0);
  EXPECT_FALSE(isph::boundary_normal(c, nearest(P, isph::Phase::Water, {0.105, 0.055}), n));
  EXPECT_EQ(n, isph::Vec<2>(3.0, 4.0));
}

// At rest the predictor's velocity is v* = g dt, and a wall row's target is the hydrostatic
// extrapolation of Adami et al. (2012), rho g . (x_w - x_f), whatever the normal (its normal and
// tangential parts add up to it): for every fluid neighbour of a floor and a side wall particle.
TEST(WallCondition, WallTargetAtRestIsHydrostatic) {
  auto sim = still_tank();
  const auto c = sim->context();
  auto& P = sim->particles();
  const double dt = 1e-3, rho = 1000.0;
  const isph::Vec<2> g(0.0, -9.81);
  std::vector<isph::Vec<2>> v_star(P.size(), isph::Vec<2>::Zero());
  std::vector<isph::Vec<2>> normal(P.size(), isph::Vec<2>::Zero());
  std::vector<std::uint8_t> one_body(P.size(), 0);
  for (std::size_t i = 0; i < P.size(); ++i) { // at rest: v = 0, v* = g dt
    P.v[i] = isph::Vec<2>::Zero();
    if (!isph::is_fluid(P.phase[i])) continue;
    v_star[i] = dt * g;
    one_body[i] = isph::boundary_normal(c, i, normal[i]);
  }
  int pairs = 0;
  for (const isph::Vec<2>& at : {isph::Vec<2>(0.1, -0.005), isph::Vec<2>(-0.005, 0.05)}) {
    const std::size_t w = nearest(P, isph::Phase::Wall, at);
    normal[w] = at[1] < 0.0 ? isph::Vec<2>(0.0, 1.0) : isph::Vec<2>(1.0, 0.0);
    c.for_each_pair(w, [&](const isph::Pair<2>& q) {
      if (!isph::is_fluid(P.phase[q.j])) return;
      EXPECT_NEAR(isph::wall_target(c, v_star, normal, one_body, w, q, dt), rho * g.dot(q.rij),
                  1e-9);
      ++pairs;
    });
  }
  EXPECT_GT(pairs, 10);
}

// The water line: a side wall particle level with the surface row (its nearest water particle is
// on the free surface) is at it; a floor particle under 0.1 m of water and a side wall particle
// half-way down are not.
TEST(WallCondition, AtTheWaterLineWhereTheSurfaceTouchesTheWall) {
  auto sim = still_tank();
  const auto c = sim->context();
  const auto& P = sim->particles();
  EXPECT_EQ(P.pressure_condition[nearest(P, isph::Phase::Water, {0.005, 0.095})],
            isph::PressureCondition::FreeSurface);
  EXPECT_TRUE(isph::at_water_line(c, nearest(P, isph::Phase::Wall, {-0.005, 0.095})));
  EXPECT_FALSE(isph::at_water_line(c, nearest(P, isph::Phase::Wall, {0.1, -0.005})));
  EXPECT_FALSE(isph::at_water_line(c, nearest(P, isph::Phase::Wall, {-0.005, 0.045})));
}
