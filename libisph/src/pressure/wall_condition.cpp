#include "isph/pressure/wall_condition.hpp"
#include "isph/core/operators.hpp"
#include <cmath>

namespace isph {

template <int D>
bool boundary_normal(const SphContext<D>& c, std::size_t i, Vec<D>& normal) {
  const auto& P = c.particles;
  Vec<D> g = Vec<D>::Zero();
  int body = -1;
  bool one_body = true;
  c.for_each_pair(i, [&](const Pair<D>& q) {
    if (is_fluid(P.phase[q.j])) return;
    g += c.volume(q.j) * q.gradW();
    if (body >= 0 && P.body[q.j] != body) one_body = false;
    body = P.body[q.j];
  });
  if (body < 0 || g.squaredNorm() == 0.0) return false;
  normal = -g.normalized();
  return one_body;
}

template <int D>
double wall_target(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                   const std::vector<Vec<D>>& normal,
                   const std::vector<std::uint8_t>& sees_one_body, std::size_t w, const Pair<D>& q,
                   double dt) {
  const auto& P = c.particles;
  const std::uint32_t f = q.j;
  const Vec<D>& n = sees_one_body[f] ? normal[f] : normal[w];
  const double rn = n.dot(q.rij);
  const Vec<D> r_tangential = q.rij - rn * n;
  return pair_density(c, w, q) *
         ((v_star[f] - v_star[w]).dot(n) * rn +
          ((v_star[f] - P.v[f]) - (v_star[w] - P.v[w])).dot(r_tangential)) /
         dt;
}

template <int D>
bool at_water_line(const SphContext<D>& c, std::size_t w) {
  const auto& P = c.particles;
  bool found = false, near_body = false, nearest_surface = false;
  double nearest = 1e300;
  c.for_each_pair(w, [&](const Pair<D>& q) {
    found = found || (is_fluid(P.phase[q.j]) && at_free_surface(P.pressure_condition[q.j]));
    near_body = near_body || P.phase[q.j] == Phase::Structure;
    if (is_fluid(P.phase[q.j]) && q.r < nearest)
      nearest = q.r, nearest_surface = at_free_surface(P.pressure_condition[q.j]);
  });
  return near_body ? found : nearest_surface;
}

#define ISPH_WALL_CONDITION(D)                                                                     \
  template bool boundary_normal<D>(const SphContext<D>&, std::size_t, Vec<D>&);                    \
  template double wall_target<D>(const SphContext<D>&, const std::vector<Vec<D>>&,                 \
                                 const std::vector<Vec<D>>&, const std::vector<std::uint8_t>&,     \
                                 std::size_t, const Pair<D>&, double);                             \
  template bool at_water_line<D>(const SphContext<D>&, std::size_t);
ISPH_WALL_CONDITION(2)
ISPH_WALL_CONDITION(3)
#undef ISPH_WALL_CONDITION

} // namespace isph
