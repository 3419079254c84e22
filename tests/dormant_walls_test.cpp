// Walls far from any fluid take no part in the step (Simulation: the dormant tail of the store):
// while a dam break's surge runs over the floor to the far wall, no fluid particle ever comes
// within the kernel's support of a dormant wall, the walls are woken as the water nears them, and
// the surge runs as in a run where every wall takes part (no reordering, so no partition).
#include "support.hpp"
#include <algorithm>
#include <gtest/gtest.h>

namespace {

// A dam break at dx = 0.01 m: water 0.2 m x 0.4 m in a container 1.2 m x 0.5 m; neighbours
// reordered every `reorder_every` steps (0: never).
std::unique_ptr<isph::Simulation<2>> dam_break(int reorder_every) {
  isph::LatticeCase<2> lattice(0.01);
  lattice.config().neighbours.reorder_every = reorder_every;
  lattice.container({{0, 0}, {1.2, 0.5}});
  lattice.box(isph::Region::Water, {{0, 0}, {0.2, 0.4}});
  return testing_support::simulation_of(lattice);
}

double front(const isph::Particles<2>& P) {
  double x = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (isph::is_fluid(P.phase[i])) x = std::max(x, P.x[i][0]);
  return x;
}

TEST(DormantWalls, NoFluidEverWithinTheirSupportAndTheSurgeRunsAsWithEveryWall) {
  auto sim = dam_break(isph::NeighbourSettings{}.reorder_every);
  const auto& P = sim->particles();
  const double support = sim->kernel().support();
  std::size_t first_dormant = 0, last_dormant = 0, steps = 0, violations = 0;
  testing_support::run_until(*sim, 0.4, [&](const isph::StepStats& s) {
    if (steps++ == 0) first_dormant = s.dormant;
    last_dormant = s.dormant;
    for (std::size_t w = P.size() - s.dormant; w < P.size(); ++w) {
      ASSERT_FALSE(isph::is_fluid(P.phase[w]));
      for (std::size_t i = 0; i < P.size() - s.dormant; ++i)
        violations += isph::is_fluid(P.phase[i]) && (P.x[i] - P.x[w]).norm() < support;
    }
  });
  std::printf(
      "dormant walls: %zu at the start, %zu at t = 0.4 s (of %zu particles), front %.3f m\n",
      first_dormant, last_dormant, P.size(), front(P));
  EXPECT_EQ(violations, 0u);
  EXPECT_GT(first_dormant, P.size() / 4); // most of the floor and the far wall, at the start
  EXPECT_LT(last_dormant, first_dormant); // woken as the surge reached them
  // The same scene without the partition (no reordering): the front within a particle spacing.
  auto every_wall = dam_break(0);
  testing_support::run_until(*every_wall, 0.4,
                             [&](const isph::StepStats& s) { ASSERT_EQ(s.dormant, 0u); });
  EXPECT_NEAR(front(P), front(every_wall->particles()), 0.01);
}

} // namespace
