// Waves from the wavemaker (`wavemaker:`, waves/wave_theory.hpp) against theory, read by the
// scenes' gauges: a regular wave's height and period two and three wavelengths from the paddle
// (assets/scenes/regular_waves_2d.yaml) and what the damping zone reflects; the second harmonic of
// second-order generation (assets/scenes/second_order_waves_2d.yaml); how fast a standing wave
// decays (assets/scenes/standing_wave_2d.yaml); a solitary wave's
// height, shape and speed after it has run 10 depths (assets/scenes/solitary_wave_2d.yaml); a
// solitary wave's run-up on a plane beach (assets/scenes/solitary_runup_beach_2d.yaml).
#include "isph/waves/wave_theory.hpp"
#include "scene_support.hpp"
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>

namespace {

constexpr double g = 9.81;

/// The samples of a gauge's record within [from, to].
struct Window {
  std::vector<double> t, eta;
};

Window window(const std::vector<double>& t, const std::vector<double>& eta, double from,
              double to) {
  Window w;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= from && t[k] <= to) w.t.push_back(t[k]), w.eta.push_back(eta[k]);
  return w;
}

/// The sinusoid of period T that fits a record best by least squares, eta ~ m + Re(z e^(i omega
/// t)): its complex amplitude z. The gauge's readings (the highest particle within dx, plus dx /
/// 2) jump by particles, which the fit averages out where zero crossings would count them as
/// waves.
std::complex<double> harmonic(const Window& w, double T) {
  const double omega = 2 * std::numbers::pi / T;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < w.t.size(); ++k) {
    const Eigen::Vector3d r(1, std::cos(omega * w.t[k]), std::sin(omega * w.t[k]));
    A += r * r.transpose(), b += w.eta[k] * r;
  }
  const Eigen::Vector3d c = A.ldlt().solve(b);
  return {c[1], -c[2]};
}

/// The period of the sinusoid that fits a record best: its amplitude largest, periods searched
/// from 0.9 to 1.1 `near` in steps of 0.02 %.
double fitted_period(const Window& w, double near) {
  double best = -1, period = near;
  for (double T = 0.9 * near; T <= 1.1 * near; T += 2e-4 * near)
    if (const double a = std::abs(harmonic(w, T)); a > best) best = a, period = T;
  return period;
}

/// Two waves of one frequency running along x with wavenumbers ka and kb, from the harmonics z_n
/// at gauges x_n: z_n = a e^(-i ka x_n) + b e^(-i kb x_n) by least squares; their complex
/// amplitudes (a, b).
std::pair<std::complex<double>, std::complex<double>>
two_waves(const std::vector<double>& x, const std::vector<std::complex<double>>& z, double ka,
          double kb) {
  const std::complex<double> i(0, 1);
  Eigen::MatrixXcd A(x.size(), 2);
  Eigen::VectorXcd b(x.size());
  for (std::size_t n = 0; n < x.size(); ++n)
    A(n, 0) = std::exp(-i * ka * x[n]), A(n, 1) = std::exp(-i * kb * x[n]), b(n) = z[n];
  const Eigen::Vector2cd a = (A.adjoint() * A).ldlt().solve(A.adjoint() * b);
  return {a(0), a(1)};
}

/// The incident and the reflected wave of one frequency from the first harmonics z_n at gauges
/// x_n along the flume, z_n = a_i e^(-i k x_n) + a_r e^(i k x_n) by least squares (Mansard &
/// Funke 1980, "The measurement of incident and reflected spectra using a least squares method",
/// Proc. 17th ICCE): a single gauge reads a partial standing wave, whose height swings between
/// (1 - Kr) H and (1 + Kr) H over half a wavelength.
struct SeparatedWave {
  double incident = 0, reflected = 0; ///< the heights, twice the amplitudes [m]
};

