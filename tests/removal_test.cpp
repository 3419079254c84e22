// Fluid that leaves the domain through its open top is removed and counted (Simulation::
// remove_escaped), as DualSPHysics excludes particles: a jet shot up out of an open tank goes
// particle by particle, the run goes on, the fluid's mass plus the removed mass stays the
// initial mass, and a checkpoint taken after the removal restarts the same run.
#include "isph/core/state_archive.hpp"
#include "support.hpp"
#include <gtest/gtest.h>

namespace {

// 50 particles of water shot up at 6 m/s out of a tank 0.2 m wide and 0.2 m deep, its domain's
// top 0.3 m above the floor (a free flight would rise 1.8 m).
std::unique_ptr<isph::Simulation<2>> jet() {
  isph::LatticeCase<2> lattice(0.01);
  lattice.domain({-0.05, -0.05}, {0.25, 0.3});
  lattice.container({{0, 0}, {0.2, 0.2}});
  lattice.box(isph::Region::Water, {{0.05, 0.0}, {0.15, 0.05}}, {0, 6});
  return testing_support::simulation_of(lattice);
}

TEST(Removal, WaterLeavingThroughTheOpenTopIsRemovedAndCounted) {
  auto sim = jet();
  const std::size_t n0 = sim->particles().size();
  const double mass0 = 50 * 1000.0 * 0.01 * 0.01;
  isph::StepStats last;
  testing_support::run_until(*sim, 0.15, [&](const isph::StepStats& s) {
    EXPECT_NEAR(s.total_mass + s.removed_mass, mass0, 1e-12 * mass0) << s.step;
    EXPECT_EQ(sim->particles().size() + s.removed_particles, n0) << s.step;
    last = s;
  });
  EXPECT_EQ(last.removed_particles, 50u); // all of it, at 4.5 m/s and more at the top
  EXPECT_EQ(sim->removed_particles(), 50u);
  EXPECT_NEAR(last.removed_mass, mass0, 1e-12 * mass0);
}

TEST(Removal, ACheckpointAfterARemovalRestartsTheSameRun) {
  auto first = jet();
  while (first->removed_particles() == 0)
    first->step();
  ASSERT_LT(first->removed_particles(), 50u); // the first row of the jet, not all of it
  isph::StateWriter w;
  first->save(w);
  auto second = jet();
  isph::StateReader r(w.bytes(), "test");
  second->restore(r);
  EXPECT_EQ(second->removed_particles(), first->removed_particles());
  for (int k = 0; k < 5; ++k) {
    first->step();
    second->step();
  }
  ASSERT_EQ(first->particles().size(), second->particles().size());
  EXPECT_EQ(first->removed_particles(), second->removed_particles());
  EXPECT_EQ(first->particles().x, second->particles().x);
}

} // namespace
