#include "isph/bodies/contact.hpp"
#include "isph/core/ranks.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace isph {

template <int D>
void add_contact_forces(const SphContext<D>& c, const RigidBodies<D>& bodies,
                        const ContactSettings& s, double dx, double dt,
                        std::vector<Vec<D>>& force) {
  if (bodies.empty()) return;
  const auto& P = c.particles;
  const auto touches = [&](std::size_t i, const Pair<D>& q) {
    return q.r < dx && !is_fluid(P.phase[q.j]) && bodies.body_of(q.j) != bodies.body_of(i);
  };
  const std::vector<std::size_t> members = bodies.slots(P);
  // Each body's contacts over all its particles (over several ranks, each counts its own).
  std::vector<double> contacts(bodies.count(), 0.0);
  for (const std::size_t i : members)
    c.for_each_pair(i, [&](const Pair<D>& q) { contacts[bodies.body_of(i)] += touches(i, q); });
  if (bodies.ranks()) bodies.ranks()->sum_in_place(contacts);

  const double omega = 2.0 * std::numbers::pi / (s.period_steps * dt);
  const auto share = [&](std::size_t i) {
    const int b = bodies.body_of(i);
    if (b >= 0) return bodies.mass(b) / std::max(contacts[b], 1.0);
    return P.phase[i] == Phase::ElasticSoil ? P.m[i] : std::numeric_limits<double>::infinity();
  };
  for (const std::size_t i : members)
    c.for_each_pair(i, [&](const Pair<D>& q) {
      if (!touches(i, q)) return;
      const double m_e = 1.0 / (1.0 / share(i) + 1.0 / share(q.j));
      // The dashpot may stop the pair's relative motion within a step but not reverse it (which
      // an explicit dashpot stiffer than m_e / dt would, step after step).
      const double k = m_e * omega * omega;
      const double damper = std::min(2.0 * s.damping * m_e * omega, m_e / dt);
      const Vec<D> n = q.rij / q.r; // from j to i
      const Vec<D> v = P.v[i] - P.v[q.j];
      const double v_n = v.dot(n);
      const double f_n = std::max(0.0, k * (dx - q.r) - damper * v_n);
      const Vec<D> v_t = v - v_n * n;
      const double speed_t = v_t.norm();
      Vec<D> f = f_n * n;
      if (speed_t > 0.0) f -= std::min(s.friction * f_n, damper * speed_t) / speed_t * v_t;
      force[i] += f;
      // A body's partner body gets its share when its own particles are visited.
      if (P.phase[q.j] == Phase::ElasticSoil) force[q.j] -= f;
    });
}

template void add_contact_forces<2>(const SphContext<2>&, const RigidBodies<2>&,
                                    const ContactSettings&, double, double, std::vector<Vec<2>>&);
template void add_contact_forces<3>(const SphContext<3>&, const RigidBodies<3>&,
                                    const ContactSettings&, double, double, std::vector<Vec<3>>&);

} // namespace isph
