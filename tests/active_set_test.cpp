// The walls held at p = 0 (the PPE's active set for p >= 0 on walls, pressure_poisson.hpp). The
// pressure a step ends with must be the solution for the set it ends with: a held wall carries no
// pressure, so the corrector never applies the suction that made it held. The set is updated from
// the solution and used to flip between two sets, solve after solve (releasing and holding the
// same walls); ending on an update, the walls just held kept their negative pressure (-7 MPa on
// the floor under the dam-break toe of the scene below) and the fluid was sucked into the floor.
// (Releases judged from the clamped fluid pressures, pressure.clamp_negative, flipped the floor and
// side of the reservoir every step in the same scene at its default step: 150 walls released, then
// held again at -30 kPa, and 80 J/m of kinetic energy appeared at t = 0.17 s. Not tested here: the
// water's energy still rises by up to 100 J/m at 0.16-0.2 s in some runs of it, README "Weak".)
#include "support.hpp"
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
      } else if (P.surface[i]) {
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
