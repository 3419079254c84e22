#pragma once
/// \file pressure_history.hpp
/// What a designer reads off a pressure sensor besides its value at one step: the impulse and the
/// pressure averaged over the sensor's response time. The peak of one step is not a converged
/// quantity of an incompressible impact (it scales with 1/dt); these two are
/// (docs/wall_pressures.md, "Impulse and averaged pressure").
#include "isph/core/state_archive.hpp"
#include <deque>
#include <vector>

namespace isph {

/// The time histories of a set of pressure sensors, sampled at times t_0 < t_1 < ... and taken
/// as linear between samples.
///
/// impulse: I(t_n) = int_{t_0}^{t_n} p dt, the trapezoidal rule over the samples [Pa s]; the
/// impulse of an impact between t_a and t_b is I(t_b) - I(t_a).
/// mean: the pressure averaged over the last `response_time` T, (I(t_n) - I(t_n - T)) / T, with
/// I between samples that of the linear pressure; over [t_0, t_n] while t_n - t_0 < T; the
/// sample's own pressure for T = 0 and at t_0.
class PressureHistory {
public:
  PressureHistory(std::size_t sensors, double response_time)
      : sensors_(sensors), response_time_(response_time) {}

  /// The sensors' pressures `p` at time t (after every earlier sample's).
  void add(double t, const std::vector<double>& p);
  /// Sensor k's impulse and mean at the last sample (0 before any).
  double impulse(std::size_t k) const;
  double mean(std::size_t k) const;

  void save(StateWriter& w) const;
  void restore(StateReader& r);

private:
  struct Sample {
    double t;
    std::vector<double> p, impulse;
  };
  /// Sensor k's impulse at time a, t_0 <= a <= the last sample's time.
  double impulse_at(std::size_t k, double a) const;

  std::size_t sensors_;
  double response_time_;
  double first_time_ = 0.0;
  /// The samples within the response time of the last one, and the one before them.
  std::deque<Sample> window_;
};

} // namespace isph
