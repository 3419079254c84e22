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
      EXPECT_EQ(nl.distance(k), static_cast<float>(r)); // held in single precision
      EXPECT_EQ(nl.weight(k), static_cast<float>(kernel.W(r)));
      EXPECT_EQ(nl.gradient_factor(k), static_cast<float>(kernel.dW_over_r(r)));
      ++k, ++pairs;
    }
    ASSERT_EQ(k, nl.offset(i + 1)) << "particle " << i;
  }
  EXPECT_GT(pairs, 10 * x.size());
  EXPECT_TRUE(nl.current(x));
  x[7][1] += 1e-9;
  EXPECT_FALSE(nl.current(x));
}

// With boundary marks, a pair of two fixed particles (1) is left out and every other pair kept
// (fluid 0, free body 2); particles from `active` on are in no pair: against brute force, with a
// periodic axis, in 2D and 3D.
template <int D>
void compare_marked_with_brute_force(unsigned seed) {
  std::mt19937 rng(seed);
  isph::Domain<D> dom;
  dom.hi.setConstant(1.0);
  dom.periodic[0] = true;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = D == 2 ? 2000 : 1500;
  std::vector<isph::Vec<D>> x(n);
  std::vector<std::uint8_t> mark(n);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a)
      x[i][a] = u(rng);
    mark[i] = static_cast<std::uint8_t>(i % 5 == 0 ? 2 : (x[i][1] < 0.4 ? 1 : 0));
  }
  const std::size_t active = n - 300;
  const isph::Kernel kernel(isph::KernelType::Quintic, D, D == 2 ? 0.03 : 0.05);
  isph::NeighbourList<D> nl;
  nl.build(x, dom, kernel, &mark, active);
  std::size_t fixed_fluid = 0;
  for (int i = 0; i < n; ++i) {
    std::vector<std::uint32_t> brute;
    for (int j = 0; i < static_cast<int>(active) && j < static_cast<int>(active); ++j)
      if (j != i && !(mark[i] == 1 && mark[j] == 1) &&
          dom.separation(x[i], x[j]).norm() < kernel.support())
        brute.push_back(j);
    const std::vector<std::uint32_t> found(nl.begin(i), nl.end(i));
    ASSERT_EQ(found, brute) << "particle " << i;
    for (std::size_t k = nl.offset(i); k < nl.offset(i + 1); ++k) {
      const double r = dom.separation(x[i], x[nl.neighbour(k)]).norm();
      ASSERT_EQ(nl.distance(k), static_cast<float>(r));
      ASSERT_EQ(nl.weight(k), static_cast<float>(kernel.W(r)));
      fixed_fluid += mark[i] == 1 && mark[nl.neighbour(k)] != 1;
    }
  }
  EXPECT_GT(fixed_fluid, static_cast<std::size_t>(n)); // fixed particles did find their fluid
}

TEST(Neighbours, FixedPairsLeftOutAndDormantTailUnpaired2D) {
  compare_marked_with_brute_force<2>(21);
}
TEST(Neighbours, FixedPairsLeftOutAndDormantTailUnpaired3D) {
  compare_marked_with_brute_force<3>(22);
}

// A lattice in a narrow periodic channel (five cells across the period, as a Poiseuille test's),
// walls marked fixed: the pairs of brute force, fixed-fixed ones left out.
TEST(Neighbours, LatticeInANarrowPeriodicChannel) {
  const double dx = 5e-5, L = 20 * dx;
  isph::Domain<2> dom;
  dom.lo = isph::Vec<2>(0.0, -4 * dx);
  dom.hi = isph::Vec<2>(L, L + 4 * dx);
  dom.periodic = {true, false};
  std::vector<isph::Vec<2>> x;
  std::vector<std::uint8_t> mark;
  for (int a = 0; a < 20; ++a)
    for (int b = -3; b < 23; ++b) {
      x.emplace_back((a + 0.5) * dx, (b + 0.5) * dx);
      mark.push_back(b < 0 || b >= 20 ? 1 : 0);
    }
  const isph::Kernel kernel(isph::KernelType::Quintic, 2, 1.3 * dx);
  isph::NeighbourList<2> nl;
  nl.build(x, dom, kernel, &mark);
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::uint32_t> brute;
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i && !(mark[i] == 1 && mark[j] == 1) &&
          dom.separation(x[i], x[j]).norm() < kernel.support())
        brute.push_back(static_cast<std::uint32_t>(j));
    const std::vector<std::uint32_t> found(nl.begin(i), nl.end(i));
    ASSERT_EQ(found, brute) << "particle " << i;
  }
}

} // namespace
