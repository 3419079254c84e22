#pragma once
/// \file profile_line.hpp
/// A height profile (the free surface, the bed) as the polylines drawn over a 2D frame.
#include "isph/io/profiles.hpp"
#include <array>
#include <vector>

namespace render {

using Polyline = std::vector<std::array<double, 2>>;

/// The points (h.x(b), height[b]) joined bin after bin, the line broken at empty bins (NaN) and
/// wherever two neighbouring points lie farther apart than `max_gap`, so that a line never
/// bridges a gap: up to a spray drop, across the air under a plunging crest, down to a film on a
/// dry floor. A piece of one point is dropped (nothing to draw).
std::vector<Polyline> profile_line(const isph::HeightProfile& h, const std::vector<double>& height,
                                   double max_gap);

} // namespace render
