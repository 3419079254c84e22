// isph::PressureHistory against exact answers: a constant pressure's impulse is p T and its mean
// p; a linear one's impulse a t^2 / 2 and its mean over the last T a (t - T / 2), whatever the
// samples' spacing; a checkpoint in the middle changes nothing.
#include "isph/io/pressure_history.hpp"
#include <cmath>
#include <gtest/gtest.h>

namespace {

// Irregular sample times on [0, 2]: 0, 0.013, 0.029, ... (spacings 0.013 and 0.016 in turn).
std::vector<double> sample_times() {
  std::vector<double> t{0.0};
  for (int k = 0; t.back() < 2.0; ++k)
    t.push_back(t.back() + (k % 2 ? 0.016 : 0.013));
  return t;
}

TEST(PressureHistory, AConstantPressuresImpulseIsPTAndItsMeanP) {
  isph::PressureHistory h(2, 0.1);
  for (const double t : sample_times()) {
    h.add(t, {5000.0, -20.0});
    EXPECT_NEAR(h.impulse(0), 5000.0 * t, 1e-9);
    EXPECT_NEAR(h.impulse(1), -20.0 * t, 1e-9);
    EXPECT_NEAR(h.mean(0), 5000.0, 1e-9);
    EXPECT_NEAR(h.mean(1), -20.0, 1e-9);
  }
}

TEST(PressureHistory, ALinearPressuresMeanLagsByHalfTheResponseTime) {
  const double a = 3000.0, T = 0.1;
  isph::PressureHistory h(1, T);
  for (const double t : sample_times()) {
    h.add(t, {a * t});
    EXPECT_NEAR(h.impulse(0), 0.5 * a * t * t, 1e-9);
    // Over [0, t] until the window is full, then over [t - T, t].
    EXPECT_NEAR(h.mean(0), t < T ? 0.5 * a * t : a * (t - 0.5 * T), 1e-9) << t;
  }
}

TEST(PressureHistory, WithoutAResponseTimeTheMeanIsTheSample) {
  isph::PressureHistory h(1, 0.0);
  for (const double t : sample_times()) {
    h.add(t, {std::sin(t)});
    EXPECT_EQ(h.mean(0), std::sin(t));
  }
}

TEST(PressureHistory, AnImpactsImpulseConvergesWhereItsPeakDoesNot) {
  // A pulse of 1 kPa s: p = (1000 / w) over [1, 1 + w), sampled every dt. The sampled peak grows
  // as w shrinks; the impulse stays 1 kPa s (to one sample's share), the mean over 0.1 s is
  // 10 kPa once the pulse lies within it.
  for (const double w : {0.05, 0.01, 0.002}) {
    const double dt = w / 10;
    isph::PressureHistory h(1, 0.1);
    for (int k = 0; k * dt <= 1.2; ++k) {
      const double t = k * dt;
      h.add(t, {t >= 1.0 && t < 1.0 + w - 1e-12 ? 1000.0 / w : 0.0});
      if (std::abs(t - 1.08) < 0.5 * dt) {
        EXPECT_NEAR(h.mean(0), 10000.0, 0.15 * 10000.0) << w;
      }
    }
    EXPECT_NEAR(h.impulse(0), 1000.0, 0.15 * 1000.0) << w;
  }
}

TEST(PressureHistory, ACheckpointInTheMiddleChangesNothing) {
  const auto times = sample_times();
  isph::PressureHistory whole(1, 0.05), first(1, 0.05);
  isph::StateWriter w;
  for (std::size_t k = 0; k < times.size(); ++k) {
    whole.add(times[k], {std::cos(3 * times[k])});
    if (k < times.size() / 2) first.add(times[k], {std::cos(3 * times[k])});
  }
  first.save(w);
  isph::PressureHistory second(1, 0.05);
  isph::StateReader r(w.bytes(), "test");
  second.restore(r);
  EXPECT_TRUE(r.done());
  for (std::size_t k = times.size() / 2; k < times.size(); ++k)
    second.add(times[k], {std::cos(3 * times[k])});
  EXPECT_EQ(second.impulse(0), whole.impulse(0));
  EXPECT_EQ(second.mean(0), whole.mean(0));
}

} // namespace
