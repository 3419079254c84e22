// Walls far from any fluid take no part in the step (Simulation: the dormant tail of the store):
// while a dam break's surge runs over the floor to the far wall, no fluid particle ever comes
// within the kernel's support of a dormant wall, the walls are woken as the water nears them, and
// the surge runs as in a run where every wall takes part (no reordering, so no partition).
#include "support.hpp"
#include <algorithm>
#include <gtest/gtest.h>

namespace {

const char* kDamBreak = R"(
dimension: 2
dx: 0.01
bodies:
  - {kind: container, inner: {lo: [0, 0], hi: [1.2, 0.5]}}
  - {kind: water, box: {lo: [0, 0], hi: [0.2, 0.4]}}
time: {end: 1, output_interval: 1}
)";

double front(const isph::Particles<2>& P) {
  double x = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (isph::is_fluid(P.phase[i])) x = std::max(x, P.x[i][0]);
  return x;
}

TEST(DormantWalls, NoFluidEverWithinTheirSupportAndTheSurgeRunsAsWithEveryWall) {
  auto sim = testing_support::make_simulation<2>(kDamBreak);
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
  auto every_wall = testing_support::make_simulation<2>(kDamBreak, {"neighbours.reorder_every=0"});
  testing_support::run_until(*every_wall, 0.4,
                             [&](const isph::StepStats& s) { ASSERT_EQ(s.dormant, 0u); });
  EXPECT_NEAR(front(P), front(every_wall->particles()), 0.01);
}

} // namespace
