// The elastic soil in a scene (materials.soil.model: elastic; elastic.hpp, simulation.cpp): a
// layer (Hs = 0.1 m, 1540 kg/m^3, E = 1 MPa, nu = 0.3) on a rigid floor, periodic along x, so that
// the exact answer is one-dimensional: sigma_yy(y) = -rho_s g (Hs - y), sigma_xx = K0 sigma_yy.
// The layer starts from the geostatic stress (ElasticSolid::prestress_geostatic); it must stay
// there: the stress field, and a settlement far below the one of loading it from zero,
// rho_s g Hs^2 / (2 M), M = K + 4G/3 (which a run without the initial stress rings about).
#include "support.hpp"
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

const char* layer_scene = R"(
dimension: 2
dx: 0.01
domain: {lo: [0, -0.04], hi: [0.2, 0.3], periodic: [true, false]}
materials:
  soil: {model: elastic, density: 1540, youngs_modulus: 1.0e6, poisson_ratio: 0.3}
bodies:
  - {kind: wall, box: {lo: [0, -0.04], hi: [0.2, 0]}}
  - {kind: soil, box: {lo: [0, 0], hi: [0.2, 0.1]}}
time: {end: 0.3, output_interval: 0.3}
)";

// Labelled validation while it fails: measured sigma_yy at mid-depth -758.2 Pa (exact -755.4),
// sigma_xx / sigma_yy 0.4286 (exact), largest settlement 4.9e-6 m (0.09 of loading from zero),
// max |v| 4.2e-3 m/s, but the stress slope 4.8 % steep: the top rows (truncated support, corrected
// kernel gradient) start out of balance and ring.
TEST(ElasticSoilValidation, LayerStaysInGeostaticEquilibrium) {
  const double g = 9.81, Hs = 0.1, rho = 1540, dx = 0.01, E = 1.0e6, nu = 0.3;
  const double K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu)), M = K + 4 * G / 3;
  auto sim = testing_support::make_simulation<2>(layer_scene);
  std::vector<double> y0(sim->particles().size());
  for (std::size_t i = 0; i < y0.size(); ++i)
    y0[sim->particles().id[i]] = sim->particles().x[i][1];
  double worst_settlement = 0.0, vmax = 0.0, mid = 0.0, slope = 0.0, sxx_ratio = 0.0;
  int samples = 0;
  testing_support::run_until(*sim, 0.3, [&](const isph::StepStats& s) {
    EXPECT_EQ(s.soil_particles, 200u); // 20 x 10, conserved
    const auto& P = sim->particles();
    double m = 0.0, top = 0.0, sy = 0.0, ss = 0.0, syy = 0.0, sys = 0.0, sxx = 0.0;
    int n_mid = 0, n_top = 0, n = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.phase[i] != isph::Phase::Solid) continue;
      vmax = std::max(vmax, P.v[i].norm());
      const double y = y0[P.id[i]], s_yy = P.stress[i](1, 1);
      if (std::abs(y - 0.5 * Hs) < 0.6 * dx) m += s_yy, sxx += P.stress[i](0, 0), ++n_mid;
      if (y > Hs - dx) top += y - P.x[i][1], ++n_top;
      if (y > 3 * dx && y < Hs - 3 * dx) sy += y, ss += s_yy, syy += y * y, sys += y * s_yy, ++n;
    }
    worst_settlement = std::max(worst_settlement, std::abs(top / n_top));
    mid += m / n_mid;
    sxx_ratio += sxx / m;
    slope += (n * sys - sy * ss) / (n * syy - sy * sy);
    ++samples;
  });
  mid /= samples, slope /= samples, sxx_ratio /= samples;
  const double settle_from_zero = 0.5 * rho * g * Hs * Hs / M;
  fmt::print("elastic layer: sigma_yy mid {:.1f} Pa (exact {:.1f}), slope {:.1f} Pa/m ({:.1f}), "
             "sigma_xx / sigma_yy {:.4f} ({:.4f}), largest settlement {:.2e} m (loaded from zero: "
             "{:.2e}), max |v| {:.2e} m/s\n",
             mid, -0.5 * rho * g * Hs, slope, rho * g, sxx_ratio, nu / (1 - nu), worst_settlement,
             settle_from_zero, vmax);
  EXPECT_NEAR(mid / (-0.5 * rho * g * Hs), 1.0, 0.03);
  EXPECT_NEAR(slope / (rho * g), 1.0, 0.03);
  EXPECT_NEAR(sxx_ratio, nu / (1 - nu), 0.03);
  EXPECT_LT(worst_settlement, 0.1 * settle_from_zero);
}

TEST(ElasticSoil, WithWaterIsRefusedWithAReason) {
  // Water on the layer, appended to the bodies list.
  std::string yaml = layer_scene;
  yaml.insert(yaml.find("time:"), "  - {kind: water, box: {lo: [0, 0.1], hi: [0.2, 0.2]}}\n");
  try {
    testing_support::make_simulation<2>(yaml);
    FAIL() << "elastic soil with water was accepted";
  } catch (const isph::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("elastic"), std::string::npos) << e.what();
  }
}

} // namespace
