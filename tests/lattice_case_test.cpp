// isph::LatticeCase: regions take the lattice's nodes once, in the order structures, walls, soil,
// water; containers are laid with the configuration's final kernel and gravity; an empty case and
// a particle outside the domain are errors naming their key.
#include "isph/core/lattice_case.hpp"
#include <algorithm>
#include <gtest/gtest.h>

namespace {

std::size_t count(const isph::Particles<2>& P, isph::Phase phase) {
  return static_cast<std::size_t>(std::count(P.phase.begin(), P.phase.end(), phase));
}

TEST(LatticeCase, RegionsTakeEachNodeOnceByPriority) {
  isph::LatticeCase<2> lattice(0.1);
  const int water = lattice.box(isph::Region::Water, {{0, 0}, {1, 1}}); // 100 nodes
  const int wall = lattice.box(isph::Region::Wall, {{0, 0}, {1, 0.2}}); // 20 of them
  const int box = lattice.free_structure({{0.4, 0.4}, {0.6, 0.6}});     // 4 of them
  const auto c = lattice.build();
  const auto& P = c.particles;
  EXPECT_EQ(P.size(), 100u);
  EXPECT_EQ(count(P, isph::Phase::Wall), 20u);
  EXPECT_EQ(count(P, isph::Phase::Structure), 4u);
  EXPECT_EQ(count(P, isph::Phase::Water), 76u);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const int expected = P.phase[i] == isph::Phase::Water  ? water
                         : P.phase[i] == isph::Phase::Wall ? wall
                                                           : box;
    EXPECT_EQ(P.body[i], expected);
    EXPECT_DOUBLE_EQ(P.m[i], 1000.0 * 0.01);
  }
  EXPECT_EQ(c.config.free_bodies, std::vector<int>{box});
}

TEST(LatticeCase, AContainerIsLaidWithTheFinalKernelAndGravity) {
  isph::LatticeCase<2> lattice(0.1);
  lattice.container({{0, 0}, {1, 1}});
  // Set after the container: the Wendland kernel's support is 2h (2 layers), and with gravity
  // along +y the open side is the floor.
  lattice.config().kernel = isph::KernelType::WendlandC2;
  lattice.config().gravity = {0, 9.81, 0};
  const auto P = lattice.build().particles;
  EXPECT_EQ(P.size(), 14u * 12u - 10u * 10u); // 2 layers on the sides and the top, none below
  const auto above = std::count_if(P.x.begin(), P.x.end(), [](const auto& x) { return x[1] > 1; });
  EXPECT_EQ(above, 2 * 14);
  for (const auto& x : P.x)
    EXPECT_GT(x[1], 0.0);
}

TEST(LatticeCase, AnEmptyCaseOrOneOutsideItsDomainIsAnError) {
  isph::LatticeCase<2> empty(0.1);
  empty.box(isph::Region::Water, {{0, 0}, {0.01, 0.01}});
  try {
    empty.build();
    ADD_FAILURE() << "an empty case was built";
  } catch (const isph::ConfigError& e) {
    EXPECT_EQ(e.key(), "bodies");
  }
  isph::LatticeCase<2> outside(0.1);
  outside.box(isph::Region::Water, {{0, 0}, {1, 1}});
  outside.domain({0, 0}, {0.5, 2});
  try {
    outside.build();
    ADD_FAILURE() << "a case outside its domain was built";
  } catch (const isph::ConfigError& e) {
    EXPECT_EQ(e.key(), "domain");
  }
}

TEST(LatticeCase, WithoutADomainItRunsInTheDefaultOne) {
  isph::LatticeCase<2> lattice(0.1);
  lattice.box(isph::Region::Water, {{0, 0}, {1, 1}});
  const auto c = lattice.build().config;
  // A support (3h) of margin, and as much room again as the case is tall above it.
  EXPECT_NEAR(c.domain_lo[0], 0.05 - 0.3, 1e-12);
  EXPECT_NEAR(c.domain_hi[0], 0.95 + 0.3, 1e-12);
  EXPECT_NEAR(c.domain_hi[1], 0.95 + 0.3 + 0.9, 1e-12);
}

} // namespace
