#pragma once
/// \file readable_unit.hpp
/// The unit a plot axis is drawn in: the SI unit of the data scaled so that its values read at a
/// glance (5.9 cm², not 5.9e-04 m²).
#include <string>
#include <string_view>

namespace plot {

/// An axis unit: its label (UTF-8, "cm²/m") and the factor from the data's SI values to it.
struct ReadableUnit {
  std::string label;
  double factor = 1.0;
};

/// The unit for data in `si_unit` ("m", "m^2", "m^3", "Pa", "N", "N m", "J", "m/s", "rad", any of
/// them followed by "/m" for per metre of width) whose largest magnitude is `largest`: the largest
/// of the family's units (m, cm, mm; MPa, kPa, Pa; ...) in which `largest` is at least 1; radians
/// are drawn in degrees; another unit (or none) is kept as it is.
ReadableUnit readable_unit(std::string_view si_unit, double largest);

} // namespace plot
