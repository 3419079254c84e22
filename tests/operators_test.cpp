// SPH operators on a regular lattice, at particles whose support lies inside the lattice:
// the gradient of a linear field and the Laplacian of a quadratic field against their exact values.
#include "isph/core/operators.hpp"
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <numbers>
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
    nl.build(P.x, domain, kernel);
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

// The linear reconstruction (pressure.divergence split) returns a linear velocity field at every
// particle, those whose support the lattice's edges cut (a free surface, a corner) included, on
// a jittered lattice too, but where M is near-singular (Shepard's average alone: one jittered
// corner particle); of x^2 it misses, in a full support of the regular lattice (centroid at the
// particle), the kernel-weighted second moment sum_j W_ij (x_j - x_i)^2 / sum_j W_ij.
TEST(Operators, LinearReconstructionIsExactForALinearField) {
  for (const double jitter : {0.0, 0.2}) {
    Lattice<2> L(0.02, 1.0, isph::KernelType::Quintic, jitter);
    auto c = L.ctx();
    std::vector<isph::Vec<2>> v(L.P.size()), q(L.P.size());
    for (std::size_t i = 0; i < L.P.size(); ++i) {
      const isph::Vec<2>& x = L.P.x[i];
      v[i] = isph::Vec<2>(0.3 + 2.0 * x[0] + x[1], -0.5 * x[1] - 1.5 * x[0]);
      q[i] = isph::Vec<2>(x[0] * x[0], 0.0);
    }
    double worst = 0.0;
    int singular = 0;
    for (std::size_t i = 0; i < L.P.size(); ++i) {
      isph::Mat<2> M = isph::Mat<2>::Zero();
      c.for_each_pair(
          i, [&](const isph::Pair<2>& p) { M -= c.volume(p.j) * p.gradW() * p.rij.transpose(); });
      if (std::abs(M.determinant()) <= 0.1) {
        ++singular;
        continue;
      }
      worst = std::max(worst, (isph::linear_reconstruction(c, v, i) - v[i]).norm());
    }
    EXPECT_LT(worst, 1e-12) << "jitter " << jitter;
    EXPECT_LE(singular, jitter > 0.0 ? 4 : 0);
    if (jitter > 0.0) continue;
    int checked = 0;
    for (std::size_t i = 0; i < L.P.size(); ++i) {
      if (!L.interior(i)) continue;
      double moment = 0.0, weight = c.kernel.W(0.0);
      c.for_each_pair(i, [&](const isph::Pair<2>& p) {
        moment += p.W * p.rij[0] * p.rij[0];
        weight += p.W;
      });
      const double missed = q[i][0] - isph::linear_reconstruction(c, q, i)[0];
      EXPECT_NEAR(missed, -moment / weight, 1e-12);
      EXPECT_GT(moment / weight, 0.1 * L.dx * L.dx);
      ++checked;
    }
    EXPECT_GT(checked, 10);
  }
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

TEST(Operators, HalfSpaceFraction) {
  // The lattice's own kernel sums: 1/2 on the interface, symmetric, monotone, inverted exactly.
  for (double h_over_dx : {1.0, 1.3}) {
    const double dx = 0.01;
    const isph::Kernel k(isph::KernelType::Quintic, 2, h_over_dx * dx);
    const isph::HalfSpaceFraction H(k, dx);
    EXPECT_NEAR(H(0.0), 0.5, 1e-12);
    double previous = 0.0;
    for (double s = -k.support(); s <= k.support(); s += 0.1 * dx) {
      EXPECT_NEAR(H(s) + H(-s), 1.0, 1e-12);
      EXPECT_GE(H(s), previous);
      previous = H(s);
      if (H(s) > 1e-9 && H(s) < 1 - 1e-9) {
        EXPECT_NEAR(H.inverse(H(s)), s, 1e-9 * dx);
      }
    }
  }
}

/// A unit lattice of water over soil below the plane n . x = d (n the unit normal pointing up, out
/// of the soil, at `degrees` from the y axis), with the two-layer hydrostatic pressure of a body
/// force -G n: the worst error of the corrected pressure acceleration grad p / rho against G n
/// over the interior particles within the kernel support of the interface, relative to G.
double two_layer_gradient_error(double degrees, bool walls_beside, bool segment_density = true) {
  Lattice<2> L(0.02, 1.0, isph::KernelType::Quintic);
  const double a = degrees * std::numbers::pi / 180.0, G = 9.81, d = 0.5, top = 1.0;
  const isph::Vec<2> n(std::sin(a), std::cos(a));
  const double rho_w = 1000.0, rho_s = 1540.0;
  auto& P = L.P;
  std::vector<double> p(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double z = n.dot(P.x[i]) - d; // height above the interface
    if (z < 0.0) {
      P.phase[i] = isph::Phase::Soil;
      P.rho0[i] = P.rho[i] = rho_s;
      P.m[i] *= rho_s / rho_w;
    }
    p[i] = z > 0.0 ? rho_w * G * (top - z) : rho_w * G * top - rho_s * G * z;
    // The outer columns as walls: their supports cut, the interface continued into them.
    if (walls_beside && (P.x[i][0] < 0.1 || P.x[i][0] > 0.9)) P.phase[i] = isph::Phase::Wall;
  }
  const isph::HalfSpaceFraction H(L.kernel, L.dx);
  isph::MaterialInterface<2> I;
  I.present = true;
  I.water_density = rho_w;
  I.soil_density = rho_s;
  isph::SphContext<2> c{P, L.nl, L.kernel, L.domain, 1.0, &I};
  isph::locate_interface(c, H, I);
  if (!segment_density) c.interface = nullptr;
  double worst = 0.0;
  int near = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool inside = P.x[i][1] > 0.1 && P.x[i][1] < 0.9 && P.x[i][0] > 0.1 && P.x[i][0] < 0.9;
    if (!isph::is_fluid(P.phase[i]) || !inside) continue;
    if (std::abs(n.dot(P.x[i]) - d) > L.kernel.support()) continue;
    ++near;
    worst = std::max(worst, (isph::corrected_pressure_acceleration(c, p, i) + G * n).norm() / G);
  }
  EXPECT_GT(near, 50);
  return worst;
}

// The corrector keeps a two-layer hydrostatic column at rest: with the segment density of
// pair_density() it sees g exactly where the interface lies between lattice rows, also next to a
// wall. An interface at 30 degrees to the lattice is located less well (the fraction table is the
// lattice's rows): 6.1 % of g worst. The arithmetic pair density (rho_i + rho_j) / 2 is off by
// 14.5 % (flat) and 27 % (30 degrees); the test requires the segment density to beat it fourfold.
TEST(Operators, TwoLayerHydrostaticGradient) {
  const double flat = two_layer_gradient_error(0.0, false);
  const double flat_walls = two_layer_gradient_error(0.0, true);
  const double tilted = two_layer_gradient_error(30.0, false);
  const double mean_flat = two_layer_gradient_error(0.0, false, false);
  const double mean_tilted = two_layer_gradient_error(30.0, false, false);
  fmt::print("two-layer grad p / rho error: flat {:.2e}, flat with walls {:.2e}, 30 deg {:.2e}; "
             "arithmetic pair density: flat {:.2e}, 30 deg {:.2e}\n",
             flat, flat_walls, tilted, mean_flat, mean_tilted);
  EXPECT_LT(flat, 1e-9);
  EXPECT_LT(flat_walls, 1e-9);
  EXPECT_LT(tilted, 0.25 * mean_tilted);
  EXPECT_GT(mean_flat, 0.1); // the reason for the segment density
}

} // namespace
