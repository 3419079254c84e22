#include "readable_unit.hpp"
#include <array>
#include <cmath>
#include <vector>

namespace plot {

namespace {

struct Choice {
  std::string_view label;
  double factor;
};

struct Family {
  std::string_view si;
  std::vector<Choice> choices; ///< largest unit first
};

const std::array<Family, 10>& families() {
  static const std::array<Family, 10> f{{
      {"m", {{"m", 1.0}, {"cm", 1e2}, {"mm", 1e3}}},
      {"m^2", {{"m²", 1.0}, {"cm²", 1e4}, {"mm²", 1e6}}},
      {"m^3", {{"m³", 1.0}, {"L", 1e3}, {"cm³", 1e6}}},
      {"Pa", {{"MPa", 1e-6}, {"kPa", 1e-3}, {"Pa", 1.0}}},
      {"N", {{"MN", 1e-6}, {"kN", 1e-3}, {"N", 1.0}}},
      {"N m", {{"MN m", 1e-6}, {"kN m", 1e-3}, {"N m", 1.0}}},
      {"J", {{"MJ", 1e-6}, {"kJ", 1e-3}, {"J", 1.0}}},
      {"m/s", {{"m/s", 1.0}, {"mm/s", 1e3}}},
      {"rad", {{"°", 180.0 / M_PI}}},
      {"s", {{"s", 1.0}}},
  }};
  return f;
}

} // namespace

ReadableUnit readable_unit(std::string_view si_unit, double largest) {
  std::string_view base = si_unit, per_width;
  if (si_unit.size() > 2 && si_unit.substr(si_unit.size() - 2) == "/m") {
    base = si_unit.substr(0, si_unit.size() - 2);
    per_width = "/m";
  }
  for (const auto& family : families()) {
    if (family.si != base) continue;
    const Choice* pick = &family.choices.back();
    for (const auto& c : family.choices)
      if (std::abs(largest) * c.factor >= 1.0) {
        pick = &c;
        break;
      }
    return {std::string(pick->label) + std::string(per_width), pick->factor};
  }
  return {std::string(si_unit), 1.0};
}

} // namespace plot