SeparatedWave separate(const std::vector<double>& x, const std::vector<std::complex<double>>& z,
                       double k) {
  const auto [incident, reflected] = two_waves(x, z, k, -k);
  return {2 * std::abs(incident), 2 * std::abs(reflected)};
}

/// Where a recorded gauge stands along x.
double gauge_x(const testing_support::ProbeRecord& r, const std::string& name) {
  for (const auto& gauge : r.probes.gauges)
    if (gauge.name == name) return gauge.at[0];
  ADD_FAILURE() << "no gauge " << name;
  return 0;
}

// The measurement itself, on records made from a known partial standing wave: incident height
// 0.05 m, reflected 0.01 m at another phase, a period 0.3 % off the one the harmonics are taken at,
// at the regular-wave scene's four gauges from 2 L, sampled as the probes are (every 0.01 s over
// 10-26 s); then the same records read as a gauge reads them, in whole millimetres.
TEST(WaveRecords, SeparationAndFitRecoverAKnownPartialStandingWave) {
  const double T = 1.2, k = isph::wavenumber(T, 0.3, g), true_T = 1.2036;
  const double incident = 0.05, reflected = 0.01, omega = 2 * std::numbers::pi / true_T;
  const std::vector<double> x = {3.74, 4.18, 4.63, 5.07};
  for (const double step : {0.0, 1e-3}) {
    std::vector<std::complex<double>> z;
    Window first;
    for (const double xn : x) {
      Window w;
      for (double t = 10.0; t <= 26.0; t += 0.01) {
        const double eta = 0.3 + 0.5 * incident * std::cos(omega * t - k * xn + 0.4) +
                           0.5 * reflected * std::cos(omega * t + k * xn - 1.1);
        w.t.push_back(t), w.eta.push_back(step > 0 ? step * std::round(eta / step) : eta);
      }
      z.push_back(harmonic(w, true_T));
      if (first.t.empty()) first = w;
    }
    const SeparatedWave wave = separate(x, z, k);
    const double tolerance = step > 0 ? 0.01 : 1e-9;
    EXPECT_NEAR(wave.incident, incident, tolerance * incident) << step;
    EXPECT_NEAR(wave.reflected, reflected, 5 * tolerance * reflected) << step;
    EXPECT_NEAR(fitted_period(first, T), true_T, 2e-4 * T) << step;
  }
}

// H = 0.05 m, T = 1.2 s over 0.3 m (L = 1.77 m) in a flume of 20 m, over t = 10-26 s (13
// periods: from the wave train's whole height at the farthest gauge to the first return from the
// sponge at the nearest): the incident wave's height at two and three wavelengths within 5 % of
// the target, separated from what comes back by four gauges over three quarters of a wavelength
// from each, and the period at both within 0.5 %; the reflected wave under 10 % of the incident.
TEST(WavesValidation, RegularWaveHasItsHeightAndPeriod) {
  const double H = 0.05, T = 1.2, depth = 0.3, from = 10.0, to = 26.0;
  const double k = isph::wavenumber(T, depth, g);
  const auto G = testing_support::record_probes<2>("regular_waves_2d.yaml", {}, to);
  for (const std::string at : {"eta_2L", "eta_3L"}) {
    const Window own = window(G.t, G.column(at), from, to);
    std::vector<double> x = {gauge_x(G, at)};
    std::vector<std::complex<double>> z = {harmonic(own, T)};
    for (const std::string quarter : {"_q1", "_q2", "_q3"}) {
      x.push_back(gauge_x(G, at + quarter));
      z.push_back(harmonic(window(G.t, G.column(at + quarter), from, to), T));
    }
    const SeparatedWave wave = separate(x, z, k);
    const double period = fitted_period(own, T);
    fmt::print("{}: incident height {:.4f} m ({:+.1f} %), reflected {:.4f} m ({:.1f} % of it); "
               "period {:.4f} s ({:+.2f} %)\n",
               at, wave.incident, 100 * (wave.incident / H - 1), wave.reflected,
               100 * wave.reflected / wave.incident, period, 100 * (period / T - 1));
    EXPECT_NEAR(wave.incident, H, 0.05 * H) << at;
    EXPECT_NEAR(period, T, 0.005 * T) << at;
    EXPECT_LT(wave.reflected, 0.1 * wave.incident) << at;
  }
}

