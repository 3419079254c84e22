// Hooke elastic soil (elastic.hpp). The oscillating plate of Gray, Monaghan & Swift (2001)
// (Comput. Methods Appl. Mech. Engrg. 190:6641-6662): a cantilever L = 0.2 m, H = 0.02 m, clamped
// over 0.06 m, rho = 1000 kg/m^3, E = 2 MPa, nu = 0.3975, started with the first bending mode's
// velocity. Thin plate theory (plane strain): period 0.254 s. Also Hooke's law on the Green strain,
// the deformation gradient of a linear motion, and the forces of a uniform stretch.
#include "isph/core/operators.hpp"
#include "isph/soil/elastic.hpp"
#include "support.hpp"
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

/// A block of solid particles (phase ElasticSoil) on a lattice, centred at the origin.
isph::Particles<2> block(double dx, int nx, int ny, double rho) {
  isph::Particles<2> P;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      P.add({(a - 0.5 * (nx - 1)) * dx, (b - 0.5 * (ny - 1)) * dx}, isph::Vec<2>::Zero(),
            rho * dx * dx, rho, isph::Phase::ElasticSoil);
  return P;
}

isph::Domain<2> box(double half) {
  isph::Domain<2> d;
  d.lo = isph::Vec<2>(-half, -half);
  d.hi = isph::Vec<2>(half, half);
  return d;
}

TEST(Elastic, HookeOnGreenStrainIsHookeForSmallStrain) {
  isph::ElasticMaterial mat;
  mat.law.youngs_modulus = 2.0e6;
  mat.law.poisson_ratio = 0.3;
  const double G = mat.shear_modulus(), lambda = mat.bulk_modulus() - 2.0 * G / 3.0;
  isph::Mat<2> eps;
  eps << 1e-6, 3e-7, 3e-7, -2e-6;
  const isph::Mat<2> S = isph::hooke_pk2<2>(mat, isph::Mat<2>::Identity() + eps);
  const isph::Mat<2> hooke = lambda * eps.trace() * isph::Mat<2>::Identity() + 2.0 * G * eps;
  EXPECT_LT((S - hooke).norm(), 1e-5 * hooke.norm());
  // A rigid rotation is stress free (objectivity, the job of the Jaumann terms in the rate form).
  const double a = 0.7;
  isph::Mat<2> R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  EXPECT_LT(isph::hooke_pk2<2>(mat, R).norm(), 1e-9 * mat.law.youngs_modulus);
}

TEST(Elastic, DeformationGradientExactForLinearMotionAlsoAtEdges) {
  const double dx = 0.01;
  auto P = block(dx, 12, 9, 1000.0);
  isph::Kernel kernel(isph::KernelType::Quintic, 2, dx);
  isph::ElasticSolid<2> solid(P, kernel, box(1.0), isph::ElasticMaterial{});
  isph::Mat<2> G;
  G << 1.02, 0.3, -0.05, 0.97;
  for (auto& x : P.x)
    x = G * x + isph::Vec<2>(0.1, -0.2);
  solid.advance(P, isph::Vec<2>::Zero(), 0.0); // dt = 0: reads the positions, moves nothing
  for (std::size_t k = 0; k < solid.solid_count(); ++k)
    ASSERT_LT((solid.deformation_gradient(k) - G).norm(), 1e-10) << "particle " << k;
}

TEST(Elastic, UniformStretchPullsOnlyTheEdgesAndConservesMomentum) {
  const double dx = 0.01;
  auto P = block(dx, 14, 14, 1000.0);
  isph::Kernel kernel(isph::KernelType::Quintic, 2, dx);
  isph::ElasticMaterial mat;
  mat.density = 1000.0;
  isph::ElasticSolid<2> solid(P, kernel, box(1.0), mat);
  for (auto& x : P.x)
    x *= 1.01;
  const double dt = 1e-6;
  solid.advance(P, isph::Vec<2>::Zero(), dt);
  isph::Vec<2> momentum = isph::Vec<2>::Zero();
  double interior = 0.0, edge = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    momentum += P.m[i] * P.v[i];
    const bool inside = P.x[i].cwiseAbs().maxCoeff() < 3.5 * dx;
    (inside ? interior : edge) = std::max(inside ? interior : edge, P.v[i].norm());
  }
  EXPECT_LT(momentum.norm(), 1e-12 * P.m[0] * edge);
  EXPECT_LT(interior, 1e-9 * edge); // a uniform stress has no divergence inside
  EXPECT_GT(edge, 0.0);
  // The tension pulls the edges inwards.
  EXPECT_LT(P.v[0].dot(P.x[0]), 0.0);
}

struct PlateResult {
  double period = 0.0;       ///< twice the mean spacing of the tip's zero crossings [s]
  double first_period = 0.0; ///< the second zero crossing (the swing starts at rest position)
  double worst_decay = 0.0;  ///< largest loss of amplitude from one period to the next
  double first_amplitude = 0.0;
  double min_distance_over_dx = 0.0;
  int periods = 0;
};

