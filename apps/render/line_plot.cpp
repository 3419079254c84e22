#include "line_plot.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace render {

namespace {

const std::uint8_t black[3] = {0, 0, 0}, grey[3] = {200, 200, 200};
const std::uint8_t palette[][3] = {{31, 119, 180},  {214, 39, 40}, {44, 160, 44},  {255, 127, 14},
                                   {148, 103, 189}, {140, 86, 75}, {23, 190, 207}, {127, 127, 127}};

/// A line of width 2 from (x0, y0) to (x1, y1) (simple DDA).
void draw_line(render::Image& img, double x0, double y0, double x1, double y1,
               const std::uint8_t c[3]) {
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    img.fill_rect(static_cast<int>(std::lround(x0 + t * (x1 - x0))),
                  static_cast<int>(std::lround(y0 + t * (y1 - y0))), 2, 2, c);
  }
}

std::string tick_text(double v) {
  if (v == 0.0) return "0";
  const double a = std::abs(v);
  return a >= 1e-2 && a < 1e4 ? fmt::format("{:.3g}", v) : fmt::format("{:.1e}", v);
}

} // namespace

render::Image line_plot(const std::string& title, const std::string& x_label,
                        const std::string& y_label, const std::vector<Series>& series, int width,
                        int height) {
  render::Image img;
  img.width = width;
  img.height = height;
  img.rgb.assign(static_cast<std::size_t>(width) * height * 3, 255);
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const auto& s : series)
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      x_lo = std::min(x_lo, s.x[k]), x_hi = std::max(x_hi, s.x[k]);
      y_lo = std::min(y_lo, s.y[k]), y_hi = std::max(y_hi, s.y[k]);
    }
  if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  if (y_lo >= 0) y_lo = 0;
  if (y_hi <= y_lo) y_hi = y_lo + 1;
  if (x_hi <= x_lo) x_hi = x_lo + 1;
  const int left = 110, right = width - 240, top = 40, bottom = height - 50;
  const auto px = [&](double x) { return left + (x - x_lo) / (x_hi - x_lo) * (right - left); };
  const auto py = [&](double y) { return bottom - (y - y_lo) / (y_hi - y_lo) * (bottom - top); };
  for (int k = 0; k <= 5; ++k) { // grid and ticks
    const double xv = x_lo + k * (x_hi - x_lo) / 5, yv = y_lo + k * (y_hi - y_lo) / 5;
    draw_line(img, px(xv), top, px(xv), bottom, grey);
    draw_line(img, left, py(yv), right, py(yv), grey);
    const auto xt = tick_text(xv), yt = tick_text(yv);
    render::draw_text(img, static_cast<int>(px(xv)) - render::text_width(xt, 2) / 2, bottom + 8, xt,
                      2, black);
    render::draw_text(img, left - 8 - render::text_width(yt, 2), static_cast<int>(py(yv)) - 7, yt,
                      2, black);
  }
  draw_line(img, left, bottom, right, bottom, black);
  draw_line(img, left, top, left, bottom, black);
  render::draw_text(img, left, 10, title + "  [" + y_label + "]", 2, black);
  render::draw_text(img, (left + right) / 2 - render::text_width(x_label, 2) / 2, height - 22,
                    x_label, 2, black);
  for (std::size_t s = 0; s < series.size(); ++s) {
    const auto* c = palette[s % std::size(palette)];
    const auto& S = series[s];
    for (std::size_t k = 1; k < S.x.size(); ++k)
      if (std::isfinite(S.y[k - 1]) && std::isfinite(S.y[k]))
        draw_line(img, px(S.x[k - 1]), py(S.y[k - 1]), px(S.x[k]), py(S.y[k]), c);
    const int ly = top + 10 + static_cast<int>(s) * 22;
    img.fill_rect(right + 12, ly + 4, 20, 6, c);
    render::draw_text(img, right + 38, ly, S.name.substr(0, 16), 2, black);
  }
  return img;
}

} // namespace render