// Second-order generation (assets/scenes/second_order_waves_2d.yaml: H = 0.06 m, T = 2 s over
// 0.3 m, kd = 0.58, a piston with Madsen's second harmonic): the second harmonics read at 25
// gauges from 1 m to 7 m over t = 12-20 s, separated by least squares into the bound wave (2k)
// and a free one (K, (2 omega)^2 = g K tanh Kd): the free one under 15 % of Stokes' bound
// harmonic (with the first-order motion, order: 1, it is 60 %: the two beat along the flume), the
// bound one within 15 % of Stokes' for the incident first harmonic measured.
TEST(WavesValidation, SecondOrderPistonMakesNoFreeSecondHarmonic) {
  const double H = 0.06, T = 2.0, depth = 0.3, from = 12.0, to = 20.0;
  const double k = isph::wavenumber(T, depth, g), K = isph::wavenumber(T / 2, depth, g);
  const auto G = testing_support::record_probes<2>("second_order_waves_2d.yaml", {}, to);
  std::vector<double> x;
  std::vector<std::complex<double>> first, second;
  for (const auto& gauge : G.probes.gauges) {
    const Window w = window(G.t, G.column(gauge.name), from, to);
    x.push_back(gauge.at[0]), first.push_back(harmonic(w, T)), second.push_back(harmonic(w, T / 2));
  }
  ASSERT_EQ(x.size(), 25u);
  const double incident = separate(x, first, k).incident;
  const auto [bound, free] = two_waves(x, second, 2 * k, K);
  const double stokes = isph::stokes_second_harmonic(incident, k, depth);
  fmt::print("second order: incident first harmonic {:.4f} m ({:+.1f} % of H); second harmonics: "
             "bound {:.2f} mm ({:+.1f} % of Stokes' {:.2f} mm for it), free {:.2f} mm ({:.1f} % of "
             "Stokes')\n",
             incident, 100 * (incident / H - 1), 1e3 * std::abs(bound),
             100 * (std::abs(bound) / stokes - 1), 1e3 * stokes, 1e3 * std::abs(free),
             100 * std::abs(free) / stokes);
  EXPECT_LT(std::abs(free), 0.15 * stokes);
  EXPECT_NEAR(std::abs(bound), stokes, 0.15 * stokes);
}

/// The amplitude decay rate [1/s] of the first standing mode (wavenumber k = pi / B) in a 2D tank
/// of length B and depth d by water's viscosity nu: the Stokes layers on the floor and on the two
/// end walls (Keulegan 1959, "Energy dissipation in standing waves in rectangular basins", J.
/// Fluid Mech. 6; a layer under a tangential velocity of amplitude U dissipates
/// rho U^2 sqrt(nu omega / 2) / 2 per unit area) and the irrotational interior, 2 nu k^2 (Lamb
/// 1932, Section 348), over twice the wave's energy rho g a^2 B / 4.
double standing_wave_viscous_decay(double B, double d, double nu) {
  const double k = std::numbers::pi / B, omega = std::sqrt(g * k * std::tanh(k * d));
  const double sh = std::sinh(k * d);
  const double wetted = B / 2 + 2 * (std::sinh(2 * k * d) / (4 * k) - d / 2); // int U^2 / U0^2
  const double layers = 0.5 * std::sqrt(nu * omega / 2) * omega * omega / (sh * sh) * wetted;
  return 2 * layers / (g * B) + 2 * nu * k * k;
}