PlateResult oscillating_plate(double dx, double end) {
  const double L = 0.2, H = 0.02, clamp = 0.06;
  isph::ElasticMaterial mat;
  mat.density = 1000.0;
  mat.law.youngs_modulus = 2.0e6;
  mat.law.poisson_ratio = 0.3975;
  const double c0 = mat.sound_speed(), kL = 1.875, k = kL / L, Vf = 0.05;
  const double M = std::sin(kL) + std::sinh(kL), N = std::cos(kL) + std::cosh(kL);
  const double Q = 2.0 * (std::cos(kL) * std::sinh(kL) - std::sin(kL) * std::cosh(kL));
  isph::Particles<2> P;
  std::size_t tip = 0;
  for (double x = -clamp + 0.5 * dx; x < L; x += dx)
    for (double y = -0.5 * H + 0.5 * dx; y < 0.5 * H; y += dx) {
      const bool free = x > 0.0;
      const double vy = free ? Vf * c0 *
                                   (M * (std::cos(k * x) - std::cosh(k * x)) -
                                    N * (std::sin(k * x) - std::sinh(k * x))) /
                                   Q
                             : 0.0;
      P.add({x, y}, {0.0, vy}, mat.density * dx * dx, mat.density,
            free ? isph::Phase::ElasticSoil : isph::Phase::Wall);
      if (free && std::abs(y) < dx &&
          (tip == 0 || x > P.x[tip][0] + 1e-12 ||
           (std::abs(x - P.x[tip][0]) < 1e-12 && y > P.x[tip][1])))
        tip = P.size() - 1;
    }
  isph::Kernel kernel(isph::KernelType::Quintic, 2, dx);
  isph::Domain<2> domain;
  domain.lo = isph::Vec<2>(-0.2, -0.4);
  domain.hi = isph::Vec<2>(0.4, 0.4);
  isph::ElasticSolid<2> solid(P, kernel, domain, mat);
  const double y0 = P.x[tip][1];
  double t = 0.0, previous = 0.0, peak = 0.0;
  std::vector<double> crossings, peaks; // zero crossings of the tip, largest |deflection| between
  PlateResult r;
  const double dt = 20.0 * solid.time_step(); // an ISPH-like outer step, sub-stepped inside
  while (t < end) {
    solid.advance(P, isph::Vec<2>::Zero(), dt);
    t += dt;
    const double d = P.x[tip][1] - y0;
    peak = std::max(peak, std::abs(d));
    if (previous * d < 0.0) {
      crossings.push_back(t - dt * d / (d - previous));
      peaks.push_back(peak);
      peak = 0.0;
    }
    previous = d;
  }
  // A period is two half-swings; the first swing starts at rest position at t = 0.
  const std::size_t half = crossings.size();
  r.periods = static_cast<int>(half / 2);
  if (half >= 2) r.period = 2.0 * (crossings.back() - crossings.front()) / double(half - 1);
  if (half >= 2) r.first_period = crossings[1];
  for (std::size_t c = 0; c < half; ++c)
    fmt::print("  tip crossing {:.4f} s after a swing of {:.4f} m\n", crossings[c], peaks[c]);
  r.first_amplitude = peaks.empty() ? 0.0 : peaks.front();
  for (std::size_t c = 2; c < peaks.size(); ++c) // a swing against the swing a period before
    r.worst_decay = std::max(r.worst_decay, 1.0 - peaks[c] / peaks[c - 2]);
  double dmin = 1e9;
  isph::NeighbourList<2> nl;
  nl.build(P.x, domain, kernel);
  const isph::SphContext<2> c{P, nl, kernel, domain};
  for (std::size_t i = 0; i < P.size(); ++i)
    c.for_each_pair(i, [&](const isph::Pair<2>& q) { dmin = std::min(dmin, q.r); });
  r.min_distance_over_dx = dmin / dx;
  fmt::print("oscillating plate, H = {} dx: {} periods, mean {:.4f} s (theory 0.254 s, {:+.1f} %), "
             "first period {:.4f} s, first amplitude {:.4f} m, worst loss a period {:.1f} %, min "
             "distance {:.2f} dx\n",
             H / dx, r.periods, r.period, 100 * (r.period / 0.254 - 1), r.first_period,
             r.first_amplitude, 100 * r.worst_decay, r.min_distance_over_dx);
  return r;
}

/// The acceptance criteria of the plate (issue 4): the first period within 10 % of thin-plate
/// theory, no swing more than 10 % below the one a period before, no clumping, over `periods`.
void expect_plate(double dx, double end, int periods) {
  const auto r = oscillating_plate(dx, end);
  testing_support::write_checks(
      fmt::format("oscillating_plate_H{:g}dx", 0.02 / dx),
      "oscillating elastic plate (Gray, Monaghan & Swift 2001), against thin-plate theory",
      {{"first period [s]", 0.254, r.first_period}, {"mean period [s]", 0.254, r.period}});
  ASSERT_GE(r.periods, periods);
  EXPECT_NEAR(r.first_period / 0.254, 1.0, 0.10);
  EXPECT_NEAR(r.period / 0.254, 1.0, 0.10);
  EXPECT_LT(r.worst_decay, 0.10);
  EXPECT_GT(r.min_distance_over_dx, 0.5);
}

// H = 10 dx, five periods: period +5.8 % (the first +5.1 %), at most 0.3 % amplitude lost a
// period, minimum distance 0.98 dx. At H = 5 dx the period is +19.5 %: too few particles across
// the plate to bend it (first order in dx). The updated-Lagrangian form with artificial stress
// did not hold the amplitude at all (elastic.hpp).
TEST(Elastic, OscillatingPlateFivePeriods) {
  expect_plate(0.002, 1.35, 5);
}

} // namespace
