#pragma once
/// \file seconds_since.hpp
/// Wall time of a phase, for the step's diagnostics and the apps' reports.
#include <chrono>

namespace isph {

/// Seconds of wall time from t0 to now.
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace isph