/// The scene standing_wave_2d.yaml's tank (0.885 m of water 0.3 m deep) and the period of its
/// first mode.
constexpr double standing_length = 0.885, standing_depth = 0.3;
double standing_wave_period() {
  const double k = std::numbers::pi / standing_length;
  return 2 * std::numbers::pi / std::sqrt(g * k * std::tanh(k * standing_depth));
}

/// The standing wave's amplitude over two periods from t0: the mean of the first harmonics at the
/// gauges beside both end walls (its antinodes).
double antinodes_amplitude(const testing_support::ProbeRecord& G, double t0, double T) {
  return 0.5 * (std::abs(harmonic(window(G.t, G.column("left"), t0, t0 + 2 * T), T)) +
                std::abs(harmonic(window(G.t, G.column("right"), t0, t0 + 2 * T), T)));
}

// A standing wave (assets/scenes/standing_wave_2d.yaml: the first mode of 0.885 m of water 0.3 m
// deep, kd = 1.06, the regular-wave flume's wave; left by four periods of shaking, some 25 mm at
// the walls) decays at most three times as fast as water's viscosity damps it (0.0023 1/s),
// read at both walls' antinodes in windows of two periods over t = 4.8-14.4 s (eight periods).
// One run's rate depends on its sequence of steps (0.015-0.039 1/s for one code, docs/waves.md),
// so the rate asserted is the mean of three runs at time.force 0.9, 1 and 1.1 times the default
// (the limit that sets this scene's step). The regular wave's 5 % over three wavelengths
// (WavesValidation.RegularWaveHasItsHeightAndPeriod) needs a rate below about 0.01 1/s (its energy
// takes 4.7 s to run 3 L at the group velocity).
TEST(WavesValidation, StandingWaveDecaysAtItsViscousRate) {
  const double from = 4.8, to = 14.4, T = standing_wave_period();
  const double viscous = standing_wave_viscous_decay(standing_length, standing_depth, 1.0e-6);
  const double default_force = isph::SimulationConfig{}.time.force;
  const std::vector<double> forces{0.9 * default_force, default_force, 1.1 * default_force};
  std::vector<testing_support::Check> checks;
  double mean_rate = 0.0;
  for (const double force : forces) {
    const auto G = testing_support::record_probes<2>("standing_wave_2d.yaml",
                                                     {fmt::format("time.force={}", force)}, to);
    std::vector<double> t, log_amplitude;
    for (double t0 = from; t0 + 2 * T <= to + 1e-9; t0 += 2 * T) {
      t.push_back(t0 + T), log_amplitude.push_back(std::log(antinodes_amplitude(G, t0, T)));
    }
    ASSERT_GE(t.size(), 3u);
    const double rate = -testing_support::least_squares_slope(t, log_amplitude);
    fmt::print("standing wave, time.force {:.3f}: amplitude {:.2f} mm at t = {:.1f} s, {:.2f} mm "
               "at {:.1f} s; decay rate {:.4f} 1/s, {:.1f} times water's viscous {:.4f} 1/s\n",
               force, 1e3 * std::exp(log_amplitude.front()), t.front(),
               1e3 * std::exp(log_amplitude.back()), t.back(), rate, rate / viscous, viscous);
    checks.push_back({fmt::format("decay rate at time.force {:.3f} [1/s]", force), viscous, rate});
    mean_rate += rate / forces.size();
  }
  fmt::print("standing wave: the mean decay rate {:.4f} 1/s, {:.1f} times water's viscous\n",
             mean_rate, mean_rate / viscous);
  checks.push_back({"mean decay rate [1/s]", viscous, mean_rate});
  testing_support::write_checks("standing_wave_decay",
                                "a standing wave's decay rate against water's viscous rate "
                                "(Keulegan 1959's boundary layers and 2 nu k^2)",
                                checks);
  EXPECT_LT(mean_rate, 3 * viscous);
}

