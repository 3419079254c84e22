#include "isph/profiles.hpp"
#include <algorithm>
#include <cmath>
#include <limits>

namespace isph {

namespace {
/// Top of the column of sorted heights followed up from the lowest until a gap above `gap`.
double column_top(std::vector<double>& y, double gap) {
  if (y.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(y.begin(), y.end());
  std::size_t k = 0;
  while (k + 1 < y.size() && y[k + 1] - y[k] <= gap)
    ++k;
  return y[k];
}

/// height_profile() over n particles, position(i, axis) and phase(i) given.
template <class Position, class PhaseOf>
HeightProfile profile_of(std::size_t count, Position position, PhaseOf phase, double x_lo,
                         double x_hi, double bin, double dx, int up) {
  HeightProfile h;
  h.x_lo = x_lo;
  h.bin = bin;
  const std::size_t n = static_cast<std::size_t>(std::max(1.0, std::ceil((x_hi - x_lo) / bin)));
  std::vector<std::vector<double>> fluid(n), soil(n), water(n);
  for (std::size_t i = 0; i < count; ++i) {
    if (!is_fluid(phase(i))) continue;
    const double u = (position(i, 0) - x_lo) / bin;
    if (!(u >= 0 && u < double(n))) continue;
    const auto b = static_cast<std::size_t>(u);
    fluid[b].push_back(position(i, up));
    (phase(i) == Phase::Soil ? soil : water)[b].push_back(position(i, up));
  }
  h.surface.resize(n);
  h.bed.resize(n);
  h.water.assign(n, 0);
  h.base.assign(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t b = 0; b < n; ++b) {
    if (!fluid[b].empty())
      h.base[b] = *std::min_element(fluid[b].begin(), fluid[b].end()) - 0.5 * dx;
    h.surface[b] = column_top(fluid[b], 2 * dx) + 0.5 * dx;
    h.bed[b] = column_top(soil[b], 2 * dx) + 0.5 * dx;
    for (double y : water[b])
      h.water[b] += y <= h.surface[b];
  }
  return h;
}
} // namespace

template <int D>
HeightProfile height_profile(const Particles<D>& P, double x_lo, double x_hi, double bin, double dx,
                             int up) {
  return profile_of(
      P.size(), [&](std::size_t i, int a) { return P.x[i][a]; },
      [&](std::size_t i) { return P.phase[i]; }, x_lo, x_hi, bin, dx, up);
}

HeightProfile height_profile(const FrameData& f, double x_lo, double x_hi, double bin, double dx,
                             int up) {
  return profile_of(
      f.x.size(), [&](std::size_t i, int a) { return f.x[i][a]; },
      [&](std::size_t i) { return static_cast<Phase>(f.phase[i]); }, x_lo, x_hi, bin, dx, up);
}

double front_position(const HeightProfile& h, double dx) {
  const auto deep = [&](std::size_t b) {
    return h.water[b] > 0 && h.surface[b] - (std::isnan(h.bed[b]) ? h.base[b] : h.bed[b]) >= dx;
  };
  for (std::size_t b = h.surface.size(); b-- > 1;)
    if (deep(b) && deep(b - 1)) return h.x_lo + (b + 1) * h.bin;
  return h.x_lo;
}

BedChange bed_change(const HeightProfile& initial, const HeightProfile& now) {
  BedChange c;
  const std::size_t n = std::min(initial.bed.size(), now.bed.size());
  for (std::size_t b = 0; b < n; ++b) {
    if (std::isnan(initial.bed[b]) || std::isnan(now.bed[b])) continue;
    const double d = initial.bed[b] - now.bed[b];
    if (d > 0)
      c.eroded += d * now.bin;
    else
      c.deposited -= d * now.bin;
    c.max_depth = std::max(c.max_depth, d);
  }
  return c;
}

template HeightProfile height_profile<2>(const Particles<2>&, double, double, double, double, int);
template HeightProfile height_profile<3>(const Particles<3>&, double, double, double, double, int);

} // namespace isph
