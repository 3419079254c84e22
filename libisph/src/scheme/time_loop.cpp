#include "isph/scheme/time_loop.hpp"
#include <algorithm>

namespace isph {

template <int D>
void run_until(Simulation<D>& sim, double end,
               const std::function<Continue(const StepStats&)>& after,
               const std::function<double()>& next_stop) {
  // A relative margin: summed steps land on `end` only to rounding.
  while (sim.time() < end * (1 - 1e-12)) {
    const double stop = next_stop ? std::min(next_stop(), end) : end;
    const StepStats s = sim.step(stop - sim.time());
    if (after && after(s) == Continue::Stop) return;
  }
}

template void run_until<2>(Simulation<2>&, double, const std::function<Continue(const StepStats&)>&,
                           const std::function<double()>&);
template void run_until<3>(Simulation<3>&, double, const std::function<Continue(const StepStats&)>&,
                           const std::function<double()>&);

} // namespace isph
