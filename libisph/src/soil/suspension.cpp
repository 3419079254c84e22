#include "isph/soil/suspension.hpp"
#include "isph/core/operators.hpp"
#include "isph/soil/bingham.hpp"
#include "isph/viscosity/viscosity.hpp"

namespace isph {

template <int D>
void suspension_viscosity(const SphContext<D>& c, const std::vector<Vec<D>>& v_no_slip,
                          const MaterialInterface<D>& interface, const SimulationConfig& cfg) {
  auto& P = c.particles;
  const auto& t = cfg.turbulence;
  const double delta = t.cs * t.length_over_h * c.kernel.h();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double conc = interface.soil_fraction[i];
    if (!is_fluid(P.phase[i]) || !(conc > 0.0 && conc < 1.0)) continue;
    const double shear = strain_rate_magnitude<D>(velocity_gradient(c, v_no_slip, i));
    const double mu_T = t.enabled ? P.rho0[i] * delta * delta * shear : 0.0;
    const double mu_f = cfg.water.viscosity + mu_T;
    const double mu_c =
        chezy_viscosity(cfg.soil, cfg.suspension.friction, P.v[i].squaredNorm(), shear, mu_T);
    const double mu_s = bingham_viscosity(cfg.soil, P.p[i], shear);
    P.mu[i] = suspension_blend(conc, mu_f, mu_c, mu_s);
    P.mu_t[i] = 0.0;
  }
}

template void suspension_viscosity<2>(const SphContext<2>&, const std::vector<Vec<2>>&,
                                      const MaterialInterface<2>&, const SimulationConfig&);
template void suspension_viscosity<3>(const SphContext<3>&, const std::vector<Vec<3>>&,
                                      const MaterialInterface<3>&, const SimulationConfig&);

} // namespace isph
