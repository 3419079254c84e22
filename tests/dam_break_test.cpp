// Dry dam break against Martin & Moyce (1952), Phil. Trans. R. Soc. A 244:312-324, Tables 2 and 6
// (tests/reference/martin_moyce_1952_*.csv, whose header lines name the source). The column is
// released at once, the experiment's by a gate that takes time to lift, which delays the
// experiment's front by a time no instant release can have: what the method must give is the
// front's speed dZ/dT over 1.5 <= T <= 3.3 (T = t sqrt(2 g / a)) within 3 %, and the front
// within 5 % of the experiment there once shifted by the fitted delay (reported), and the
// residual column height H = h / 2a within 0.05 (5 % of the initial height) over the tabulated
// range (tau = t sqrt(g / a)).
//
// The front is the surge's tip, a film one or two particles thick, and its speed in one run
// depends on the sequence of steps: over cfl 0.36-0.44 one run's speed error reads -0.4 to
// +3.1 % at a/40 (+0.7 to +5.6 % at a/60), the shifted front and the height hardly at all
// (docs/weak_points.md). So the case runs at the default cfl and 10 % either side, the speed is
// asserted on the three runs' mean and the front and height on every run. The error at every
// tabulated point (the default cfl's run) is printed and written to validation-results/ with the
// measured curves.
#include "support.hpp"
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

namespace {

constexpr double a = 0.05715, g = 9.81;

struct Sample {
  double t, front, height;
};

/// The dam break at a/per_a, stepped at `cfl`: the front and the residual height after every step.
std::vector<Sample> run_dam_break(int per_a, double cfl) {
  const double dx = a / per_a;
  isph::LatticeCase<2> lattice(dx);
  lattice.config().time.cfl = cfl;
  lattice.domain({-0.01, -0.01}, {8 * a + 0.01, 1.0});
  lattice.container({{0, 0}, {8 * a, 16 * a}});
  lattice.box(isph::Region::Water, {{0, 0}, {a, 2 * a}});
  auto sim = testing_support::simulation_of(lattice);
  std::vector<Sample> out;
  auto measure = [&] {
    const auto& P = sim->particles();
    double front = 0.0, height = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.phase[i] != isph::Phase::Water) continue;
      front = std::max(front, P.x[i][0]);
      if (P.x[i][0] < dx) height = std::max(height, P.x[i][1]);
    }
    // Particles are centred dx/2 inside the fluid they stand for.
    out.push_back({sim->time(), front + 0.5 * dx, height + 0.5 * dx});
  };
  measure();
  testing_support::run_until(*sim, 0.6, [&](const isph::StepStats&) { measure(); });
  return out;
}

double interpolate(const std::vector<Sample>& s, double t, double Sample::*field) {
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s[k].t >= t) {
      const double w = (t - s[k - 1].t) / (s[k].t - s[k - 1].t);
      return (1 - w) * s[k - 1].*field + w * s[k].*field;
    }
  return s.back().*field;
}

/// One run against the experiment: its front speed's error, the gate's fitted delay (in T), the
/// worst front error after that delay and before it (not asserted), and the worst residual height
/// error; `cmp` (else null) gets every tabulated point's error, and they are printed.
struct Comparison {
  double speed_exp, speed_sim, speed_err, delay, shifted_front, worst_front, worst_height;
};

