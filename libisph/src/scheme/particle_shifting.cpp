#include "isph/scheme/particle_shifting.hpp"

namespace isph {

template <int D>
std::vector<Vec<D>> particle_shift(const SphContext<D>& c, const ShiftingSettings& s, double dx,
                                   double dt) {
  const auto& P = c.particles;
  std::vector<Vec<D>> shift(P.size(), Vec<D>::Zero());
  const double w_dx = c.kernel.W(dx);
  const double h = c.kernel.h();
  const double cap = s.max_over_dx * dx;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!is_fluid(P.phase[i])) continue;
    Vec<D> grad_c = Vec<D>::Zero();
    bool near_surface = at_free_surface(P.pressure_condition[i]);
    c.for_each_pair(i, [&](const Pair<D>& q) {
      const double ratio = q.W / w_dx;
      grad_c += c.volume(q.j) * (1.0 + s.tensile * ratio * ratio * ratio * ratio) * q.gradW();
      near_surface =
          near_surface || (is_fluid(P.phase[q.j]) && at_free_surface(P.pressure_condition[q.j]));
    });
    Vec<D> dr = -s.coefficient * h * P.v[i].norm() * dt * grad_c;
    if (near_surface) {
      // The surface normal points out of the fluid, down the concentration: -grad C.
      const double g = grad_c.norm();
      if (g > 0.0) {
        const Vec<D> n = -grad_c / g;
        dr -= dr.dot(n) * n;
      }
    }
    const double len = dr.norm();
    shift[i] = len > cap ? Vec<D>(dr * (cap / len)) : dr;
  }
  return shift;
}

template std::vector<Vec<2>> particle_shift<2>(const SphContext<2>&, const ShiftingSettings&,
                                               double, double);
template std::vector<Vec<3>> particle_shift<3>(const SphContext<3>&, const ShiftingSettings&,
                                               double, double);

} // namespace isph
