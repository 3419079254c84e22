// Rigid structures free to move (rigid.hpp, `motion: free`), coupled to the water like the
// elastic soil (couple_to_water). A box of half the water's density floats with
// half its height under the water line (Archimedes): released at that draft in a tank, it heaves
// about it. It is twice as wide as high, so that floating level is stable (metacentric height
// b^2 / (12 d) - (h - d) / 2 > 0 needs b > 1.22 h at this density; a square would roll over). The
// water line is where the water's hydrostatic pressure, fitted away from the box, extrapolates to
// zero (the free surface is held at p = 0 on its top row of particles, dx/2 below the seeded top:
// hydrostatic_test.cpp).
#include "support.hpp"
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

/// The water line: where the pressure of the water particles off the free surface that `keep`
/// accepts, fitted linearly along the vertical axis (the last), extrapolates to zero.
template <int D, class Keep>
double water_line(const isph::Particles<D>& P, Keep keep) {
  double sz = 0, sp = 0, szz = 0, szp = 0;
  int n = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != isph::Phase::Water ||
        P.pressure_condition[i] != isph::PressureCondition::Solved || !keep(P.x[i]))
      continue;
    const double z = P.x[i][D - 1], p = P.p[i];
    sz += z, sp += p, szz += z * z, szp += z * p, ++n;
  }
  const double b = (n * szp - sz * sp) / (n * szz - sz * sz), a = (sp - b * sz) / n;
  return -a / b;
}

// A box 0.2 m x 0.1 m of density 500 free in water 0.3 m deep in a tank 0.8 m wide.
std::unique_ptr<isph::Simulation<2>> light_box() {
  isph::LatticeCase<2> lattice(0.01);
  lattice.config().structure.density = 500;
  lattice.domain({-0.05, -0.05}, {0.85, 0.7});
  lattice.free_structure({{0.3, 0.25}, {0.5, 0.35}});
  lattice.container({{0, 0}, {0.8, 0.6}});
  lattice.box(isph::Region::Water, {{0, 0}, {0.8, 0.3}});
  return testing_support::simulation_of(lattice);
}

TEST(RigidBody, LightBoxFloatsAtHalfItsHeight) {
  const double height = 0.1, width = 0.2;
  auto sim = light_box();
  const auto& body = sim->rigid_bodies();
  ASSERT_EQ(body.count(), 1u);
  EXPECT_NEAR(body.mass(0), 500 * height * width, 1e-9); // 10 kg/m
  double centre = 0.0, level = 0.0, weight = 0.0, heave = 0.0, roll = 0.0;
  testing_support::run_until(*sim, 1.0, [&](const isph::StepStats& s) {
    level +=
        water_line(sim->particles(), [](const auto& x) { return std::abs(x[0] - 0.4) >= 0.2; }) *
        s.dt;
    centre += body.centre(0)[1] * s.dt;
    weight += s.dt;
    heave = std::max(heave, std::abs(body.linear_velocity(0)[1]));
    const auto& R = body.rotation(0);
    roll = std::max(roll, std::abs(std::atan2(R(1, 0), R(0, 0))));
  });
  centre /= weight, level /= weight;
  const double draft = level - (centre - 0.5 * height);
  fmt::print("floating box: mean draft {:.4f} m (half its height {:.4f}), water line {:.4f} m, "
             "largest heave speed {:.3f} m/s, horizontal drift {:.1e} m, largest roll {:.1e} "
             "rad\n",
             draft, 0.5 * height, level, heave, body.centre(0)[0] - 0.4, roll);
  testing_support::write_checks("floating_box", "a 500 kg/m^3 box floating in a tank (2D)",
                                {{"draft [m]", 0.5 * height, draft}});
  EXPECT_NEAR(draft / (0.5 * height), 1.0, 0.03);
  EXPECT_NEAR(body.centre(0)[0], 0.4, 1e-3); // symmetric: no sideways drift
  EXPECT_LT(roll, 0.01);
}

} // namespace

// The water's force on a fixed wall of a still tank (the right wall made a structure): the
// hydrostatic thrust rho g H^2 / 2 per unit width, H from the fitted water line as above.
TEST(RigidBody, ForceOnAFixedWallIsTheHydrostaticThrust) {
  isph::LatticeCase<2> lattice(0.01);
  lattice.domain({-0.05, -0.05}, {0.6, 0.7});
  lattice.box(isph::Region::Structure, {{0.5, -0.03}, {0.53, 0.6}});
  lattice.container({{0, 0}, {0.5, 0.6}});
  lattice.box(isph::Region::Water, {{0, 0}, {0.5, 0.3}});
  const double rho_g = 1000 * 9.81;
  auto sim = testing_support::simulation_of(lattice);
  double force = 0.0, level = 0.0, weight = 0.0;
  testing_support::run_until(*sim, 0.5, [&](const isph::StepStats& s) {
    if (s.time < 0.2) return; // settled
    level += water_line(sim->particles(), [](const auto&) { return true; }) * s.dt;
    force += sim->body_force(0)[0] * s.dt;
    weight += s.dt;
  });
  force /= weight, level /= weight;
  const double thrust = 0.5 * rho_g * level * level;
  fmt::print("force on a fixed wall: {:.2f} N/m (rho g H^2 / 2 = {:.2f} with H = {:.4f} m)\n",
             force, thrust, level);
  testing_support::write_checks("wall_thrust", "water's force on a fixed wall of a still tank (2D)",
                                {{"force [N/m]", thrust, force}});
  EXPECT_NEAR(force / thrust, 1.0, 0.02);
}

