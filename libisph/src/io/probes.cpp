#include "isph/io/probes.hpp"
#include "isph/core/operators.hpp"
#include "isph/io/output.hpp"
#include "isph/pressure/water_load.hpp"
#include <Eigen/Dense>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <set>

namespace isph {

const std::vector<Setting<ProbeSettings>>& probe_settings() {
  using S = ProbeSettings;
  static const std::vector<Setting<S>> table = {
      setting<S, &S::interval>("probes.interval", "s", "time between the rows of probes.csv",
                               at_least(0, "0: every step")),
      setting<S, &S::response_time>(
          "probes.response_time", "s",
          "the pressure sensors' response time, over which their _mean columns average",
          at_least(0, "0: the row's own pressure")),
  };
  return table;
}

void validate(const ProbeSettings& s, const SimulationConfig& c, int bodies) {
  const auto fail = [](const std::string& key, const std::string& why) {
    throw ConfigError(key, why);
  };
  check_bounds(probe_settings(), s);
  std::set<std::string> names;
  const auto check_name = [&](const std::string& key, const std::string& name) {
    if (name.empty()) fail(key + ".name", "missing: every probe has a name (a CSV column)");
    if (!is_column_name(name))
      fail(key + ".name",
           fmt::format("'{}' has a comma, quote or space; use letters, digits, _", name));
    if (!names.insert(name).second) fail(key + ".name", fmt::format("'{}' is used twice", name));
  };
  const auto check_point = [&](const std::string& key, const std::array<double, 3>& x) {
    for (int a = 0; a < c.dim; ++a)
      if (!(x[a] >= c.domain_lo[a] && x[a] <= c.domain_hi[a]))
        fail(key, fmt::format("lies outside the domain (axis {}: {:g} not in [{:g}, {:g}])", a,
                              x[a], c.domain_lo[a], c.domain_hi[a]));
  };
  for (std::size_t k = 0; k < s.pressure.size(); ++k) {
    const auto& p = s.pressure[k];
    const std::string key = fmt::format("probes.pressure.{}", k);
    check_name(key, p.name);
    check_point(key + ".at", p.at);
    if (!(p.size >= 0.0)) fail(key + ".size", "must not be negative (0: a point sensor)");
    double n2 = 0.0;
    for (int a = 0; a < c.dim; ++a)
      n2 += p.normal[a] * p.normal[a];
    if (p.size > 0.0 && std::abs(std::sqrt(n2) - 1.0) > 1e-6)
      fail(key + ".normal", "a sensor with a size needs the wall's unit normal (its face lies "
                            "across it), e.g. [-1, 0] on a wall facing -x");
  }
  for (std::size_t k = 0; k < s.velocity.size(); ++k) {
    const std::string key = fmt::format("probes.velocity.{}", k);
    check_name(key, s.velocity[k].name);
    check_point(key + ".at", s.velocity[k].at);
  }
  for (std::size_t k = 0; k < s.gauges.size(); ++k) {
    const std::string key = fmt::format("probes.gauges.{}", k);
    check_name(key, s.gauges[k].name);
    auto at = s.gauges[k].at;
    const int up = c.vertical_axis();
    at[up] = 0.5 * (c.domain_lo[up] + c.domain_hi[up]); // only the horizontal position counts
    check_point(key + ".at", at);
  }
  const auto check_box = [&](const std::string& key, const std::array<double, 3>& lo,
                             const std::array<double, 3>& hi) {
    for (int a = 0; a < c.dim; ++a)
      if (!(lo[a] < hi[a])) fail(key, "needs lo < hi on every axis");
  };
  for (std::size_t k = 0; k < s.runup.size(); ++k) {
    const std::string key = fmt::format("probes.runup.{}", k);
    check_name(key, s.runup[k].name);
    check_box(key, s.runup[k].lo, s.runup[k].hi);
  }
  const auto check_body = [&](const std::string& key, int body) {
    if (body < 0 || body >= bodies)
      fail(key + ".body",
           fmt::format("{} is not a body of the scene (bodies 0 to {})", body, bodies - 1));
  };
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    const std::string key = fmt::format("probes.bodies.{}", k);
    check_name(key, s.bodies[k].name);
    check_body(key, s.bodies[k].body);
  }
  for (std::size_t k = 0; k < s.loads.size(); ++k) {
    const auto& l = s.loads[k];
    const std::string key = fmt::format("probes.loads.{}", k);
    check_name(key, l.name);
    check_body(key, l.body);
    if (l.region) check_box(key + ".region", l.lo, l.hi);
  }
}

