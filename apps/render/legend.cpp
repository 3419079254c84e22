#include "legend.hpp"
#include "palette.hpp"
#include "text.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace render {

namespace {

/// A colour bar's value: 3 significant digits, or 3 in exponent form outside [0.01, 10^4).
std::string format_value(double v) {
  if (v == 0.0) return "0";
  const double a = std::abs(v);
  if (a >= 1e4 || a < 1e-2) return fmt::format("{:.2e}", v);
  return fmt::format("{:.3g}", v);
}

} // namespace

int label_pixels(int height) {
  return std::clamp(height / 40, 13, 20);
}

void draw_legend(Image& img, int left, const Style& style, const std::vector<int>& phases) {
  const int label = label_pixels(img.height), row = line_height(label);
  const int lx = left + 16;
  if (style.color == ColorBy::Phase) {
    for (std::size_t k = 0; k < phases.size(); ++k) {
      const int y = 16 + static_cast<int>(k) * (row + 10);
      img.fill_rect(lx, y + (row - label) / 2, label, label, phase_colours[phases[k]].data());
      draw_text(img, lx + label + 10, y, phase_names[phases[k]], label, ink.data());
    }
    return;
  }
  // The title on two rows where one does not fit the band.
  const std::string title = field_title(style.color);
  const auto cut = title.rfind(' ');
  int top = 12;
  if (text_width(title, label) > legend_width - 24 && cut != std::string::npos) {
    draw_text(img, lx, top, title.substr(0, cut), label, ink.data());
    draw_text(img, lx, top + row, title.substr(cut + 1), label, ink.data());
    top += 2 * row;
  } else {
    draw_text(img, lx, top, title, label, ink.data());
    top += row;
  }
  top += row / 2;
  const int bar_h = img.height - top - row, bar_w = 24;
  for (int r = 0; r < bar_h; ++r)
    img.fill_rect(lx, top + r, bar_w, 1, colormap(1.0 - double(r) / (bar_h - 1)).data());
  const double range = style.value_max - style.value_min;
  for (int k = 0; k <= 4; ++k) {
    const int y = top + (bar_h - 1) * (4 - k) / 4;
    img.fill_rect(lx + bar_w, y, 6, 1, ink.data());
    draw_text(img, lx + bar_w + 10, y - row / 2, format_value(style.value_min + range * k / 4),
              label, ink.data());
  }
}

std::vector<int> phases_shown(const std::vector<const isph::FrameData*>& frames,
                              const Style& style) {
  std::array<bool, phase_count> seen{};
  for (const isph::FrameData* f : frames)
    for (const int ph : f->phase)
      seen[std::clamp(ph, 0, phase_count - 1)] = true;
  seen[static_cast<int>(isph::Phase::Wall)] &= style.walls;
  std::vector<int> out;
  for (int k = 0; k < phase_count; ++k)
    if (seen[k]) out.push_back(k);
  return out;
}

Image legend_image(const Style& style, const std::vector<int>& phases, int height) {
  Image img;
  img.width = legend_width;
  img.height = height;
  img.rgb.assign(std::size_t(img.width) * height * 3, 255);
  draw_legend(img, 0, style, phases);
  return img;
}

Image stack_images(const std::vector<Image>& images, const std::vector<std::string>& labels,
                   const Image* legend) {
  Image all;
  for (const auto& im : images) {
    all.width = std::max(all.width, im.width);
    all.height += im.height;
  }
  const int stack_w = all.width;
  if (legend) {
    all.width += legend->width;
    all.height = std::max(all.height, legend->height);
  }
  all.rgb.assign(std::size_t(all.width) * all.height * 3, 255);
  const auto paste = [&](const Image& im, int left, int top) {
    for (int r = 0; r < im.height; ++r)
      std::copy_n(im.rgb.begin() + 3 * std::size_t(r) * im.width, 3 * im.width,
                  all.rgb.begin() + 3 * (std::size_t(top + r) * all.width + left));
  };
  int top = 0;
  for (std::size_t k = 0; k < images.size(); ++k) {
    const Image& im = images[k];
    paste(im, 0, top);
    const int label = label_pixels(im.height);
    if (k < labels.size())
      draw_label(all, 12, top + im.height - line_height(label) - 8, labels[k], label, ink.data());
    top += im.height;
  }
  if (legend) paste(*legend, stack_w, 0);
  return all;
}

} // namespace render