// Without the eddy viscosity (water's own 1e-6 m^2/s) the standing wave's surface noise, which a
// wall's water line seeds, grew until the run stopped (t = 5.9-7.4 s, some 1 900 particles over the
// speed limit) with the PPE's divergence in the difference form; split (the scene's
// `pressure.divergence`) it stays bounded: the run reaches t = 9.6 s, the shaking leaves a wave
// of over 20 mm (the sum form throughout left 7 mm) and two periods from t = 7.2 s keep at least
// 80 % of those from 4.8 s (measured 2026-12-25: 23.93 and 22.11 mm, 92 %, on 2 threads;
// docs/method.md, "The PPE's divergence").
TEST(Waves, SplitDivergenceHoldsAStandingWaveWithoutEddyViscosity) {
  const double from = 4.8, T = standing_wave_period();
  const auto G = testing_support::record_probes<2>("standing_wave_2d.yaml",
                                                   {"turbulence.enabled=false"}, from + 4 * T);
  const double first = antinodes_amplitude(G, from, T);
  const double second = antinodes_amplitude(G, from + 2 * T, T);
  fmt::print("standing wave without eddy viscosity: {:.2f} mm over t = {:.1f}-{:.1f} s, {:.2f} mm "
             "over the next two periods ({:.0f} %)\n",
             1e3 * first, from, from + 2 * T, 1e3 * second, 100 * second / first);
  EXPECT_GT(first, 0.02);
  EXPECT_GT(second, 0.8 * first);
}

/// Where `v` is largest (the first such sample).
std::size_t highest_sample(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}

/// The largest value of `v` and its time.
std::pair<double, double> crest_of(const std::vector<double>& t, const std::vector<double>& v) {
  const std::size_t top = highest_sample(v);
  return {t[top], v[top]};
}

/// The highest reading of a gauge above the depth d, and its time by a parabola through the three
/// samples around it (the highest but one sample from either end).
std::pair<double, double> interpolated_crest(const testing_support::ProbeRecord& G,
                                             const std::string& name, double d) {
  const auto& e = G.column(name);
  const std::size_t top = std::clamp<std::size_t>(highest_sample(e), 1, e.size() - 2);
  const double a = e[top - 1], b = e[top], c = e[top + 1], dt = G.t[top + 1] - G.t[top];
  const double shift = 0.5 * (a - c) / (a - 2 * b + c);
  return {G.t[top] + shift * dt, b - d};
}

// H / d = 0.2 over 0.3 m: at the gauge 10 depths from the paddle the crest within 5 % of H, the
// shape within 5 % of H of H sech^2(kappa c (t - t_crest)) over the crest's half-height width
// twice over, and the crest's speed between the 5- and 15-depth gauges within 2 % of
// sqrt(g (d + H)).
TEST(WavesValidation, SolitaryWaveKeepsItsHeightShapeAndSpeed) {
  const double d = 0.3, H = 0.06, c = std::sqrt(g * (d + H)),
               kappa = std::sqrt(3 * H / (4 * d * d * d));
  const auto G = testing_support::record_probes<2>("solitary_wave_2d.yaml", {}, 5.0);
  const auto [t5, h5] = interpolated_crest(G, "eta_5d", d);
  const auto [t10, h10] = interpolated_crest(G, "eta_10d", d);
  const auto [t15, h15] = interpolated_crest(G, "eta_15d", d);
  const double speed = (4.7 - 1.7) / (t15 - t5);
  const auto& e = G.column("eta_10d");
  double worst = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double phase = kappa * c * (G.t[k] - t10);
    if (std::abs(phase) > 1.8) continue; // twice the half-height half-width (0.88)
    const double s = 1 / std::cosh(phase);
    worst = std::max(worst, std::abs(e[k] - d - H * s * s));
  }
  fmt::print("solitary wave: crest {:.4f} / {:.4f} / {:.4f} m at 5 / 10 / 15 depths ({:+.1f} % at "
             "10), speed {:.4f} m/s ({:+.2f} % of sqrt(g (d + H)) = {:.4f}), shape within {:.1f} % "
             "of H\n",
             h5, h10, h15, 100 * (h10 / H - 1), speed, 100 * (speed / c - 1), c, 100 * worst / H);
  EXPECT_NEAR(h10, H, 0.05 * H);
  EXPECT_NEAR(speed, c, 0.02 * c);
  EXPECT_LT(worst, 0.05 * H);
}