// The same in 3D at a coarse dx (the 6 degrees of freedom: inertia tensor, Rodrigues rotations):
// a slab 0.2 x 0.2 x 0.1 m of 500 kg/m^3 floats level at half its height. Labelled validation
// (200-240 s on 1 thread). Measured at dx = 0.02, five particles over the slab's height: mean
// draft -2.4 % with the fluid-side wall normal (+2.7 % with the wall's own), tilt under 1e-6 rad.
// The slab heaves by +-1.9 cm with a period of 0.82 s (it starts 1.2 cm
// above its equilibrium: the free surface's p = 0 sits at the surface particles' centres, a
// fitted water line 1.2 cm under the seeded one), so the 1 s mean depends on its last 0.2 s:
// two versions of the wall active set with nearly the same trajectory to t = 0.8 s measured +1.4
// and +6.0 %.
TEST(RigidBodyValidation, LightSlabFloatsAtHalfItsHeight3D) {
  isph::LatticeCase<3> lattice(0.02);
  lattice.config().structure.density = 500;
  lattice.domain({-0.08, -0.08, -0.08}, {0.68, 0.68, 0.6});
  lattice.free_structure({{0.2, 0.2, 0.1}, {0.4, 0.4, 0.2}});
  lattice.container({{0, 0, 0}, {0.6, 0.6, 0.5}});
  lattice.box(isph::Region::Water, {{0, 0, 0}, {0.6, 0.6, 0.15}});
  const double height = 0.1;
  auto sim = testing_support::simulation_of(lattice);
  const auto& body = sim->rigid_bodies();
  ASSERT_EQ(body.count(), 1u);
  EXPECT_NEAR(body.mass(0), 500 * 0.2 * 0.2 * height, 1e-9);
  double centre = 0.0, level = 0.0, weight = 0.0, tilt = 0.0;
  testing_support::run_until(*sim, 1.0, [&](const isph::StepStats& s) {
    const auto beside = [](const auto& x) {
      return std::max(std::abs(x[0] - 0.3), std::abs(x[1] - 0.3)) >= 0.15;
    };
    level += water_line(sim->particles(), beside) * s.dt;
    centre += body.centre(0)[2] * s.dt;
    weight += s.dt;
    tilt = std::max(tilt, std::acos(std::min(1.0, body.rotation(0)(2, 2))));
  });
  centre /= weight, level /= weight;
  const double draft = level - (centre - 0.5 * height);
  fmt::print("floating slab 3D: mean draft {:.4f} m (half its height {:.4f}), water line {:.4f} m, "
             "largest tilt {:.1e} rad\n",
             draft, 0.5 * height, level, tilt);
  testing_support::write_checks("floating_slab_3d",
                                "a 500 kg/m^3 slab 0.2 x 0.2 x 0.1 m floating in a tank (3D, dx = "
                                "0.02)",
                                {{"draft [m]", 0.5 * height, draft}});
  EXPECT_NEAR(draft / (0.5 * height), 1.0, 0.03);
  EXPECT_LT(tilt, 0.01);
}

namespace {

/// A box of 2800 kg/m^3 (0.1 m square) standing on the floor of a tank under 0.35 m of water.
// A box 0.1 m square of the structures' density (2800) free in water 0.35 m deep in a tank
// 0.6 m wide, its bottom `bottom` above the floor.
std::unique_ptr<isph::Simulation<2>> heavy_box(double bottom) {
  isph::LatticeCase<2> lattice(0.01);
  lattice.domain({-0.05, -0.05}, {0.65, 0.6});
  lattice.free_structure({{0.25, bottom}, {0.35, bottom + 0.1}});
  lattice.container({{0, 0}, {0.6, 0.5}});
  lattice.box(isph::Region::Water, {{0, 0}, {0.6, 0.35}});
  return testing_support::simulation_of(lattice);
}

} // namespace

