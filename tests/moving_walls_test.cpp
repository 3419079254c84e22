// A tank of water moved as a whole (every wall prescribed, core/prescribed_motion.hpp) with a
// horizontal acceleration a = 0.1 g that starts smoothly (over 2 s, 2.5 sloshing periods, so that
// little sloshing is left, and that fitted out over 1 s): the water is at rest in the tank under
// the effective gravity g - a, its pressure p = rho (g (d_s - y) - a (x - x_c)) (x_c the tank's
// middle, x and y relative to the tank), its surface a plane of slope -a / g, and the walls carry
// that pressure too. d_s = d - dx / 2 is where the projection holds p = 0: the top layer's centres
// (the still tank reads its pressures within 0.1 % of that field). The tank's path is a table of
// the exact motion (the spline's velocity and acceleration: the prescribed motion's own).
#include "isph/io/probes.hpp"
#include "support.hpp"
#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <map>
#include <numbers>

namespace {

constexpr double g = 9.81, rho = 1000.0;
constexpr double dx = 0.01, d = 0.15; ///< the lattice's spacing and the water's depth

/// The tank's position under an acceleration a r(t), r = (1 - cos(pi t / T)) / 2 up to T, then 1.
double tank_position(double t, double a, double T) {
  const double k = std::numbers::pi / T;
  if (t <= T) return 0.5 * a * (0.5 * t * t - (1.0 - std::cos(k * t)) / (k * k));
  const double x1 = tank_position(T, a, T), v1 = 0.5 * a * T;
  return x1 + v1 * (t - T) + 0.5 * a * (t - T) * (t - T);
}

struct Fit {
  double p_floor, dp_dx, dp_dy; ///< p = p_floor + dp_dx (x - x_c) + dp_dy y, fluid off the surface
  double slope;                 ///< of the surface: the highest water of each column, fitted
  double rear, floor, front;    ///< the first wall layer's mean (p - p_exact) / (rho g d), wet part
};

/// Least squares of y = c . (1, u, w) over samples.
struct Plane {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  void add(double u, double w, double y) {
    const Eigen::Vector3d r(1.0, u, w);
    A += r * r.transpose();
    b += y * r;
  }
  Eigen::Vector3d solve() const { return A.ldlt().solve(b); }
};

Fit measure(const isph::Particles<2>& P, double x0, double L, double a) {
  Plane p, surface;
  std::map<long, double> top;
  double err[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  const double xc = x0 + 0.5 * L;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double x = P.x[i][0] - xc, y = P.x[i][1];
    if (P.phase[i] == isph::Phase::Water) {
      const long col = std::lround(std::floor((P.x[i][0] - x0) / dx));
      top[col] = std::max(top.count(col) ? top[col] : -1.0, y);
      if (P.pressure_condition[i] == isph::PressureCondition::Solved) p.add(x, y, P.p[i]);
      continue;
    }
    const double exact = rho * (g * (d - 0.5 * dx - y) - a * x);
    const int wall = y < 0.0 ? (y > -dx && std::abs(x) < 0.5 * L ? 1 : -1)
                     : x < -0.5 * L && x > -0.5 * L - dx ? 0
                     : x > 0.5 * L && x < 0.5 * L + dx   ? 2
                                                         : -1;
    if (wall < 0 || exact < 0.2 * rho * g * d) continue;
    err[wall] += (P.p[i] - exact) / (rho * g * d);
    ++count[wall];
  }
  for (const auto& [col, y] : top)
    if (col > 1 && (col + 2) * dx < L) surface.add((col + 0.5) * dx - 0.5 * L, 0.0, y);
  surface.A(2, 2) = 1.0; // no second variable
  const Eigen::Vector3d c = p.solve(), s = surface.solve();
  return {c[0], c[1], c[2], s[1], err[0] / count[0], err[1] / count[1], err[2] / count[2]};
}

Fit accelerated_tank(double a) {
  const double L = 0.4, ramp = 2.0, end = 3.6;
  isph::LatticeCase<2> lattice(dx);
  const int tank = lattice.container({{0, 0, 0}, {L, 0.3, 0}});
  lattice.box(isph::Region::Water, {{0, 0, 0}, {L, d, 0}});
  lattice.domain({-0.1, -0.1}, {L + 0.1 + tank_position(end, a, ramp) + 0.1, 0.5});
  auto& c = lattice.config();
  c.time.end = end;
  std::vector<double> times, x;
  for (double t = 0.0; t < end + 0.5; t += 0.01)
    times.push_back(t), x.push_back(tank_position(t, a, ramp));
  isph::PrescribedMotion motion;
  motion.body = tank;
  motion.position[0] = isph::MotionSignal::table(times, x);
  c.prescribed.push_back(motion);
  auto sim = testing_support::simulation_of(lattice);
  // A `bodies` probe follows the tank: its centre moves by the path's displacement.
  isph::ProbeSettings where;
  where.bodies = {{"tank", tank}};
  const isph::Probes<2> probe(where, sim->config());
  const double start = probe.measure(sim->context())[0];
  // Some sloshing is left (water hardly damps it: a fifth of a / g in the slope, of the first
  // mode): each quantity is fitted as a constant plus that mode over the window (1.3 periods),
  // whose plain mean would carry a part of a period's oscillation.
  const double k = std::numbers::pi / L, g_eff = std::hypot(g, a);
  const double omega = std::sqrt(g_eff * k * std::tanh(k * d));
  std::array<Plane, 7> fit;
  int samples = 0;
  testing_support::run_until(*sim, end, [&](const isph::StepStats& s) {
    if (s.time < 2.6) return;
    const Fit f = measure(sim->particles(), tank_position(s.time, a, ramp), L, a);
    const double cosine = std::cos(omega * s.time), sine = std::sin(omega * s.time);
    const double values[7] = {f.p_floor, f.dp_dx, f.dp_dy, f.slope, f.rear, f.floor, f.front};
    for (int q = 0; q < 7; ++q)
      fit[q].add(cosine, sine, values[q]);
    ++samples;
  });
  EXPECT_NEAR(probe.measure(sim->context())[0] - start, tank_position(sim->time(), a, ramp), 1e-9);
  const Eigen::Vector3d slope = fit[3].solve();
  const auto level = [&](int q) { return fit[q].solve()[0]; };
  const Fit mean{level(0), level(1), level(2), level(3), level(4), level(5), level(6)};
  fmt::print("accelerated tank, t = 2.6-3.6 s ({} steps; less the sloshing, period {:.3f} s, of "
             "slope amplitude {:.4f}): floor p {:.1f} Pa (exact {:.1f}), dp/dx {:.1f} ({:.1f}), "
             "dp/dy {:.1f} ({:.1f}), surface slope {:.4f} ({:.4f}); walls' first layer (p - exact) "
             "/ (rho g d): rear {:+.4f}, floor {:+.4f}, front {:+.4f}\n",
             samples, 2.0 * std::numbers::pi / omega, std::hypot(slope[1], slope[2]), mean.p_floor,
             rho * g * (d - 0.5 * dx), mean.dp_dx, -rho * a, mean.dp_dy, -rho * g, mean.slope,
             -a / g, mean.rear, mean.floor, mean.front);
  return mean;
}

TEST(MovingWalls, AcceleratedTankHoldsTheEffectiveGravitysHydrostatics) {
  const double a = 0.1 * g;
  const Fit mean = accelerated_tank(a);
  const double p_floor = rho * g * (d - 0.5 * dx);
  EXPECT_NEAR(mean.p_floor, p_floor, 0.03 * p_floor);
  EXPECT_NEAR(mean.dp_dx, -rho * a, 0.02 * rho * a);
  EXPECT_NEAR(mean.dp_dy, -rho * g, 0.02 * rho * g);
  EXPECT_NEAR(mean.slope, -a / g, 0.03 * a / g);
  for (const double e : {mean.rear, mean.floor, mean.front})
    EXPECT_NEAR(e, 0.0, 0.03);
}

// A path that would take a body out of the domain is refused before the run, with the time.
TEST(MovingWalls, APathOutOfTheDomainIsRefusedBeforeTheRun) {
  isph::LatticeCase<2> lattice(dx);
  const int tank = lattice.container({{0, 0, 0}, {0.4, 0.3, 0}});
  lattice.box(isph::Region::Water, {{0, 0, 0}, {0.4, d, 0}});
  lattice.domain({-0.1, -0.1}, {1.0, 0.5});
  lattice.config().time.end = 2.0;
  isph::PrescribedMotion motion;
  motion.body = tank;
  motion.position[0] = isph::MotionSignal::table({0.0, 2.0}, {0.0, 1.0}); // 0.5 m/s
  lattice.config().prescribed.push_back(motion);
  try {
    testing_support::simulation_of(lattice);
    ADD_FAILURE() << "a tank leaving the domain was run";
  } catch (const isph::ConfigError& e) {
    EXPECT_EQ(e.key(), "bodies.0.motion");
    // The container's outermost particles (3 layers beyond x = 0.4: at 0.425) reach x = 1.0 at
    // t = 1.15 s.
    EXPECT_NE(e.why().find("out of the domain at t = 1.15"), std::string::npos) << e.what();
  }
}

} // namespace