// The same wave at a coarse dx = d / 15 over 50 depths: the crest within 5 % of H at 5, 15, 30
// and 50 depths (a laminar bed boundary layer would take some 1.5 % of H over the 50, Keulegan
// 1948). The scene sets the PPE's density-invariance gamma = 0.05: with the default 0.02 the free
// surface's particle noise grew into the wave, 0.073 / 0.084 / 0.102 m at 5 / 15 / 30 depths
// (docs/method.md, "The density-invariance term at the free surface").
TEST(WavesValidation, SolitaryWaveKeepsItsHeightOverFiftyDepthsAtFifteenParticlesADepth) {
  const double d = 0.3, H = 0.06;
  const auto G = testing_support::record_probes<2>("solitary_wave_long_2d.yaml", {});
  for (const std::string at : {"eta_5d", "eta_15d", "eta_30d", "eta_50d"}) {
    const double h = interpolated_crest(G, at, d).second;
    fmt::print("{}: crest {:.4f} m ({:+.1f} % of H)\n", at, h, 100 * (h / H - 1));
    EXPECT_NEAR(h, H, 0.05 * H) << at;
  }
}

// Synolakis (1987): a solitary wave of height H over depth d that does not break runs up a plane
// beach of angle beta to R / d = 2.831 sqrt(cot beta) (H / d)^(5/4) (his laboratory data on
// 1:19.85 lie on it); the wave stays unbroken on the way up while H / d < 0.818
// (cot beta)^(-10/9). The scene (assets/scenes/solitary_runup_beach_2d.yaml): H / d = 0.1 over
// 0.2 m, a beach of 1:5 (unbroken below 0.137) from 10 depths in front of Goring's piston,
// R / d = 0.356 (71 mm, 14 dx at dx = 5 mm). The run-up probe reads the water's edge on the beach:
// its highest within 10 % of the law, and the still shoreline before the wave arrives.
TEST(WavesValidation, SolitaryWaveRunsUpAPlaneBeachAsSynolakisFound) {
  const double d = 0.2, H = 0.02, cot_beta = 5.0;
  const double law = 2.831 * std::sqrt(cot_beta) * std::pow(H / d, 1.25);
  const auto G = testing_support::record_probes<2>("solitary_runup_beach_2d.yaml", {});
  const auto& edge = G.column("runup");
  double highest = -1, at = 0;
  for (std::size_t k = 0; k < edge.size(); ++k)
    if (edge[k] > highest) highest = edge[k], at = G.t[k];
  const double R = (highest - d) / d;
  fmt::print("run-up R / d = {:.4f} at t = {:.2f} s against Synolakis's {:.4f} ({:+.1f} %); the "
             "still shoreline read {:.4f} m\n",
             R, at, law, 100 * (R / law - 1), edge.front());
  testing_support::write_checks(
      "runup_plane_beach",
      "solitary wave H/d = 0.1 up a plane beach of 1:5, against Synolakis (1987), R/d = 2.831 "
      "sqrt(cot beta) (H/d)^(5/4)",
      {{"run-up R/d", law, R}});
  EXPECT_NEAR(edge.front(), d, 1e-9);
  EXPECT_NEAR(R, law, 0.1 * law);
}

/// The laboratory's gauge records (tests/reference/usace_bp05/ts3X.txt: a header, then rows of
/// the time and gauges 4-10 [m]).
struct GaugeRecord {
  std::vector<double> t;
  std::array<std::vector<double>, 7> eta;
};

