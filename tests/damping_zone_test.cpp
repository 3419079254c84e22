// The damping zone (waves/damping_zone.hpp): over a step dt the fluid's velocity is multiplied by
// exp(-strength s^2 dt), s the fraction of the way from `from` to `to`, either way along its axis;
// walls and what lies outside keep theirs.
#include "isph/waves/damping_zone.hpp"
#include <cmath>
#include <gtest/gtest.h>

namespace {

TEST(DampingZone, RelaxesTheFluidByItsWeight) {
  isph::Particles<2> P;
  for (const double x : {-1.0, 0.0, 0.5, 1.0, 3.0})
    P.add({x, 0.2}, {1.0, -2.0}, 1.0, 1000.0, isph::Phase::Water);
  P.add({0.5, 0.0}, {1.0, 0.0}, 1.0, 1000.0, isph::Phase::Wall);
  const isph::DampingZone zone{0, 0.0, 1.0, 20.0};
  const double dt = 0.01;
  isph::damp<2>({zone}, P, P.size(), dt);
  const double s2[] = {0.0, 0.0, 0.25, 1.0, 1.0};
  for (int k = 0; k < 5; ++k) {
    const double f = std::exp(-20.0 * s2[k] * dt);
    EXPECT_NEAR(P.v[k][0], f, 1e-15) << k;
    EXPECT_NEAR(P.v[k][1], -2.0 * f, 1e-15) << k;
  }
  EXPECT_EQ(P.v[5][0], 1.0); // a wall keeps its velocity
  // The other way along y: full at y = 0, none at y = 0.4.
  const isph::DampingZone down{1, 0.4, 0.0, 20.0};
  EXPECT_DOUBLE_EQ(isph::damping_weight(down, 0.2), 0.25);
  EXPECT_DOUBLE_EQ(isph::damping_weight(down, -1.0), 1.0);
  EXPECT_DOUBLE_EQ(isph::damping_weight(down, 0.5), 0.0);
}

} // namespace
