#pragma once
/// \file palette.hpp
/// The colours frames are drawn in: the phases', the ink of the text, the profile lines', and the
/// viridis map of the fields.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace render {

using RGB = std::array<std::uint8_t, 3>;

inline const RGB ink{20, 20, 20};
/// The profile lines: orange shows on the water's blue and on the colour maps' dark end.
inline const RGB surface_line{235, 120, 20}, bed_line{0, 0, 0};

/// Colours of the phases, in isph::Phase order: water, wall, soil, structure, elastic soil.
inline constexpr int phase_count = 5;
inline const RGB phase_colours[phase_count] = {
    {40, 110, 210}, {170, 170, 170}, {150, 105, 55}, {170, 40, 40}, {95, 120, 60}};
inline const char* const phase_names[phase_count] = {"water", "wall", "soil", "structure",
                                                     "elastic soil"};

/// Viridis, sampled at 9 points and interpolated linearly.
inline RGB colormap(double s) {
  static const double stops[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                     {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                     {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  s = std::clamp(s, 0.0, 1.0) * 8.0;
  const int k = std::min(7, static_cast<int>(s));
  const double w = s - k;
  RGB c;
  for (int a = 0; a < 3; ++a)
    c[a] = static_cast<std::uint8_t>(std::lround((1 - w) * stops[k][a] + w * stops[k + 1][a]));
  return c;
}

} // namespace render