GaugeRecord read_usace_gauges(const std::string& file) {
  std::ifstream in(std::string(ISPH_VALIDATION_DIR) + "/usace_bp05/" + file);
  EXPECT_TRUE(in.good()) << file;
  GaugeRecord r;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double t = 0;
    std::array<double, 7> e{};
    if (!(row >> t)) continue; // the header's lines
    bool full = true;
    for (double& v : e)
      full = full && static_cast<bool>(row >> v);
    if (!full) continue;
    r.t.push_back(t);
    for (std::size_t k = 0; k < 7; ++k)
      r.eta[k].push_back(e[k]);
  }
  return r;
}

/// The USACE benchmark (Briggs et al. 1995) run from the laboratory's paddle trajectory: the
/// crest at gauges 4-10 against the measured ones (the clocks aligned on gauge 4's crest), within
/// 10 % and 0.2 s, and the highest run-up on the wall against the measured R / d0, within 15 %.
void check_usace(const std::string& scene, const std::string& record, double measured_runup,
                 const std::string& name) {
  std::vector<testing_support::Check> checks;
  const double d0 = 0.218;
  const auto G = testing_support::record_probes<2>(scene, {});
  const GaugeRecord lab = read_usace_gauges(record);
  const char* names[] = {"g4", "g5", "g6", "g7", "g8", "g9", "g10"};
  // The still level the gauges read (the lattice fills the depth to a whole number of layers).
  const double still = G.column("g4").front();
  const double shift = crest_of(lab.t, lab.eta[0]).first - crest_of(G.t, G.column("g4")).first;
  for (std::size_t k = 0; k < 7; ++k) {
    std::vector<double> eta = G.column(names[k]);
    for (double& e : eta)
      e -= G.column(names[k]).front();
    const auto [t_sim, h_sim] = crest_of(G.t, eta);
    const auto [t_lab, h_lab] = crest_of(lab.t, lab.eta[k]);
    fmt::print("{}: crest {:.4f} m at {:.2f} s, measured {:.4f} m at {:.2f} s ({:+.1f} %, {:+.2f} "
               "s)\n",
               names[k], h_sim, t_sim + shift, h_lab, t_lab, 100 * (h_sim / h_lab - 1),
               t_sim + shift - t_lab);
    checks.push_back({fmt::format("{} crest [m]", names[k]), h_lab, h_sim});
    EXPECT_NEAR(h_sim, h_lab, 0.1 * h_lab) << names[k];
    EXPECT_NEAR(t_sim + shift, t_lab, 0.2) << names[k];
  }
  const double R = (crest_of(G.t, G.column("wall")).second - still) / d0;
  fmt::print("run-up on the wall R / d0 = {:.3f}, measured {:.2f} ({:+.1f} %)\n", R, measured_runup,
             100 * (R / measured_runup - 1));
  checks.push_back({"run-up on the wall R/d0", measured_runup, R});
  testing_support::write_checks(name,
                                "USACE solitary wave on a composite beach and a vertical wall "
                                "(Briggs et al. 1995), the laboratory's gauges and run-up",
                                checks);
  EXPECT_NEAR(R, measured_runup, 0.15 * measured_runup);
}

// Case A (H / d0 = 0.039, not breaking): R / d0 = 0.13 measured. H is 8.5 mm: the scene's
// dx = 3 mm (H = 2.8 dx), some 310 k particles, hours on a workstation.
TEST(WavesValidation, UsaceCaseAGaugesAndRunUp) {
  check_usace("usace_wall_runup_case_a_2d.yaml", "ts3a.txt", 0.13, "usace_case_a");
}

// Case B (H / d0 = 0.264, breaking before the wall): R / d0 = 2.10 measured.
TEST(WavesValidation, UsaceCaseBGaugesAndRunUp) {
  check_usace("usace_wall_runup_case_b_2d.yaml", "ts3b.txt", 2.10, "usace_case_b");
}

} // namespace
