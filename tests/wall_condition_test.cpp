// The PPE's wall condition (pressure_poisson.hpp) against exact answers: flow along a wall is
// free, so water sliding over a floor without gravity keeps its velocity with p = 0 everywhere.
// The condition stops the flow through the wall along the boundary's normal; taken from the
// wall's side (the sum of the fluid's kernel gradients around a wall particle) that normal tilts
// towards where the water is, and ahead of a film's front or behind its tail the sliding reads
// as flow into or out of the floor.
#include "support.hpp"
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

// A film 4 particles thick and 60 long slides at U = 1 m/s over the floor of a tank, without
// gravity, for 0.06 s (12 spacings): exact, uniform motion at U and p = 0. Measured with the
// wall's own normal (before boundary_normal): the floor ahead of the front pushed the tip back
// and up (its normals there at about 45 degrees): |v_y| up to 0.89 m/s, v_x down to 0.61 m/s,
// 16 kPa.
TEST(WallCondition, FilmSlidesOverTheFloorUndisturbed) {
  const char* yaml = R"(
dimension: 2
dx: 0.005
gravity: [0, 0]
domain: {lo: [-0.02, -0.02], hi: [0.62, 0.2]}
materials:
  water: {density: 1000, viscosity: 1.0e-6}
bodies:
  - {kind: container, inner: {lo: [0, 0], hi: [0.6, 0.15]}, open_top: true}
  - {kind: water, box: {lo: [0.1, 0], hi: [0.4, 0.02]}, velocity: [1, 0]}
time: {end: 0.06, output_interval: 1, cfl: 0.2}
turbulence: {enabled: false}
)";
  constexpr double U = 1.0, rho = 1000.0;
  auto sim = testing_support::make_simulation<2>(yaml);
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
  const char* yaml = R"(
dimension: 2
dx: 0.005
gravity: [0, -9.81]
domain: {lo: [-0.02, -0.02], hi: [0.32, 0.4]}
materials:
  water: {density: 1000, viscosity: 1.0e-6}
bodies:
  - {kind: container, inner: {lo: [0, 0], hi: [0.3, 0.35]}, open_top: true}
  - {kind: water, box: {lo: [0, 0.1], hi: [0.1, 0.2]}}
time: {end: 0.1, output_interval: 1, cfl: 0.2}
turbulence: {enabled: false}
)";
  constexpr double g = 9.81, rho = 1000.0, end = 0.1;
  auto sim = testing_support::make_simulation<2>(yaml);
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
