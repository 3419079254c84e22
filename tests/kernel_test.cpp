// Kernel tests: W integrates to 1 (2D and 3D, both kernels), grad W agrees with dW/dr, and the
// quintic's 3D constant is 1/(120 pi h^3) (the seed paper's 3/(358 pi h^3) is a misprint).
#include "isph/core/kernel.hpp"
#include <gtest/gtest.h>
#include <numbers>

using isph::Kernel;
using isph::KernelType;

namespace {

/// int W dV by the radial integral (midpoint rule, 20000 shells over the support).
double integral(const Kernel& k) {
  const int n = 20000;
  const double R = k.support(), dr = R / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    const double shell = k.dim() == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r;
    s += k.W(r) * shell * dr;
  }
  return s;
}

class KernelCase : public ::testing::TestWithParam<std::tuple<KernelType, int>> {};

TEST_P(KernelCase, IntegratesToOne) {
  const auto [type, dim] = GetParam();
  for (double h : {0.01, 1.0, 3.7})
    EXPECT_NEAR(integral(Kernel(type, dim, h)), 1.0, 1e-7) << "h = " << h;
}

TEST_P(KernelCase, DerivativeMatchesFiniteDifference) {
  const auto [type, dim] = GetParam();
  const Kernel k(type, dim, 0.5);
  for (double r = 0.013; r < k.support(); r += 0.0371) {
    const double e = 1e-6;
    const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
    EXPECT_NEAR(k.dW(r), fd, 1e-6 * (1.0 + std::abs(fd))) << "r = " << r;
  }
  EXPECT_EQ(k.W(k.support()), 0.0);
  EXPECT_EQ(k.dW_over_r(k.support() * 1.0001), 0.0);
  EXPECT_TRUE(std::isfinite(k.dW_over_r(0.0)));
  EXPECT_LT(k.dW_over_r(0.0), 0.0);
  // dW/dr / r is continuous at r -> 0 (grad W is smooth through the origin).
  EXPECT_NEAR(k.dW_over_r(1e-9), k.dW_over_r(1e-7), 1e-5 * std::abs(k.dW_over_r(0.0)));
}

INSTANTIATE_TEST_SUITE_P(All, KernelCase,
                         ::testing::Combine(::testing::Values(KernelType::Quintic,
                                                              KernelType::WendlandC2),
                                            ::testing::Values(2, 3)));

TEST(Kernel, Quintic3DConstantIsOneOver120Pi) {
  const double h = 1.0;
  const Kernel k(KernelType::Quintic, 3, h);
  // W(0) = a3 (3^5 - 6 * 2^5 + 15) = 66 a3.
  EXPECT_NEAR(k.W(0.0) / 66.0, 1.0 / (120.0 * std::numbers::pi), 1e-15);
  EXPECT_NEAR(k.W(0.0) / 66.0, 0.0026525824, 1e-10);
  // The misprinted constants would integrate to 360/358 = 1.0056 and 360/359 = 1.0028.
  EXPECT_GT(std::abs(3.0 / 358.0 * 120.0 - 1.0), 2e-3);
  EXPECT_GT(std::abs(3.0 / 359.0 * 120.0 - 1.0), 2e-3);
}

TEST(Kernel, Supports) {
  EXPECT_DOUBLE_EQ(Kernel(KernelType::Quintic, 2, 0.1).support(), 0.3);
  EXPECT_DOUBLE_EQ(Kernel(KernelType::WendlandC2, 3, 0.1).support(), 0.2);
}

} // namespace
