// The profile measurements on particle sets whose free surface, bed and front are known.
#include "isph/io/profiles.hpp"
#include <cmath>
#include <gtest/gtest.h>

namespace {

/// A lattice of spacing dx over x in [0, 1): soil up to bed(x), water up to surface(x) where
/// x < front, plus a spray particle 5 dx above the surface at x = 0.2 and a suspended grain 4 dx
/// above the bed at x = 0.8.
isph::Particles<2> layered(double dx, double front, double (*bed)(double)) {
  isph::Particles<2> P;
  const auto surface = [](double x) { return 0.3 - 0.1 * x; };
  for (double x = 0.5 * dx; x < 1.0; x += dx)
    for (double y = 0.5 * dx; y < 0.5; y += dx) {
      if (y < bed(x))
        P.add({x, y}, {0, 0}, 1.0, 1540.0, isph::Phase::Soil);
      else if (x < front && y < surface(x))
        P.add({x, y}, {0, 0}, 1.0, 1000.0, isph::Phase::Water);
    }
  P.add({0.2 + 0.5 * dx, surface(0.2) + 5 * dx}, {0, 0}, 1.0, 1000.0, isph::Phase::Water);
  P.add({0.8 + 0.5 * dx, bed(0.8) + 4 * dx}, {0, 0}, 1.0, 1540.0, isph::Phase::Soil);
  P.add({0.0, 0.0}, {0, 0}, 1.0, 1000.0, isph::Phase::Wall); // walls are ignored
  return P;
}

double flat(double) {
  return 0.06;
}
double scoured(double x) {
  return std::abs(x - 0.5) < 0.1 ? 0.04 : 0.06;
} // 0.02 deep, 0.2 long

TEST(Profiles, SurfaceBedFrontAndErosion) {
  const double dx = 0.01;
  const auto P0 = layered(dx, 0.6, flat);
  const auto h0 = isph::height_profile(P0, 0.0, 1.0, dx, dx);
  ASSERT_EQ(h0.surface.size(), 100u);
  for (std::size_t b = 0; b < h0.surface.size(); ++b) {
    const double x = h0.x(b);
    // The lattice resolves heights to dx: the column top is the last row's centre + dx / 2.
    EXPECT_NEAR(h0.bed[b], 0.06, 1e-9) << x;
    if (x < 0.6)
      EXPECT_NEAR(h0.surface[b], 0.3 - 0.1 * x, dx) << x; // spray not counted
    else
      EXPECT_NEAR(h0.surface[b], 0.06, 1e-9) << x; // dry bed; grain not counted
  }
  EXPECT_NEAR(isph::front_position(h0, dx), 0.6, 1e-9);
  const auto P1 = layered(dx, 0.9, scoured);
  const auto h1 = isph::height_profile(P1, 0.0, 1.0, dx, dx);
  EXPECT_NEAR(isph::front_position(h1, dx), 0.9, 1e-9);
  const auto change = isph::bed_change(h0, h1);
  EXPECT_NEAR(change.eroded, 0.02 * 0.2, 1e-9);
  EXPECT_NEAR(change.deposited, 0.0, 1e-12);
  EXPECT_NEAR(change.max_depth, 0.02, 1e-9);
  // The soil lost from the columns: two of their six layers where the bed dropped by 0.02 m.
  const auto loss = isph::soil_loss(h0, h1);
  EXPECT_NEAR(loss.eroded, 0.02 * 0.2, 1e-9);
  EXPECT_NEAR(loss.deposited, 0.0, 1e-12);
  EXPECT_NEAR(loss.max_depth, 0.02, 1e-9);
  // Soil put back on top elsewhere is deposition: the scoured bed against the flat one.
  EXPECT_NEAR(isph::soil_loss(h1, h0).deposited, 0.02 * 0.2, 1e-9);
  EXPECT_NEAR(isph::soil_loss(h1, h0).eroded, 0.0, 1e-12);
}

// In 3D with z up (gravity along z) the heights are z, the across-flume y pooled: a bed 0.06 m
// deep across a 0.1 m wide flume, whatever its width.
TEST(Profiles, HeightsAlongTheVerticalAxisIn3D) {
  const double dx = 0.01;
  isph::Particles<3> P;
  for (double x = 0.5 * dx; x < 0.5; x += dx)
    for (double y = -0.05 + 0.5 * dx; y < 0.05; y += dx)
      for (double z = 0.5 * dx; z < 0.06; z += dx)
        P.add({x, y, z}, {0, 0, 0}, 1.0, 1540.0, isph::Phase::Soil);
  const auto h = isph::height_profile(P, 0.0, 0.5, dx, dx, 2);
  for (std::size_t b = 0; b < h.bed.size(); ++b)
    EXPECT_NEAR(h.bed[b], 0.06, 1e-9) << h.x(b);
  // The top layer taken off one half of the width over x < 0.25: the soil lost is the width's
  // mean, 0.01 m over half of it, where the pooled column's top has not moved.
  isph::Particles<3> Q;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (!(P.x[i][0] < 0.25 && P.x[i][1] > 0.0 && P.x[i][2] > 0.05))
      Q.add(P.x[i], {0, 0, 0}, 1.0, 1540.0, isph::Phase::Soil);
  const auto h1 = isph::height_profile(Q, 0.0, 0.5, dx, dx, 2);
  const auto loss = isph::soil_loss(h, h1);
  EXPECT_NEAR(loss.max_depth, 0.005, 1e-9);
  EXPECT_NEAR(loss.eroded, 0.005 * 0.25, 1e-9);
  EXPECT_NEAR(isph::bed_change(h, h1).eroded, 0.0, 1e-12);
}

} // namespace
