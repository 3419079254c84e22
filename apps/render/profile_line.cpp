#include "profile_line.hpp"
#include <cmath>

namespace render {

std::vector<Polyline> profile_line(const isph::HeightProfile& h, const std::vector<double>& height,
                                   double max_gap) {
  std::vector<Polyline> pieces;
  Polyline piece;
  const auto close = [&] {
    if (piece.size() > 1) pieces.push_back(piece);
    piece.clear();
  };
  for (std::size_t b = 0; b < height.size(); ++b) {
    if (std::isnan(height[b])) {
      close();
      continue;
    }
    const std::array<double, 2> p{h.x(b), height[b]};
    if (!piece.empty() && std::hypot(p[0] - piece.back()[0], p[1] - piece.back()[1]) > max_gap)
      close();
    piece.push_back(p);
  }
  close();
  return pieces;
}

} // namespace render
