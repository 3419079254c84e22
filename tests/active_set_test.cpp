// The walls held at p = 0 (the PPE's active set for p >= 0 on walls, pressure_poisson.hpp). The
// pressure a step ends with must be the solution for the set it ends with: a held wall carries no
// pressure, so the corrector never applies the suction that made it held. The set is updated from
// the solution and used to flip between two sets, solve after solve (releasing and holding the
// same walls); ending on an update, the walls just held kept their negative pressure (-7 MPa on
// the floor under the dam-break toe of the scene below) and the fluid was sucked into the floor.
// (Releases judged from the clamped fluid pressures, pressure.clamp_negative, flipped the floor and
// side of the reservoir every step in the same scene at its default step: 150 walls released, then
// held again at -30 kPa, and 80 J/m of kinetic energy appeared at t = 0.17 s.) The water's energy
// in the same scene: the validation test at the end.
#include "scene_support.hpp"
#include <cstdio>
#include <gtest/gtest.h>

// The free seawall on the elastic hump (the seed paper's model 2) with the elastic soil's step
// halved (coupling.cfl = 0.5): three to five coupling iterations a step, each with its solves.
// Before the set grew only within a step, it blew up at t = 0.039 s in the reservoir (max |v|
// from 1.2 to 150 m/s in ten steps), far from hump and wall.
TEST(ActiveSet, HeldWallsCarryNoPressureAndTheDamBreakToeStaysOnTheFloor) {
  auto sim =
      testing_support::scene_simulation<2>("seawall_on_elastic_hump_2d.yaml", {"coupling.cfl=0.5"});
  const auto& P = sim->particles();
  int loaded_held_walls = 0, steps_with_held_walls = 0;
  double fastest = 0.0;
  testing_support::run_until(*sim, 0.045, [&](const isph::StepStats&) {
    int held = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (isph::is_fluid(P.phase[i])) {
        fastest = std::max(fastest, P.v[i].norm());
      } else if (P.pressure_condition[i] == isph::PressureCondition::DryWall) {
        ++held;
        loaded_held_walls += P.p[i] != 0.0;
      }
    }
    steps_with_held_walls += held > 0;
  });
  std::printf("steps with held walls %d, held walls with pressure %d, fastest water %.3f m/s\n",
              steps_with_held_walls, loaded_held_walls, fastest);
  EXPECT_EQ(loaded_held_walls, 0);
  EXPECT_GT(steps_with_held_walls, 100); // the set is in use (walls at the water line)
  // The surge's toe: sqrt(2 g H) = 2.4 m/s bounds the front's speed (H = 0.3 m); at t = 0.045 s
  // the fastest particle, at the toe, runs at about 1.2 m/s.
  EXPECT_LT(fastest, 2.4);
}

// The same scene at its own step, to t = 0.3 s (the surge runs over the floor towards the hump):
// the water's energy, kinetic plus potential, can only fall (viscosity dissipates it, the hump
// and the free wall take some; the flume's walls are fixed and do no work). Allowed: 1 J/m of
// rise, ten times the wobble of the first 0.08 s (1.4 % of the kinetic energy at 0.3 s). Labelled
// validation (55-100 s on 1 thread) and failing: +4.8 J/m at t = 0.195 s (+3.8 J/m at 0.257 s
// with the wall's own normal in the condition, before boundary_normal). Traced now: at the toe
// the floor's walls under a submerged particle are held one by one (a free-surface particle is
// always within their reach in a flow three particles thick), its pressure gradient turns
// one-sided and its 13-37 kPa push it up, to 3.7 m/s in ten steps (docs/status.md, "Weak"). Traced
// with the wall's own normal, without the fixed walls' clamp (PressurePoisson::solve), +5.8 J/m
// at 0.252 s: one particle near the floor at
// x = 0.48 m, in tension (its pressure clamped to 0 from t = 0.236 s), sinks from 2.9 to 1.2 mm
// over the floor while the walls under it are held (half a particle spacing, 5 mm, is its place),
// then takes 40-110 kPa from the wall condition and is thrown off at 9 m/s. (With walls held deep
// under the reservoir, before only walls at the water line were held: +100 J/m at 0.16-0.2 s,
// measured without the output times' step caps.)
TEST(WallConditionValidation, DamBreakWaterGainsNoEnergy) {
  auto sim = testing_support::scene_simulation<2>("seawall_on_elastic_hump_2d.yaml", {});
  const auto& P = sim->particles();
  const isph::Vec<2> g(0.0, -9.81);
  const auto energy = [&] {
    double e = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.phase[i] == isph::Phase::Water)
        e += P.m[i] * (0.5 * P.v[i].squaredNorm() - g.dot(P.x[i]));
    return e;
  };
  const double e0 = energy();
  double rise = 0.0, when = 0.0, kinetic = 0.0;
  testing_support::run_until(*sim, 0.3, [&](const isph::StepStats& s) {
    const double gain = energy() - e0;
    if (gain > rise) rise = gain, when = s.time;
    kinetic = s.kinetic_energy;
  });
  std::printf("water energy: largest rise %.2f J/m (at t = %.3f s), kinetic energy at 0.3 s %.1f "
              "J/m\n",
              rise, when, kinetic);
  EXPECT_LT(rise, 1.0);
}
