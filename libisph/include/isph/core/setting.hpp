#pragma once
/// \file setting.hpp
/// One scalar setting declared once: its scene key, unit, one-line description, bounds and the
/// member of a settings struct it fills. Tables of them (settings.hpp) are what the scene reader
/// walks, what the validator checks the bounds from and what `isph keys` prints, so that none of
/// the three can disagree with the struct (whose initialiser is the default).
#include "isph/core/types.hpp"
#include "isph/core/words.hpp"
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace isph {

/// The values a number may take: a lower and an upper bound, each closed, open or absent, and
/// why (printed after the rule, as "must lie in [0, 1] (Eq. 18)").
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  std::string_view why;

  bool holds(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// What an impossible value is told: "must be positive", "must lie in (0, 1]", "must lie in
  /// [0, 90) deg" (`unit` after a bound of a number other than 0).
  std::string rule(bool integer, std::string_view unit = {}) const;
  /// The bounds as an interval ("[0, 1]", "> 0", ">= 1"; empty without bounds).
  std::string interval() const;
};

/// v >= lo, or v > lo (`open`).
constexpr Bounds at_least(double lo, std::string_view why = {}, bool open = false) {
  return {lo, std::numeric_limits<double>::infinity(), open, false, why};
}
constexpr Bounds positive(std::string_view why = {}) {
  return at_least(0.0, why, true);
}
/// lo <= v <= hi, either end open on request.
constexpr Bounds within(double lo, double hi, bool lo_open = false, bool hi_open = false,
                        std::string_view why = {}) {
  return {lo, hi, lo_open, hi_open, why};
}

enum class SettingType { Number, Integer, Flag, Word };

/// A setting of the settings struct Root (SimulationConfig, or an app's scene).
template <class Root>
struct Setting {
  std::string_view key;   ///< dotted scene key: "pressure.gamma"
  std::string_view unit;  ///< SI unit ("" for a pure number)
  std::string_view about; ///< one line: what it is, with the equation it enters
  SettingType type = SettingType::Number;
  Bounds bounds;
  bool required = false; ///< a scene must give it (its default is only the struct's)
  /// Number, Integer and Flag (0 or 1) values.
  double (*get)(const Root&) = nullptr;
  void (*set)(Root&, double) = nullptr;
  /// Word values (an enum's Words table).
  const char* (*get_word)(const Root&) = nullptr;
  bool (*set_word)(Root&, std::string_view) = nullptr; ///< false: not a word of the table
  std::vector<std::string> (*words)() = nullptr;

  /// The value in r as a scene writes it ("0.02", "true", "amg").
  std::string text(const Root& r) const;
  /// What a value outside the bounds is told.
  std::string rule() const { return bounds.rule(type == SettingType::Integer, unit); }
  /// The last part of the key ("gamma"), and the block it belongs to ("pressure"; "" on top).
  std::string_view name() const {
    const auto dot = key.rfind('.');
    return dot == std::string_view::npos ? key : key.substr(dot + 1);
  }
  std::string_view block() const {
    const auto dot = key.rfind('.');
    return dot == std::string_view::npos ? std::string_view{} : key.substr(0, dot);
  }
};

/// The member that the chain of member pointers M... names in r (r.*M1.*M2...).
template <auto... M, class Root>
auto& member_of(Root& r) {
  return (r.*....*M);
}

/// The setting of the member Root.*M1.*M2..., its type (double, int, bool or an enum with a
/// Words table) read off the member.
template <class Root, auto... M>
Setting<Root> setting(std::string_view key, std::string_view unit, std::string_view about,
                      Bounds bounds = {}) {
  using T = std::remove_cvref_t<decltype(member_of<M...>(std::declval<Root&>()))>;
  Setting<Root> s;
  s.key = key;
  s.unit = unit;
  s.about = about;
  s.bounds = bounds;
  if constexpr (std::is_enum_v<T>) {
    s.type = SettingType::Word;
    s.get_word = [](const Root& r) { return word_of(member_of<M...>(r)); };
    s.set_word = [](Root& r, std::string_view w) {
      const auto e = from_word<T>(w);
      if (e) member_of<M...>(r) = *e;
      return e.has_value();
    };
    s.words = &words_of<T>;
  } else {
    static_assert(std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, bool>);
    s.type = std::is_same_v<T, bool>  ? SettingType::Flag
             : std::is_same_v<T, int> ? SettingType::Integer
                                      : SettingType::Number;
    s.get = [](const Root& r) { return static_cast<double>(member_of<M...>(r)); };
    s.set = [](Root& r, double v) {
      if constexpr (std::is_same_v<T, bool>)
        member_of<M...>(r) = v != 0.0;
      else
        member_of<M...>(r) = static_cast<T>(v);
    };
  }
  return s;
}

/// s, marked as a key every scene must give.
template <class Root>
Setting<Root> required(Setting<Root> s) {
  s.required = true;
  return s;
}

/// Throws ConfigError (key, rule) for the first setting of `table` whose value in r lies outside
/// its bounds.
template <class Root>
void check_bounds(const std::vector<Setting<Root>>& table, const Root& r) {
  for (const auto& s : table)
    if (s.get && !s.bounds.holds(s.get(r))) throw ConfigError(std::string(s.key), s.rule());
}

/// A number as a scene writes it: the shortest text that reads back to the same double.
std::string number_text(double v);

template <class Root>
std::string Setting<Root>::text(const Root& r) const {
  switch (type) {
  case SettingType::Word:
    return get_word(r);
  case SettingType::Flag:
    return get(r) != 0.0 ? "true" : "false";
  default:
    return number_text(get(r));
  }
}

} // namespace isph
