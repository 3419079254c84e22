#pragma once
/// \file time_loop.hpp
/// The one time loop of a run, shared by the command line, the benchmark and the tests.
#include "isph/scheme/simulation.hpp"
#include <functional>

namespace isph {

/// What the loop asks after each step: whether to go on.
enum class Continue { Yes, Stop };

/// Steps `sim` until its time reaches `end` (within 1e-12 of it), landing on every time that
/// `next_stop()` returns on the way (output times; none when empty), and calls `after(stats)`
/// after every step; a Stop from it ends the loop there.
template <int D>
void run_until(Simulation<D>& sim, double end,
               const std::function<Continue(const StepStats&)>& after = {},
               const std::function<double()>& next_stop = {});

} // namespace isph
