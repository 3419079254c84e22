#include "isph/viscosity/viscosity.hpp"
#include "isph/core/operators.hpp"
#include <limits>

namespace isph {

template <int D>
void water_viscosity(const SphContext<D>& c, const std::vector<Vec<D>>& v_slip,
                     const Material& water, const TurbulenceSettings& t) {
  auto& P = c.particles;
  const double delta = t.cs * t.length_over_h * c.kernel.h();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != Phase::Water) continue;
    P.mu[i] = water.viscosity;
    P.mu_t[i] = t.enabled ? P.rho0[i] * delta * delta *
                                strain_rate_magnitude<D>(velocity_gradient(c, v_slip, i))
                          : 0.0;
  }
}

template <int D>
WallVelocities<D> wall_velocities(const SphContext<D>& c) {
  const auto& P = c.particles;
  WallVelocities<D> out{P.v, P.v};
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < P.size(); ++w) {
    if (is_fluid(P.phase[w])) continue;
    Vec<D> mean = Vec<D>::Zero();
    if (!c.fluid_average(w, P.v, mean)) continue;
    out.slip[w] = mean;
    out.no_slip[w] = 2.0 * P.v[w] - mean;
  }
  return out;
}

double log_law_friction_velocity(double u_t, double y, double nu) {
  constexpr double kappa = 0.41, E = 9.8, y_plus_sublayer = 11.225;
  double u_star = std::sqrt(nu * u_t / y); // viscous sublayer: u_t / u* = y+
  if (u_star * y / nu <= y_plus_sublayer) return u_star;
  for (int k = 0; k < 20; ++k) { // fixed point of u* = kappa u_t / ln(E y u* / nu), converges fast
    const double next = kappa * u_t / std::log(E * y * u_star / nu);
    if (std::abs(next - u_star) <= 1e-10 * u_star) return next;
    u_star = next;
  }
  return u_star;
}

template <int D>
double wall_viscosity(const SphContext<D>& c, std::size_t i, bool log_law, double dx) {
  const auto& P = c.particles;
  if (!log_law || P.mu[i] <= 0.0) return P.mu[i];
  double r_min = std::numeric_limits<double>::infinity();
  Vec<D> r_wall = Vec<D>::Zero(), v_wall = Vec<D>::Zero();
  c.for_each_pair(i, [&](const Pair<D>& q) {
    if (is_fluid(P.phase[q.j]) || q.r >= r_min) return;
    r_min = q.r;
    r_wall = q.rij;
    v_wall = P.v[q.j];
  });
  if (!std::isfinite(r_min) || r_min <= 0.0) return P.mu[i];
  // The wall surface lies dx/2 beyond the first layer of wall particles.
  const double y = std::max(r_min - 0.5 * dx, 0.25 * dx);
  const Vec<D> n = r_wall / r_min;
  Vec<D> u = P.v[i] - v_wall;
  u -= u.dot(n) * n;
  const double u_t = u.norm();
  if (u_t <= 0.0) return P.mu[i];
  const double nu = P.mu[i] / P.rho0[i];
  const double u_star = log_law_friction_velocity(u_t, y, nu);
  return std::max(P.mu[i], P.rho0[i] * u_star * u_star * y / u_t);
}

template <int D>
Vec<D> viscous_acceleration(const SphContext<D>& c, const std::vector<Vec<D>>& v_no_slip,
                            std::size_t i, bool log_law, double dx) {
  const auto& P = c.particles;
  const double mu_i = P.mu[i] + P.mu_t[i];
  const double mu_w = wall_viscosity(c, i, log_law, dx);
  Vec<D> a = Vec<D>::Zero();
  c.for_each_pair(i, [&](const Pair<D>& q) {
    a += viscous_coefficient(c, i, q, mu_i, mu_w) * (v_no_slip[i] - v_no_slip[q.j]);
  });
  return a;
}

template <int D>
Vec<D> viscous_reaction(const SphContext<D>& c, const std::vector<Vec<D>>& v_no_slip, std::size_t w,
                        bool log_law, double dx, double& drag) {
  const auto& P = c.particles;
  Vec<D> f = Vec<D>::Zero();
  drag = 0.0;
  c.for_each_pair(w, [&](const Pair<D>& q) {
    const std::size_t i = q.j;
    if (!is_fluid(P.phase[i])) return;
    const Pair<D> from_i{static_cast<std::uint32_t>(w), -q.rij, q.r, q.W, q.F};
    const double k =
        viscous_coefficient(c, i, from_i, P.mu[i] + P.mu_t[i], wall_viscosity(c, i, log_law, dx));
    f -= P.m[i] * k * (v_no_slip[i] - v_no_slip[w]);
    drag -= 2.0 * P.m[i] * k; // through the no-slip ghost velocity 2 v_w - (fluid mean)
  });
  return f;
}

#define ISPH_INSTANTIATE(D)                                                                        \
  template void water_viscosity<D>(const SphContext<D>&, const std::vector<Vec<D>>&,               \
                                   const Material&, const TurbulenceSettings&);                    \
  template WallVelocities<D> wall_velocities<D>(const SphContext<D>&);                             \
  template double wall_viscosity<D>(const SphContext<D>&, std::size_t, bool, double);              \
  template Vec<D> viscous_acceleration<D>(const SphContext<D>&, const std::vector<Vec<D>>&,        \
                                          std::size_t, bool, double);                              \
  template Vec<D> viscous_reaction<D>(const SphContext<D>&, const std::vector<Vec<D>>&,            \
                                      std::size_t, bool, double, double&);
ISPH_INSTANTIATE(2)
ISPH_INSTANTIATE(3)

} // namespace isph
