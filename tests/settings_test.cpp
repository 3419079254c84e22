// The settings' declarations (isph::simulation_settings): each names a member of its own, its
// bounds say what the validator refuses, in the words it refuses them with.
#include "isph/core/settings.hpp"
#include <gtest/gtest.h>
#include <set>

namespace {

using isph::SimulationConfig;

TEST(Settings, EachKeyIsDeclaredOnceAndFillsAMemberOfItsOwn) {
  const auto& table = isph::simulation_settings();
  std::set<std::string> keys;
  SimulationConfig probe;
  for (const auto& s : table) {
    EXPECT_TRUE(keys.insert(std::string(s.key)).second) << s.key << " declared twice";
    EXPECT_FALSE(s.about.empty()) << s.key;
    if (s.type == isph::SettingType::Word) {
      // Every word sets the member and reads back as itself.
      for (const auto& w : s.words()) {
        ASSERT_TRUE(s.set_word(probe, w)) << s.key << " " << w;
        EXPECT_EQ(s.text(probe), w) << s.key;
      }
      EXPECT_FALSE(s.set_word(probe, "no-such-word")) << s.key;
      continue;
    }
    // A value set through one setting is seen by it and by no other (no two share a member).
    const SimulationConfig before = probe;
    const double v = s.get(probe) + (s.type == isph::SettingType::Flag ? 0.0 : 1.0);
    s.set(probe, s.type == isph::SettingType::Flag ? (s.get(probe) == 0.0 ? 1.0 : 0.0) : v);
    EXPECT_NE(s.get(probe), s.get(before)) << s.key;
    for (const auto& other : table) {
      if (&other == &s || !other.get) continue;
      EXPECT_EQ(other.get(probe), other.get(before)) << other.key;
    }
    probe = before;
  }
  EXPECT_GE(keys.size(), 55u);
}

TEST(Settings, BoundsSayWhatTheyRefuse) {
  using isph::at_least;
  using isph::positive;
  using isph::within;
  EXPECT_EQ(positive().rule(false), "must be positive");
  EXPECT_EQ(at_least(0).rule(false), "must not be negative");
  EXPECT_EQ(at_least(0, "0: off").rule(true), "must not be negative (0: off)");
  EXPECT_EQ(at_least(5, "a shorter contact is not resolved").rule(false),
            "must be at least 5 (a shorter contact is not resolved)");
  EXPECT_EQ(at_least(64, {}, true).rule(false, "px"), "must exceed 64 px");
  EXPECT_EQ(within(2, 3).rule(true), "must be 2 or 3");
  EXPECT_EQ(within(2, 3).rule(false), "must lie in [2, 3]");
  EXPECT_EQ(within(0, 1, true, false).rule(false), "must lie in (0, 1]");
  EXPECT_EQ(within(0, 90, false, true, "tan(phi)").rule(false, "deg"),
            "must lie in [0, 90) deg (tan(phi))");
  EXPECT_EQ(within(0.8, 2).interval(), "[0.8, 2]");
  EXPECT_EQ(positive().interval(), "> 0");
  EXPECT_EQ(isph::Bounds{}.interval(), "");
  EXPECT_TRUE(within(0, 1, true, false).holds(1.0));
  EXPECT_FALSE(within(0, 1, true, false).holds(0.0));
}

TEST(Settings, TheValidatorRefusesEachValueOutsideItsBoundsByItsKey) {
  SimulationConfig c;
  c.domain_hi = {1, 1, 1};
  ASSERT_NO_THROW(isph::validate(c));
  int bounded = 0;
  for (const auto& s : isph::simulation_settings()) {
    if (!s.get) continue;
    const auto& b = s.bounds;
    const double outside = std::isfinite(b.lo)   ? (b.lo_open ? b.lo : b.lo - 1.0)
                           : std::isfinite(b.hi) ? (b.hi_open ? b.hi : b.hi + 1.0)
                                                 : std::nan("");
    if (std::isnan(outside)) continue;
    ++bounded;
    SimulationConfig bad = c;
    s.set(bad, outside);
    try {
      isph::validate(bad);
      ADD_FAILURE() << s.key << " = " << outside << " passed";
    } catch (const isph::ConfigError& e) {
      EXPECT_EQ(e.key(), s.key);
      EXPECT_EQ(e.why(), s.rule());
    }
  }
  EXPECT_GE(bounded, 40);
  // A rule across settings stays the validator's own.
  SimulationConfig cap = c;
  cap.soil.viscosity = 2.0 * cap.soil.viscosity_max;
  try {
    isph::validate(cap);
    ADD_FAILURE() << "a viscosity over its cap passed";
  } catch (const isph::ConfigError& e) {
    EXPECT_EQ(e.key(), "materials.soil.viscosity_max");
  }
}

} // namespace
