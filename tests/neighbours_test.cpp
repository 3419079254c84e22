// The cell-linked-list search finds exactly the pairs a brute-force search finds, with and without
// periodic axes, in 2D and 3D, and the Morton reordering keeps every particle.
#include "isph/core/neighbours.hpp"
#include <algorithm>
#include <gtest/gtest.h>
#include <random>
#include <set>

namespace {

template <int D>
void compare_with_brute_force(std::array<bool, D> periodic, double radius, int n, unsigned seed) {
  std::mt19937 rng(seed);
  isph::Domain<D> dom;
  dom.lo.setConstant(-0.3);
  dom.hi.setConstant(0.7);
  dom.hi[0] = 1.2;
  dom.periodic = periodic;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<isph::Vec<D>> x(n);
  for (auto& p : x)
    for (int a = 0; a < D; ++a)
      p[a] = dom.lo[a] + u(rng) * (dom.hi[a] - dom.lo[a]);
  isph::NeighbourList<D> nl;
  nl.build(x, dom, radius);
  std::size_t pairs = 0;
  for (int i = 0; i < n; ++i) {
    std::vector<std::uint32_t> brute;
    for (int j = 0; j < n; ++j)
      if (j != i && dom.separation(x[i], x[j]).norm() < radius) brute.push_back(j);
    const std::vector<std::uint32_t> found(nl.begin(i), nl.end(i));
    ASSERT_EQ(found, brute) << "particle " << i;
    pairs += found.size();
  }
  EXPECT_GT(pairs, static_cast<std::size_t>(n)); // the test exercised real neighbourhoods
}

TEST(Neighbours, MatchesBruteForce2D) {
  compare_with_brute_force<2>({false, false}, 0.08, 2000, 1);
}
TEST(Neighbours, MatchesBruteForce2DPeriodicX) {
  compare_with_brute_force<2>({true, false}, 0.08, 2000, 2);
}
TEST(Neighbours, MatchesBruteForce2DPeriodicBoth) {
  compare_with_brute_force<2>({true, true}, 0.11, 1500, 3);
}
TEST(Neighbours, MatchesBruteForce3D) {
  compare_with_brute_force<3>({false, false, false}, 0.15, 1500, 4);
}
TEST(Neighbours, MatchesBruteForce3DPeriodicXZ) {
  compare_with_brute_force<3>({true, false, true}, 0.15, 1500, 5);
}
// A radius larger than a third of a periodic axis: fewer than three cells along it.
TEST(Neighbours, MatchesBruteForceCoarsePeriodicGrid) {
  compare_with_brute_force<2>({true, true}, 0.4, 400, 6);
}

TEST(Neighbours, MortonOrderIsAPermutationAndGroupsCells) {
  std::mt19937 rng(9);
  isph::Domain<2> dom;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<isph::Vec<2>> x(5000);
  for (auto& p : x)
    p = isph::Vec<2>(u(rng), u(rng));
  const auto order = isph::NeighbourList<2>::morton_order(x, dom, 0.05);
  std::vector<std::uint32_t> sorted(order);
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t k = 0; k < sorted.size(); ++k)
    ASSERT_EQ(sorted[k], k);
  // Consecutive particles along the curve are close on average (locality), unlike random order.
  double along = 0.0, random = 0.0;
  for (std::size_t k = 1; k < x.size(); ++k) {
    along += (x[order[k]] - x[order[k - 1]]).norm();
    random += (x[k] - x[k - 1]).norm();
  }
  EXPECT_LT(along, 0.2 * random);
}

// Built with a kernel, the lists hold exactly the pairs within its support (periodic images
// included), each with the kernel's own |r|, W and dW/dr / r, and know the positions they are for.
TEST(Neighbours, KernelBuildHoldsThePairsWithinTheSupportAndTheirKernelValues) {
  std::mt19937 rng(11);
  isph::Domain<2> dom;
  dom.periodic = {true, false};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<isph::Vec<2>> x(1500);
  for (auto& p : x)
    p = isph::Vec<2>(u(rng), u(rng));
  const isph::Kernel kernel(isph::KernelType::Quintic, 2, 0.03);
  isph::NeighbourList<2> nl;
  nl.build(x, dom, kernel);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::size_t k = nl.offset(i);
    for (std::size_t j = 0; j < x.size(); ++j) {
      const double r = dom.separation(x[i], x[j]).norm();
      if (j == i || r >= kernel.support()) continue;
      ASSERT_LT(k, nl.offset(i + 1)) << "particle " << i;
      ASSERT_EQ(nl.neighbour(k), j);
      EXPECT_DOUBLE_EQ(nl.distance(k), r);
      EXPECT_DOUBLE_EQ(nl.weight(k), kernel.W(r));
      EXPECT_DOUBLE_EQ(nl.gradient_factor(k), kernel.dW_over_r(r));
      ++k, ++pairs;
    }
    ASSERT_EQ(k, nl.offset(i + 1)) << "particle " << i;
  }
  EXPECT_GT(pairs, 10 * x.size());
  EXPECT_TRUE(nl.current(x));
  x[7][1] += 1e-9;
  EXPECT_FALSE(nl.current(x));
}

} // namespace
