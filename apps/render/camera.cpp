#include "renderer.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <vector>

namespace render {

View frame_view(const isph::FrameData& f) {
  View v;
  v.lo = {INFINITY, INFINITY, INFINITY};
  v.hi = {-INFINITY, -INFINITY, -INFINITY};
  for (const auto& x : f.x)
    for (int a = 0; a < 3; ++a) {
      v.lo[a] = std::min(v.lo[a], x[a]);
      v.hi[a] = std::max(v.hi[a], x[a]);
    }
  if (f.x.empty()) v.lo = v.hi = {0, 0, 0};
  v.three_d = v.hi[2] > v.lo[2];
  return v;
}

double flow_top(const isph::FrameData& f, bool three_d) {
  const int up = three_d ? 2 : 1;
  std::vector<double> heights; // of the water and the Bingham soil, which splash
  double solid = -INFINITY;    // the top of the structures and the elastic soil
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    const auto ph = static_cast<isph::Phase>(f.phase[i]);
    if (ph == isph::Phase::Water || ph == isph::Phase::Soil)
      heights.push_back(f.x[i][up]);
    else if (ph != isph::Phase::Wall)
      solid = std::max(solid, f.x[i][up]);
  }
  if (heights.empty()) return solid;
  const auto k = heights.begin() + static_cast<std::ptrdiff_t>(0.998 * double(heights.size() - 1));
  std::nth_element(heights.begin(), k, heights.end());
  return std::max(solid, *k);
}

View flow_view(const isph::FrameData& first, double top, bool walls_drawn) {
  View v = frame_view(first);
  if (!walls_drawn) {
    isph::FrameData flow;
    for (std::size_t i = 0; i < first.x.size(); ++i)
      if (first.phase[i] != static_cast<int>(isph::Phase::Wall)) flow.x.push_back(first.x[i]);
    if (!flow.x.empty()) {
      const View inside = frame_view(flow);
      v.lo = inside.lo, v.hi = inside.hi;
    }
  }
  if (std::isfinite(top)) v.hi[v.three_d ? 2 : 1] = top;
  return v;
}

View united(View a, const View& b) {
  for (int k = 0; k < 3; ++k) {
    a.lo[k] = std::min(a.lo[k], b.lo[k]);
    a.hi[k] = std::max(a.hi[k], b.hi[k]);
  }
  return a;
}

void apply_camera(View& v, const std::string& spec) {
  const auto numbers = [&](const std::string& part) {
    std::vector<double> out;
    std::size_t at = 0;
    while (at <= part.size()) {
      const auto comma = std::min(part.find(',', at), part.size());
      const std::string word = part.substr(at, comma - at);
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(word, &used);
      } catch (const std::logic_error&) {
        used = std::string::npos;
      }
      if (used != word.size() || !std::isfinite(x))
        throw std::invalid_argument(fmt::format("camera '{}': '{}' is not a number", spec, word));
      out.push_back(x);
      at = comma + 1;
    }
    return out;
  };
  const auto colon = spec.find(':');
  if (colon != std::string::npos) {
    const auto lo = numbers(spec.substr(0, colon)), hi = numbers(spec.substr(colon + 1));
    const std::size_t dims = v.three_d ? 3 : 2;
    if (lo.size() != hi.size() || (lo.size() != 2 && lo.size() != 3) || lo.size() < dims)
      throw std::invalid_argument(
          fmt::format("camera '{}': a region is lo:hi with {} numbers each (x,y{}:x,y{})", spec,
                      dims, dims == 3 ? ",z" : "", dims == 3 ? ",z" : ""));
    for (std::size_t a = 0; a < lo.size(); ++a) {
      if (!(hi[a] > lo[a]))
        throw std::invalid_argument(fmt::format("camera '{}': hi must exceed lo", spec));
      v.lo[a] = lo[a];
      v.hi[a] = hi[a];
    }
    return;
  }
  const auto turn = numbers(spec);
  if (turn.size() < 2 || turn.size() > 3 || (turn.size() == 3 && !(turn[2] > 0)))
    throw std::invalid_argument(
        fmt::format("camera '{}': give azimuth,elevation[,zoom] in degrees (zoom > 0), or a region "
                    "lo_x,lo_y:hi_x,hi_y",
                    spec));
  v.azimuth_deg = turn[0];
  v.elevation_deg = turn[1];
  if (turn.size() == 3) v.zoom = turn[2];
}

} // namespace render
