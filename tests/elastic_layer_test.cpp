// The elastic soil (SoilModel::Elastic; elastic.hpp, simulation.cpp): a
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

// The layer, 0.2 m wide and 0.1 m deep at dx = 0.01 m, on a floor 4 layers thick; with
// `water`, water 0.2 m deep on it and the soil's start `initial_stress`.
std::unique_ptr<isph::Simulation<2>>
layer(bool water, isph::InitialStress initial_stress = isph::InitialStress::Geostatic) {
  isph::LatticeCase<2> lattice(0.01);
  auto& soil = lattice.config().soil;
  soil.model = isph::SoilModel::Elastic;
  soil.density = 1540;
  soil.elastic.youngs_modulus = 1.0e6;
  soil.elastic.poisson_ratio = 0.3;
  soil.elastic.initial_stress = initial_stress;
  lattice.config().periodic = {true, false, false};
  lattice.domain({0, -0.04}, {0.2, water ? 0.5 : 0.3});
  lattice.box(isph::Region::Wall, {{0, -0.04}, {0.2, 0}});
  lattice.box(isph::Region::Soil, {{0, 0}, {0.2, 0.1}});
  if (water) lattice.box(isph::Region::Water, {{0, 0.1}, {0.2, 0.3}});
  return testing_support::simulation_of(lattice);
}

// Labelled validation while it fails: measured sigma_yy at mid-depth -758.2 Pa (exact -755.4),
// sigma_xx / sigma_yy 0.4286 (exact), largest settlement 4.9e-6 m (0.09 of loading from zero),
// max |v| 4.2e-3 m/s, but the stress slope 4.8 % steep: the top rows (truncated support, corrected
// kernel gradient) start out of balance and ring.
TEST(ElasticSoilValidation, LayerStaysInGeostaticEquilibrium) {
  const double g = 9.81, Hs = 0.1, rho = 1540, dx = 0.01, E = 1.0e6, nu = 0.3;
  const double K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu)), M = K + 4 * G / 3;
  auto sim = layer(false);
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
      if (P.phase[i] != isph::Phase::ElasticSoil) continue;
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
  testing_support::write_checks(
      "elastic_layer_geostatic",
      "elastic layer at geostatic stress, sigma_yy = -rho g (Hs - y), K0 = nu / (1 - nu)",
      {{"sigma_yy at mid-depth [Pa]", -0.5 * rho * g * Hs, mid},
       {"d sigma_yy / dy [Pa/m]", rho * g, slope},
       {"sigma_xx / sigma_yy", nu / (1 - nu), sxx_ratio}});
  EXPECT_NEAR(mid / (-0.5 * rho * g * Hs), 1.0, 0.03);
  EXPECT_NEAR(slope / (rho * g), 1.0, 0.03);
  EXPECT_NEAR(sxx_ratio, nu / (1 - nu), 0.03);
  EXPECT_LT(worst_settlement, 0.1 * settle_from_zero);
}

// Coupled both ways (couple_to_water): the soil is a moving wall of the water's
// projection and carries the water's pressure on it. Started in equilibrium with the water at
// rest on it, nothing may move: the still-water criteria of the tank (hydrostatic_test.cpp).
TEST(ElasticSoil, StillWaterOnTheLayerStaysStill) {
  const double g = 9.81, Hw = 0.2, dx = 0.01;
  auto sim = layer(true, isph::InitialStress::Geostatic);
  double water_vmax = 0.0, top_drift = 0.0, top0 = 0.0, intercept = 0.0, slope = 0.0;
  int samples = 0;
  const auto top_row = [&] {
    const auto& P = sim->particles();
    double y = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.phase[i] == isph::Phase::ElasticSoil && P.x[i][1] > 0.1 - dx) y += P.x[i][1], ++n;
    return y / n;
  };
  top0 = top_row();
  testing_support::run_until(*sim, 0.3, [&](const isph::StepStats& s) {
    EXPECT_EQ(s.soil_particles, 200u);
    EXPECT_LE(s.coupling_iterations, 30);
    const auto& P = sim->particles();
    double sy = 0, sp = 0, syy = 0, syp = 0;
    int n = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.phase[i] != isph::Phase::Water) continue;
      water_vmax = std::max(water_vmax, P.v[i].norm());
      if (P.pressure_condition[i] != isph::PressureCondition::Solved) continue;
      const double y = P.x[i][1], p = P.p[i];
      sy += y, sp += p, syy += y * y, syp += y * p, ++n;
    }
    const double b = (n * syp - sy * sp) / (n * syy - sy * sy);
    slope += b;
    intercept += (sp - b * sy) / n + b * 0.1; // p at the bed, y = 0.1
    top_drift = std::max(top_drift, std::abs(top_row() - top0));
    ++samples;
  });
  slope /= samples, intercept /= samples;
  const double nu = 0.3, M = 1.0e6 * (1 - nu) / ((1 + nu) * (1 - 2 * nu)); // oedometric modulus
  // The free surface is held at p = 0 on its top row of particles, dx/2 below the water's top.
  const double rho_g = 1000 * g, depth = Hw - 0.5 * dx,
               loaded = rho_g * depth * (0.1 - 0.5 * dx) / M;
  fmt::print("still water on elastic soil: max |v| {:.2e} m/s (criterion {:.2e}), bed pressure "
             "{:.1f} Pa (exact {:.1f}), slope {:.1f} Pa/m ({:.1f}), soil top drift {:.2e} m\n",
             water_vmax, 0.01 * std::sqrt(g * Hw), intercept, rho_g * depth, -slope, rho_g,
             top_drift);
  EXPECT_LT(water_vmax, 0.01 * std::sqrt(g * Hw));
  EXPECT_NEAR(intercept / (rho_g * depth), 1.0, 0.02);
  EXPECT_NEAR(-slope / rho_g, 1.0, 0.02);
  EXPECT_LT(top_drift, 0.1 * loaded); // far below the settlement of loading it (next test)
}

