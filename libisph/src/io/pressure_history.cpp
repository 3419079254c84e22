#include "isph/io/pressure_history.hpp"
#include <stdexcept>

namespace isph {

void PressureHistory::add(double t, const std::vector<double>& p) {
  if (p.size() != sensors_)
    throw std::invalid_argument("PressureHistory::add: one pressure per sensor");
  Sample s{t, p, std::vector<double>(sensors_, 0.0)};
  if (window_.empty()) {
    first_time_ = t;
  } else {
    const Sample& last = window_.back();
    if (!(t > last.t)) throw std::invalid_argument("PressureHistory::add: times must increase");
    for (std::size_t k = 0; k < sensors_; ++k)
      s.impulse[k] = last.impulse[k] + 0.5 * (t - last.t) * (last.p[k] + p[k]);
  }
  window_.push_back(std::move(s));
  // Keep the sample at or before t - T, which brackets the window's start, and those after it.
  while (window_.size() > 2 && window_[1].t <= t - response_time_)
    window_.pop_front();
}

double PressureHistory::impulse(std::size_t k) const {
  return window_.empty() ? 0.0 : window_.back().impulse[k];
}

double PressureHistory::impulse_at(std::size_t k, double a) const {
  for (std::size_t j = 0; j + 1 < window_.size(); ++j) {
    const Sample &lo = window_[j], &hi = window_[j + 1];
    if (a > hi.t) continue;
    // The integral of the linear pressure from lo.t to a.
    const double s = a - lo.t, slope = (hi.p[k] - lo.p[k]) / (hi.t - lo.t);
    return lo.impulse[k] + s * lo.p[k] + 0.5 * slope * s * s;
  }
  return impulse(k);
}

double PressureHistory::mean(std::size_t k) const {
  if (window_.empty()) return 0.0;
  const Sample& last = window_.back();
  if (response_time_ <= 0.0 || last.t == first_time_) return last.p[k];
  const double start = last.t - response_time_;
  if (start <= first_time_) return last.impulse[k] / (last.t - first_time_);
  return (last.impulse[k] - impulse_at(k, start)) / response_time_;
}

void PressureHistory::save(StateWriter& w) const {
  w.value(first_time_);
  w.value<std::uint64_t>(window_.size());
  for (const Sample& s : window_) {
    w.value(s.t);
    w.array(s.p);
    w.array(s.impulse);
  }
}

void PressureHistory::restore(StateReader& r) {
  r.value(first_time_);
  window_.clear();
  for (auto n = r.value<std::uint64_t>(); n > 0; --n) { // a short file throws at its end
    Sample s;
    r.value(s.t);
    r.array(s.p, sensors_, "a pressure sensor's samples");
    r.array(s.impulse, sensors_, "a pressure sensor's impulses");
    window_.push_back(std::move(s));
  }
}

} // namespace isph