Comparison compare_with_experiment(const std::vector<Sample>& s, std::ofstream* cmp) {
  Comparison c{};
  std::vector<double> Ts, Z_exp, Z_sim; // the tested range, for the front speed
  for (const auto& row : testing_support::read_reference("martin_moyce_1952_front.csv")) {
    const double T = row[0], Z = row[1];
    const double sim = interpolate(s, T / std::sqrt(2 * g / a), &Sample::front) / a;
    const double err = (sim - Z) / Z;
    if (cmp) {
      fmt::print("front  T = {:.2f}: experiment Z = {:.2f}, ISPH {:.3f}, error {:+.1f} %{}\n", T, Z,
                 sim, 100 * err, T >= 1.5 ? "" : " (gate, not tested)");
      *cmp << "front," << T << "," << Z << "," << sim << "," << err << "\n";
    }
    if (T < 1.5 || T > 3.3) continue;
    c.worst_front = std::max(c.worst_front, std::abs(err));
    Ts.push_back(T);
    Z_exp.push_back(Z);
    Z_sim.push_back(sim);
  }
  // Front speed dZ/dT (least-squares slope over the tested range): independent of when the
  // experiment's gate let the column go, which shifts the curve in T but not its slope.
  c.speed_exp = testing_support::least_squares_slope(Ts, Z_exp);
  c.speed_sim = testing_support::least_squares_slope(Ts, Z_sim);
  c.speed_err = (c.speed_sim - c.speed_exp) / c.speed_exp;
  // The gate's delay: the shift in T of the simulated front that fits the experiment best
  // (least squares over the tested range, searched in steps of 0.001), and the worst error after
  // it.
  const auto misfit = [&](double shift, bool worst) {
    double sum = 0.0, max = 0.0;
    for (std::size_t k = 0; k < Ts.size(); ++k) {
      const double t = (Ts[k] - shift) / std::sqrt(2 * g / a);
      const double err = (interpolate(s, t, &Sample::front) / a - Z_exp[k]) / Z_exp[k];
      sum += err * err;
      max = std::max(max, std::abs(err));
    }
    return worst ? max : sum;
  };
  for (double shift = 0.0; shift <= 1.0; shift += 0.001)
    if (misfit(shift, false) < misfit(c.delay, false)) c.delay = shift;
  c.shifted_front = misfit(c.delay, true);
  for (const auto& row : testing_support::read_reference("martin_moyce_1952_height.csv")) {
    const double tau = row[0], H = row[1];
    const double sim = interpolate(s, tau / std::sqrt(g / a), &Sample::height) / (2 * a);
    if (cmp) {
      fmt::print("height tau = {:.2f}: experiment H = {:.2f}, ISPH {:.3f}, error {:+.3f} "
                 "({:+.1f} %)\n",
                 tau, H, sim, sim - H, 100 * (sim - H) / H);
      *cmp << "height," << tau << "," << H << "," << sim << "," << sim - H << "\n";
    }
    c.worst_height = std::max(c.worst_height, std::abs(sim - H));
  }
  return c;
}

TEST(DamBreakValidation, MartinMoyceFrontAndHeight) {
  const int per_a = 40;
  const double default_cfl = isph::SimulationConfig{}.time.cfl;
  const auto dir = testing_support::results_dir();
  std::ofstream cmp(dir / "dam_break_vs_martin_moyce.csv");
  cmp << "quantity,T_or_tau,experiment,simulation,error\n";
  double mean_speed_sim = 0.0, speed_exp = 0.0;
  const std::vector<double> cfls{0.9 * default_cfl, default_cfl, 1.1 * default_cfl};
  for (const double cfl : cfls) {
    const auto s = run_dam_break(per_a, cfl);
    const bool shown = cfl == default_cfl;
    if (shown) {
      auto f = testing_support::result_csv(
          "dam_break_measured.csv",
          fmt::format("2D ISPH dry dam break, a = 0.05715 m, dx = a/{}, cfl {}", per_a, cfl));
      f << "T,Z,tau,H\n";
      for (const auto& x : s)
        f << x.t * std::sqrt(2 * g / a) << "," << x.front / a << "," << x.t * std::sqrt(g / a)
          << "," << x.height / (2 * a) << "\n";
    }
    const auto c = compare_with_experiment(s, shown ? &cmp : nullptr);
    fmt::print("cfl {:.2f}: front speed dZ/dT over 1.5 <= T <= 3.3: experiment {:.3f}, ISPH "
               "{:.3f}, error {:+.1f} %; the experiment's fitted delay {:.3f} in T ({:.4f} s), "
               "after which the worst front error is {:.1f} % ({:.1f} % before it, not "
               "asserted); worst height error {:.3f} of the initial height\n",
               cfl, c.speed_exp, c.speed_sim, 100 * c.speed_err, c.delay,
               c.delay / std::sqrt(2 * g / a), 100 * c.shifted_front, 100 * c.worst_front,
               c.worst_height);
    cmp << "front_speed_at_cfl," << cfl << "," << c.speed_exp << "," << c.speed_sim << ","
        << c.speed_err << "\n";
    if (shown) {
      cmp << "fitted_delay_T,,0," << c.delay << ",\n";
      cmp << "front_after_delay,,0," << c.shifted_front << ",\n";
    }
    mean_speed_sim += c.speed_sim / cfls.size();
    speed_exp = c.speed_exp;
    EXPECT_LT(c.shifted_front, 0.05) << "cfl " << cfl;
    EXPECT_LT(c.worst_height, 0.05) << "cfl " << cfl;
  }
  const double mean_speed_err = (mean_speed_sim - speed_exp) / speed_exp;
  fmt::print("front speed, the mean over cfl {:.2f}: error {:+.1f} %\n", fmt::join(cfls, ", "),
             100 * mean_speed_err);
  cmp << "front_speed,," << speed_exp << "," << mean_speed_sim << "," << mean_speed_err << "\n";
  EXPECT_LT(std::abs(mean_speed_err), 0.03);
}

} // namespace