// A box of the paper's 2800 kg/m^3 standing on the floor of a water tank (no water under it, so
// the water on top presses it down) stays at rest on the floor (contact.hpp): its overlap with the
// floor is the contact law's, load / (m omega^2), omega = 2 pi / (10 contact steps), the load its
// weight and the water's pressure on its top face; no jitter.
TEST(RigidBody, HeavyBoxStandsStillOnTheFloor) {
  auto sim = heavy_box(0.0);
  const auto& body = sim->rigid_bodies();
  const double m = body.mass(0), g = 9.81;
  double overlap = 0.0, weight = 0.0, load = 0.0, speed = 0.0;
  testing_support::run_until(*sim, 0.5, [&](const isph::StepStats& s) {
    if (s.time < 0.1) return; // settled onto its contacts
    speed = std::max(speed, body.linear_velocity(0).norm());
    overlap -= (body.centre(0)[1] - 0.05) * s.dt;
    load += (m * g - sim->body_force(0)[1]) * s.dt;
    weight += s.dt;
  });
  overlap /= weight, load /= weight;
  const double contact_dt = 0.05 * std::sqrt(0.01 / g); // time.force sqrt(h / g)
  const double omega = 2 * M_PI / (10 * contact_dt);
  const double expected = load / (m * omega * omega);
  fmt::print("heavy box on the floor: overlap {:.3e} m (contact law {:.3e} m under {:.1f} N/m), "
             "largest speed after 0.1 s {:.1e} m/s\n",
             overlap, expected, load, speed);
  EXPECT_NEAR(overlap / expected, 1.0, 0.05);
  EXPECT_LT(overlap, 0.02 * 0.01); // under 2 % of dx
  EXPECT_LT(speed, 1e-3);
}

// The same box released 0.03 m above the floor sinks, lands at about half a metre a second and
// comes to rest on the floor: no deeper than the floor's particle roughness (a particle nested
// between two floor particles sits 0.134 dx low), at rest with under 10 % of its landing speed. It
// does not rest as still as the box placed on the floor: a few water particles stay trapped under
// it and rattle (docs/method.md, "Structures": weak points).
TEST(RigidBody, HeavyBoxSinksAndComesToRestOnTheFloor) {
  auto sim = heavy_box(0.03);
  const auto& body = sim->rigid_bodies();
  ASSERT_EQ(body.count(), 1u);
  EXPECT_NEAR(body.mass(0), 2800 * 0.1 * 0.1, 1e-9);
  double lowest = 1e9, landed = -1.0, landing_speed = 0.0, rest_speed = 0.0;
  testing_support::run_until(*sim, 0.6, [&](const isph::StepStats& s) {
    const double bottom = body.centre(0)[1] - 0.05; // the box's bottom face; the floor's is 0
    lowest = std::min(lowest, bottom);
    landing_speed = std::max(landing_speed, body.linear_velocity(0).norm());
    if (landed < 0 && bottom < 1e-3) landed = s.time;
    if (s.time >= 0.4) rest_speed = std::max(rest_speed, body.linear_velocity(0).norm());
  });
  fmt::print("heavy box released above the floor: landed at t = {:.3f} s at {:.3f} m/s, deepest "
             "bottom {:.2e} m, largest speed at rest (t >= 0.4 s) {:.1e} m/s, x {:.4f} m\n",
             landed, landing_speed, lowest, rest_speed, body.centre(0)[0]);
  EXPECT_GT(landed, 0.0);
  EXPECT_GT(lowest, -0.2 * 0.01);
  EXPECT_LT(body.centre(0)[1] - 0.05, 0.1 * 0.01); // on the floor at the end
  EXPECT_LT(rest_speed, 0.1 * landing_speed);
}

// Without gravity and without walls, a box moving through a blob of water (free surface all
// round) hands its momentum to the water through the pair forces, and the total momentum of box
// and water stays what it was to round-off: the water's pressure load on the body (water_load) and
// its viscous force (viscous_reaction) are the reactions of what the body does to the water. With
// the paper's symmetric pressure gradient; the default kernel-corrected one is not pairwise
// momentum-conserving (measured here: 13 % of the momentum drifts in 0.5 s; docs/method.md,
// "Structures").
TEST(RigidBody, MomentumOfBoxAndWaterIsConserved) {
  isph::LatticeCase<2> lattice(0.01);
  auto& c = lattice.config();
  c.gravity = {0, 0, 0};
  c.structure.density = 1000;
  c.time.dt_max = 2e-3;
  c.pressure.gradient = isph::PressureGradient::Symmetric;
  lattice.domain({-0.5, -0.5}, {1.0, 0.8});
  lattice.free_structure({{0.15, 0.1}, {0.25, 0.2}}, {0.2, 0});
  lattice.box(isph::Region::Water, {{0, 0}, {0.5, 0.3}});
  auto sim = testing_support::simulation_of(lattice);
  const auto& body = sim->rigid_bodies();
  ASSERT_EQ(body.count(), 1u);
  const auto momentum = [&] {
    isph::Vec<2> p = body.mass(0) * body.linear_velocity(0);
    const auto& P = sim->particles();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.phase[i] == isph::Phase::Water) p += P.m[i] * P.v[i];
    return p;
  };
  const isph::Vec<2> p0 = momentum();
  EXPECT_NEAR(p0[0], 10 * 0.2, 1e-9); // the box's 10 kg/m at 0.2 m/s
  double drift = 0.0;
  testing_support::run_until(*sim, 0.5, [&](const isph::StepStats&) {
    drift = std::max(drift, (momentum() - p0).norm());
  });
  fmt::print("box through water: box speed {:.4f} -> {:.4f} m/s, largest momentum drift {:.2e} "
             "of {:.2f} kg m/s per m\n",
             0.2, body.linear_velocity(0)[0], drift, p0.norm());
  EXPECT_LT(body.linear_velocity(0)[0], 0.19); // it did hand momentum over
  EXPECT_LT(drift / p0.norm(), 1e-9);
}