namespace {

template <int D>
Vec<D> vec(const std::array<double, 3>& a) {
  Vec<D> v;
  for (int k = 0; k < D; ++k)
    v[k] = a[k];
  return v;
}

/// Whether x lies in the box [lo, hi].
template <int D>
bool inside(const Vec<D>& x, const Vec<D>& lo, const Vec<D>& hi) {
  return (x - lo).minCoeff() >= 0.0 && (hi - x).minCoeff() >= 0.0;
}

/// Whether fluid particle i is the water's edge on a solid: a boundary particle (a wall's or a
/// structure's) and at least two fluid particles within `reach` (a lone particle or a pair
/// sliding on a wall is not the edge of the water).
template <int D>
bool edge_on_solid(const SphContext<D>& c, std::size_t i, double reach) {
  bool solid = false;
  int fluid = 0;
  c.for_each_pair(i, [&](const Pair<D>& q) {
    if (q.r >= reach) return;
    if (is_fluid(c.particles.phase[q.j]))
      ++fluid;
    else
      solid = true;
  });
  return solid && fluid >= 2;
}

/// The fluid particles within radius of x (brute force: a probe reads a few points a step).
template <int D>
std::vector<std::size_t> fluid_near(const SphContext<D>& c, const Vec<D>& x, double radius) {
  const auto& P = c.particles;
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < P.size(); ++j)
    if (is_fluid(P.phase[j]) && c.domain.separation(P.x[j], x).squaredNorm() < radius * radius)
      out.push_back(j);
  return out;
}

/// The weights w_j of the first-order moving-least-squares interpolant at x over `near`
/// (probes.hpp), or Shepard's where the moments are singular; empty where no particle is within
/// the support.
template <int D>
std::vector<std::pair<std::size_t, double>>
interpolation_weights(const SphContext<D>& c, const Vec<D>& x,
                      const std::vector<std::size_t>& near) {
  using Mat1 = Eigen::Matrix<double, D + 1, D + 1>;
  using Vec1 = Eigen::Matrix<double, D + 1, 1>;
  const double radius = c.kernel.support();
  std::vector<std::pair<std::size_t, double>> w;
  std::vector<Vec1> basis;
  Mat1 M = Mat1::Zero();
  double sum = 0.0;
  for (const std::size_t j : near) {
    const Vec<D> d = c.domain.separation(c.particles.x[j], x);
    const double r = d.norm();
    if (r >= radius) continue;
    const double wj = c.volume(j) * c.kernel.W(r);
    Vec1 e;
    e[0] = 1.0;
    e.template tail<D>() = d / c.kernel.h(); // scaled, so that M is well conditioned
    w.emplace_back(j, wj);
    basis.push_back(e);
    M += wj * e * e.transpose();
    sum += wj;
  }
  if (w.empty()) return w;
  const Eigen::FullPivLU<Mat1> lu(M);
  if (lu.rank() == D + 1 && lu.rcond() > 1e-6) {
    // f(x) = e0^T M^-1 sum_j w_j e_j f_j
    const Vec1 row = lu.solve(Vec1::Unit(0));
    for (std::size_t k = 0; k < w.size(); ++k)
      w[k].second *= row.dot(basis[k]);
  } else {
    for (auto& [j, wj] : w)
      wj /= sum;
  }
  return w;
}

/// The sample points of a sensor's face: 5 across a segment (2D), 21 of a 5 x 5 grid within a
/// disc (3D), at the midpoints of equal parts.
template <int D>
std::vector<Vec<D>> face_points(const PressureProbe& p) {
  const Vec<D> centre = vec<D>(p.at);
  if (p.size <= 0.0) return {centre};
  const Vec<D> n = vec<D>(p.normal).normalized();
  std::vector<Vec<D>> out;
  const double step = p.size / 5.0;
  if constexpr (D == 2) {
    const Vec<D> t(-n[1], n[0]);
    for (int k = -2; k <= 2; ++k)
      out.push_back(centre + k * step * t);
  } else {
    const Vec<D> t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    for (int k = -2; k <= 2; ++k)
      for (int l = -2; l <= 2; ++l)
        if ((k * k + l * l) * step * step <= 0.25 * p.size * p.size)
          out.push_back(centre + k * step * t1 + l * step * t2);
  }
  return out;
}

template <int D>
double moment_z(const Vec<D>& r, const Vec<D>& f) {
  if constexpr (D == 2)
    return r[0] * f[1] - r[1] * f[0];
  else
    return 0.0;
}

} // namespace

template <int D>
std::vector<std::string> Probes<D>::columns() const {
  std::vector<std::string> out;
  const char* axis[] = {"x", "y", "z"};
  for (const auto& p : s_.pressure)
    out.push_back(p.name);
  for (const auto& v : s_.velocity)
    for (int a = 0; a < D; ++a)
      out.push_back(v.name + "_" + axis[a]);
  for (const auto& g : s_.gauges)
    out.push_back(g.name);
  for (const auto& u : s_.runup)
    out.push_back(u.name);
  for (const auto& b : s_.bodies)
    for (int a = 0; a < D; ++a)
      out.push_back(b.name + "_" + axis[a]);
  for (const auto& l : s_.loads) {
    for (int a = 0; a < D; ++a)
      out.push_back(l.name + "_f" + axis[a]);
    if (D == 2)
      out.push_back(l.name + "_m");
    else
      for (int a = 0; a < D; ++a)
        out.push_back(l.name + "_m" + axis[a]);
  }
  return out;
}

