// Hooke elastic soil (elastic.hpp). The oscillating plate of Gray, Monaghan & Swift (2001)
// (shared/validation/README.md): a cantilever L = 0.2 m, H = 0.02 m, clamped over 0.06 m,
// rho = 1000 kg/m^3, E = 2 MPa, nu = 0.3975, started with the first bending mode's velocity. Thin
// plate theory (plane strain): period 0.254 s. Also the artificial stress against a known tensile
// state.
#include "isph/elastic.hpp"
#include "isph/operators.hpp"
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

TEST(Elastic, ArtificialStressActsInTensionOnly) {
  isph::Mat<2> s;
  s << 2.0, 0.0, 0.0, -3.0; // tension along x, compression along y
  const auto R = isph::artificial_stress<2>(s, 2.0, 0.3);
  EXPECT_NEAR(R(0, 0), -0.3 * 2.0 / 4.0, 1e-12);
  EXPECT_NEAR(R(1, 1), 0.0, 1e-12);
  // Rotated by 30 degrees: R rotates with the stress.
  const double a = std::numbers::pi / 6;
  isph::Mat<2> Q;
  Q << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  const auto Rr = isph::artificial_stress<2>(Q * s * Q.transpose(), 2.0, 0.3);
  EXPECT_LT((Rr - Q * R * Q.transpose()).norm(), 1e-12);
}

struct PlateResult {
  double period = 0.0;      ///< twice the mean spacing of the tip's zero crossings [s]
  double worst_decay = 0.0; ///< largest loss of amplitude from one period to the next
  double first_amplitude = 0.0;
  double min_distance_over_dx = 0.0;
  int periods = 0;
};

PlateResult oscillating_plate(double dx, double end) {
  const double L = 0.2, H = 0.02, clamp = 0.06;
  isph::ElasticMaterial mat;
  mat.density = 1000.0;
  mat.youngs_modulus = 2.0e6;
  mat.poisson_ratio = 0.3975;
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
            free ? isph::Phase::Soil : isph::Phase::Wall);
      if (free && std::abs(y) < dx &&
          (tip == 0 || x > P.x[tip][0] + 1e-12 ||
           (std::abs(x - P.x[tip][0]) < 1e-12 && y > P.x[tip][1])))
        tip = P.size() - 1;
    }
  isph::Kernel kernel(isph::KernelType::Quintic, 2, dx);
  isph::Domain<2> domain;
  domain.lo = isph::Vec<2>(-0.2, -0.4);
  domain.hi = isph::Vec<2>(0.4, 0.4);
  const double skin = 0.3 * dx;
  isph::NeighbourList<2> nl;
  nl.build(P.x, domain, kernel.support() + skin);
  isph::SphContext<2> c{P, nl, kernel, domain};
  const double y0 = P.x[tip][1];
  double t = 0.0, previous = 0.0, peak = 0.0;
  std::vector<double> crossings, peaks; // zero crossings of the tip, largest |deflection| between
  PlateResult r;
  while (t < end) {
    double vmax = 0.0;
    for (const auto& v : P.v)
      vmax = std::max(vmax, v.norm());
    const double dt = isph::elastic_time_step(mat, kernel.h(), vmax);
    if (nl.stale(P.x, domain, skin)) nl.build(P.x, domain, kernel.support() + skin);
    isph::elastic_substep<2>(c, mat, dx, isph::Vec<2>::Zero(), dt);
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
  for (std::size_t k = 0; k < half; ++k)
    fmt::print("  tip crossing {:.4f} s after a swing of {:.4f} m\n", crossings[k], peaks[k]);
  r.first_amplitude = peaks.empty() ? 0.0 : peaks.front();
  for (std::size_t k = 2; k < peaks.size(); ++k) // a swing against the swing a period before
    r.worst_decay = std::max(r.worst_decay, 1.0 - peaks[k] / peaks[k - 2]);
  double dmin = 1e9;
  for (std::size_t i = 0; i < P.size(); ++i)
    c.for_each_pair(i, [&](const isph::Pair<2>& q) { dmin = std::min(dmin, q.r); });
  r.min_distance_over_dx = dmin / dx;
  fmt::print("oscillating plate, H = {} dx: {} periods, mean {:.4f} s (theory 0.254 s, {:+.1f} %), "
             "first amplitude {:.4f} m, worst loss a period {:.1f} %, min distance {:.2f} dx\n",
             H / dx, r.periods, r.period, 100 * (r.period / 0.254 - 1), r.first_amplitude,
             100 * r.worst_decay, r.min_distance_over_dx);
  return r;
}

/// The acceptance criteria of the plate (issue 4): the first period within 10 % of thin-plate
/// theory, no swing more than 10 % below the one a period before, no clumping, over `periods`.
void expect_plate(double dx, double end, int periods) {
  const auto r = oscillating_plate(dx, end);
  ASSERT_GE(r.periods, periods);
  EXPECT_NEAR(r.period / 0.254, 1.0, 0.10);
  EXPECT_LT(r.worst_decay, 0.10);
  EXPECT_GT(r.min_distance_over_dx, 0.5);
}

// Work in progress, labelled validation: at H = 5 dx the swings are irregular (half periods
// 0.120-0.143 s, a swing 0.062 m after one of 0.095 m), at the amplitude of V_f = 0.05 (0.10 m,
// half the plate's length). H = 10 dx over five periods is the acceptance run.
TEST(ElasticValidation, OscillatingPlateThreePeriodsCoarse) {
  expect_plate(0.004, 0.8, 3);
}
TEST(ElasticValidation, OscillatingPlateFivePeriods) {
  expect_plate(0.002, 1.35, 5);
}

} // namespace