// The water put on a layer that carries only its own weight (initial_stress: self_weight): the
// soil settles by the oedometric strain, the top row by q y_top / M (q = rho_w g Hw,
// M = K + 4G/3), and rings about it at the period of a rod fixed at its foot and carrying the
// water's mass rho_w Hw on its top: beta tan(beta) = rho_s Hs / (rho_w Hw), omega = beta c_p / Hs
// (13.5 ms without the water, 27.2 ms with it). Both need the coupling both ways: the load makes
// the settlement, the water moving with the soil makes the period.
TEST(ElasticSoil, WaterLoadSettlesTheLayerAtTheLoadedPeriod) {
  const double g = 9.81, Hs = 0.1, Hw = 0.2, rho_s = 1540, rho_w = 1000, dx = 0.01;
  const double E = 1.0e6, nu = 0.3, K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
  const double M = K + 4 * G / 3, c_p = std::sqrt(M / rho_s), y_top = Hs - 0.5 * dx;
  double beta = 0.5; // beta tan(beta) = rho_s Hs / (rho_w Hw), by Newton
  for (int k = 0; k < 50; ++k) {
    const double f = beta * std::tan(beta) - rho_s * Hs / (rho_w * Hw);
    beta -= f / (std::tan(beta) + beta / std::pow(std::cos(beta), 2));
  }
  const double period = 2 * M_PI * Hs / (beta * c_p), settlement = rho_w * g * Hw * y_top / M;
  auto sim = layer(true, isph::InitialStress::SelfWeight);
  std::vector<double> t, d;
  const auto top_row = [&] {
    const auto& P = sim->particles();
    double y = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.phase[i] == isph::Phase::ElasticSoil && P.x[i][1] > Hs - dx) y += P.x[i][1], ++n;
    return y / n;
  };
  const double top0 = top_row();
  testing_support::run_until(*sim, 4.5 * period, [&](const isph::StepStats& s) {
    t.push_back(s.time);
    d.push_back(top0 - top_row());
  });
  // Mean settlement, and the period from the upward crossings of it.
  double mean = 0.0, weight = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k)
    mean += 0.5 * (d[k] + d[k - 1]) * (t[k] - t[k - 1]), weight += t[k] - t[k - 1];
  mean /= weight;
  // Upward crossings of the mean, counted only after the signal has been well below it (the
  // surface rows' own jitter rides on the settlement).
  const double band = 0.25 * settlement;
  std::vector<double> crossings;
  bool low = false;
  for (std::size_t k = 1; k < t.size(); ++k) {
    low = low || d[k] < mean - band;
    if (low && d[k - 1] < mean && d[k] >= mean) {
      crossings.push_back(t[k - 1] + (mean - d[k - 1]) / (d[k] - d[k - 1]) * (t[k] - t[k - 1]));
      low = false;
    }
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  // The mean again over whole periods only (the four theoretical periods are not whole ones).
  mean = 0.0, weight = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k - 1] >= crossings.front() && t[k] <= crossings.back())
      mean += 0.5 * (d[k] + d[k - 1]) * (t[k] - t[k - 1]), weight += t[k] - t[k - 1];
  mean /= weight;
  fmt::print("elastic layer under water: mean settlement {:.3e} m (q y / M = {:.3e}), period "
             "{:.2f} ms (theory {:.2f} ms, without water {:.2f} ms)\n",
             mean, settlement, 1e3 * measured, 1e3 * period, 1e3 * 4 * Hs / c_p);
  EXPECT_NEAR(mean / settlement, 1.0, 0.05);
  EXPECT_NEAR(measured / period, 1.0, 0.05);
}

} // namespace