template <int D>
std::vector<std::string> Probes<D>::units() const {
  std::vector<std::string> out(s_.pressure.size(), "Pa");
  out.insert(out.end(), D * s_.velocity.size(), "m/s");
  out.insert(out.end(), s_.gauges.size() + s_.runup.size() + D * s_.bodies.size(), "m");
  const std::string per_width = D == 2 ? "/m" : "";
  for (std::size_t l = 0; l < s_.loads.size(); ++l) {
    out.insert(out.end(), D, "N" + per_width);
    out.insert(out.end(), D == 2 ? 1 : D, "N m" + per_width);
  }
  return out;
}

template <int D>
std::vector<double> Probes<D>::measure(const SphContext<D>& c) const {
  const auto& P = c.particles;
  const double support = c.kernel.support();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> out;
  for (const auto& p : s_.pressure) {
    const std::vector<std::size_t> near = fluid_near(c, vec<D>(p.at), 0.5 * p.size + support);
    double sum = 0.0;
    const std::vector<Vec<D>> points = face_points<D>(p);
    for (const Vec<D>& x : points)
      for (const auto& [j, w] : interpolation_weights(c, x, near))
        sum += w * P.p[j];
    out.push_back(sum / static_cast<double>(points.size()));
  }
  for (const auto& v : s_.velocity) {
    const Vec<D> x = vec<D>(v.at);
    const auto weights = interpolation_weights(c, x, fluid_near(c, x, support));
    Vec<D> u = Vec<D>::Zero();
    for (const auto& [j, w] : weights)
      u += w * P.v[j];
    for (int a = 0; a < D; ++a)
      out.push_back(weights.empty() ? nan : u[a]);
  }
  // The top of the cell (+ dx / 2) of the highest fluid particle that `counts`; NaN if none.
  const auto highest = [&](const auto& counts) {
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < P.size(); ++j)
      if (is_fluid(P.phase[j]) && P.x[j][up_] > top && counts(j)) top = P.x[j][up_];
    return std::isfinite(top) ? top + 0.5 * dx_ : nan;
  };
  for (const auto& g : s_.gauges) {
    const Vec<D> x = vec<D>(g.at);
    out.push_back(highest([&](std::size_t j) {
      Vec<D> d = c.domain.separation(P.x[j], x);
      d[up_] = 0.0;
      return d.norm() < dx_ && kernel_sum(c, j) >= 0.5;
    }));
  }
  for (const auto& u : s_.runup) {
    const Vec<D> lo = vec<D>(u.lo), hi = vec<D>(u.hi);
    out.push_back(highest(
        [&](std::size_t j) { return inside(P.x[j], lo, hi) && edge_on_solid(c, j, 1.5 * dx_); }));
  }
  for (const auto& b : s_.bodies) {
    const Vec<D> centre = body_centre(P, b.body);
    out.insert(out.end(), centre.data(), centre.data() + D);
  }
  for (const auto& l : s_.loads) {
    const Vec<D> about = vec<D>(l.about), lo = vec<D>(l.lo), hi = vec<D>(l.hi);
    Vec<D> force = Vec<D>::Zero();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (is_fluid(P.phase[i]) || P.body[i] != l.body) continue;
      if (l.region && !inside(P.x[i], lo, hi)) continue;
      const Vec<D> f = water_load(c, i);
      const Vec<D> r = P.x[i] - about;
      force += f;
      if constexpr (D == 3)
        moment += r.cross(f);
      else
        moment[2] += moment_z<D>(r, f);
    }
    for (int a = 0; a < D; ++a)
      out.push_back(force[a]);
    if (D == 2)
      out.push_back(moment[2]);
    else
      for (int a = 0; a < 3; ++a)
        out.push_back(moment[a]);
  }
  return out;
}

namespace {
/// `plain` (one entry per column of Probes) with the two entries of `extra(k)` after each
/// pressure sensor k's.
template <class T, class Extra>
std::vector<T> after_each_pressure(const std::vector<T>& plain, std::size_t pressures,
                                   const Extra& extra) {
  std::vector<T> out;
  for (std::size_t k = 0; k < plain.size(); ++k) {
    out.push_back(plain[k]);
    if (k >= pressures) continue;
    const std::array<T, 2> more = extra(k);
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}
} // namespace

template <int D>
std::vector<std::string> ProbeSeries<D>::columns() const {
  const auto plain = probes_.columns();
  return after_each_pressure(plain, pressures_, [&](std::size_t k) {
    return std::array<std::string, 2>{plain[k] + "_mean", plain[k] + "_impulse"};
  });
}

template <int D>
std::vector<std::string> ProbeSeries<D>::units() const {
  return after_each_pressure(probes_.units(), pressures_, [](std::size_t) {
    return std::array<std::string, 2>{"Pa", "Pa s"};
  });
}

template <int D>
std::vector<double> ProbeSeries<D>::row(double t, const SphContext<D>& c) {
  const std::vector<double> plain = probes_.measure(c);
  history_.add(t, std::vector<double>(plain.begin(), plain.begin() + pressures_));
  return after_each_pressure(plain, pressures_, [&](std::size_t k) {
    return std::array<double, 2>{history_.mean(k), history_.impulse(k)};
  });
}

template class Probes<2>;
template class Probes<3>;
template class ProbeSeries<2>;
template class ProbeSeries<3>;

} // namespace isph
