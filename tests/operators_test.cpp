// SPH operators on a regular lattice, at particles whose support lies inside the lattice:
// the gradient of a linear field and the Laplacian of a quadratic field against their exact values.
#include "isph/operators.hpp"
#include <gtest/gtest.h>
#include <random>

namespace {

template <int D>
struct Lattice {
  isph::Particles<D> P;
  isph::Domain<D> domain;
  isph::Kernel kernel;
  isph::NeighbourList<D> nl;
  double dx;

  Lattice(double spacing, double h_over_dx, isph::KernelType type, double jitter = 0.0)
      : kernel(type, D, h_over_dx * spacing), dx(spacing) {
    const int n = static_cast<int>(std::round(1.0 / dx));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-jitter * dx, jitter * dx);
    const int total = static_cast<int>(std::pow(n, D));
    for (int k = 0; k < total; ++k) {
      isph::Vec<D> x;
      int rest = k;
      for (int a = 0; a < D; ++a) {
        x[a] = (rest % n + 0.5) * dx + u(rng);
        rest /= n;
      }
      P.add(x, isph::Vec<D>::Zero(), 1000.0 * std::pow(dx, D), 1000.0, isph::Phase::Water);
    }
    domain.lo.setZero();
    domain.hi.setOnes();
    nl.build(P.x, domain, kernel.support());
  }
  isph::SphContext<D> ctx() { return {P, nl, kernel, domain}; }
  bool interior(std::size_t i) const {
    for (int a = 0; a < D; ++a)
      if (P.x[i][a] < kernel.support() + dx || P.x[i][a] > 1.0 - kernel.support() - dx)
        return false;
    return true;
  }
};

template <int D>
void check_operators(isph::KernelType type, double h_over_dx, double dx, double tol_grad,
                     double tol_lap) {
  Lattice<D> L(dx, h_over_dx, type);
  auto c = L.ctx();
  std::vector<double> lin(L.P.size()), quad(L.P.size());
  isph::Vec<D> g;
  for (int a = 0; a < D; ++a)
    g[a] = 1.0 + a;
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    lin[i] = 3.0 + g.dot(L.P.x[i]);
    quad[i] = L.P.x[i].squaredNorm(); // Laplacian 2 D
  }
  int checked = 0;
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    if (!L.interior(i)) continue;
    ++checked;
    const auto grad = isph::gradient(c, lin, i);
    EXPECT_LT((grad - g).norm() / g.norm(), tol_grad);
    // laplacian() is div((1/rho0) grad f); times rho0 it is the Laplacian of f.
    const double lap = 1000.0 * isph::laplacian(c, quad, i);
    EXPECT_NEAR(lap, 2.0 * D, tol_lap * 2.0 * D);
    // Kernel sum and density: 1 and rho0 in a full support.
    EXPECT_NEAR(isph::kernel_sum(c, i), 1.0, 2e-3);
    EXPECT_NEAR(isph::density(c, i), 1000.0, 2.0);
  }
  EXPECT_GT(checked, 10);
}

TEST(Operators, Quintic2D) {
  check_operators<2>(isph::KernelType::Quintic, 1.0, 0.02, 1e-3, 1e-2);
}
TEST(Operators, Quintic2DLargerH) {
  check_operators<2>(isph::KernelType::Quintic, 1.3, 0.02, 1e-3, 1e-2);
}
// Wendland C2 needs a wider support than the quintic for the same lattice accuracy (h = 2 dx).
TEST(Operators, Wendland2D) {
  check_operators<2>(isph::KernelType::WendlandC2, 2.0, 0.02, 1e-2, 3e-2);
}
// In 3D at h = dx the lattice sum of r (x) grad W is 1 within 1.0e-3 (measured), hence 2e-3.
TEST(Operators, Quintic3D) {
  check_operators<3>(isph::KernelType::Quintic, 1.0, 0.0625, 2e-3, 1e-2);
}

// Divergence of a linear velocity field and the symmetric pressure acceleration of a linear
// pressure (which equals grad p / rho in a full support).
TEST(Operators, DivergenceAndPressureAcceleration2D) {
  Lattice<2> L(0.02, 1.0, isph::KernelType::Quintic);
  auto c = L.ctx();
  std::vector<isph::Vec<2>> v(L.P.size());
  std::vector<double> p(L.P.size());
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    v[i] = isph::Vec<2>(2.0 * L.P.x[i][0] + L.P.x[i][1], -0.5 * L.P.x[i][1]); // div = 1.5
    p[i] = 1000.0 * 9.81 * (1.0 - L.P.x[i][1]);                               // hydrostatic
  }
  for (std::size_t i = 0; i < L.P.size(); ++i) {
    if (!L.interior(i)) continue;
    EXPECT_NEAR(isph::divergence(c, v, i), 1.5, 1.5e-3);
    const auto a = isph::pressure_acceleration(c, p, i); // grad p / rho = (0, -g)
    EXPECT_NEAR(a[0], 0.0, 1e-2);
    EXPECT_NEAR(a[1], -9.81, 9.81e-3);
  }
}

// On a disordered lattice (particles jittered by 10 % of dx) the uncorrected SPH gradient is not
// first-order consistent: 7.2 % worst error measured; the bound guards against regressions.
TEST(Operators, JitteredLatticeGradient) {
  Lattice<2> L(0.02, 1.3, isph::KernelType::Quintic, 0.1);
  auto c = L.ctx();
  std::vector<double> lin(L.P.size());
  for (std::size_t i = 0; i < L.P.size(); ++i)
    lin[i] = L.P.x[i][0] - 2.0 * L.P.x[i][1];
  double worst = 0.0;
  for (std::size_t i = 0; i < L.P.size(); ++i)
    if (L.interior(i))
      worst = std::max(worst, (isph::gradient(c, lin, i) - isph::Vec<2>(1.0, -2.0)).norm() /
                                  std::sqrt(5.0));
  EXPECT_LT(worst, 0.1);
}

} // namespace
