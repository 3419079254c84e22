#include "isph/soil/bingham.hpp"
#include "isph/core/operators.hpp"
#include "isph/viscosity/viscosity.hpp"

namespace isph {

template <int D>
void soil_viscosity(const SphContext<D>& c, const std::vector<Vec<D>>& v_no_slip, const Soil& s) {
  auto& P = c.particles;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != Phase::Soil) continue;
    const double shear = strain_rate_magnitude<D>(velocity_gradient(c, v_no_slip, i));
    P.mu[i] = bingham_viscosity(s, P.p[i], shear);
    P.mu_t[i] = 0.0;
  }
}

template void soil_viscosity<2>(const SphContext<2>&, const std::vector<Vec<2>>&, const Soil&);
template void soil_viscosity<3>(const SphContext<3>&, const std::vector<Vec<3>>&, const Soil&);

} // namespace isph
