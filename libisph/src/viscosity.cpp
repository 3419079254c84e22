#include "isph/viscosity.hpp"
#include "isph/operators.hpp"

namespace isph {

template <int D>
void water_viscosity(const SphContext<D>& c, const std::vector<Vec<D>>& v, const Material& water,
                     const TurbulenceSettings& t) {
  auto& P = c.particles;
  const double delta = t.cs * t.length_over_h * c.kernel.h();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != Phase::Water) continue;
    double mu = water.viscosity;
    if (t.enabled)
      mu += P.rho0[i] * delta * delta * strain_rate_magnitude<D>(velocity_gradient(c, v, i));
    P.mu[i] = mu;
  }
}

template <int D>
std::vector<Vec<D>> ghost_velocities(const SphContext<D>& c) {
  const auto& P = c.particles;
  std::vector<Vec<D>> g(P.v);
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < P.size(); ++w) {
    if (is_fluid(P.phase[w])) continue;
    Vec<D> sum = Vec<D>::Zero();
    double weight = 0.0;
    c.for_each_pair(w, [&](const Pair<D>& q) {
      if (!is_fluid(P.phase[q.j])) return;
      sum += q.W * P.v[q.j];
      weight += q.W;
    });
    if (weight > 0.0) g[w] = 2.0 * P.v[w] - sum / weight;
  }
  return g;
}

template <int D>
Vec<D> viscous_acceleration(const SphContext<D>& c, const std::vector<Vec<D>>& v, std::size_t i) {
  const auto& P = c.particles;
  const double eta2 = laplacian_eta2(c.kernel);
  Vec<D> a = Vec<D>::Zero();
  c.for_each_pair(i, [&](const Pair<D>& q) {
    const double mu_j = is_fluid(P.phase[q.j]) ? P.mu[q.j] : P.mu[i];
    const double k = P.m[q.j] * (P.mu[i] + mu_j) / (P.rho0[i] * P.rho0[q.j]) * q.r * q.r * q.F /
                     (q.r * q.r + eta2);
    a += k * (v[i] - v[q.j]);
  });
  return a;
}

#define ISPH_INSTANTIATE(D)                                                                        \
  template void water_viscosity<D>(const SphContext<D>&, const std::vector<Vec<D>>&,               \
                                   const Material&, const TurbulenceSettings&);                    \
  template std::vector<Vec<D>> ghost_velocities<D>(const SphContext<D>&);                          \
  template Vec<D> viscous_acceleration<D>(const SphContext<D>&, const std::vector<Vec<D>>&,        \
                                          std::size_t);
ISPH_INSTANTIATE(2)
ISPH_INSTANTIATE(3)

} // namespace isph
