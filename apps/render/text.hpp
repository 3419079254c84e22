#pragma once
/// \file text.hpp
/// The images frames are drawn into, and the text burnt into them (time stamp, legends,
/// colour-bar values, labels): FreeType with DejaVu Sans, anti-aliased at any pixel size.
#include <cstdint>
#include <string_view>
#include <vector>

namespace render {

/// An RGB image, row 0 at the top.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb; ///< width * height * 3
  void fill_rect(int x, int y, int w, int h, const std::uint8_t c[3]);
};

/// Draws `text` (UTF-8) with the top of its line at y and its pen starting at x, `pixels` the
/// font's size (em height), blended over the image in colour `c`. Returns the text's advance
/// width in pixels. The font is DejaVu Sans (the file found when the project was configured, or
/// the TrueType file named by the environment variable ISPH_FONT); std::runtime_error naming the
/// file and the package when it cannot be loaded.
int draw_text(Image& img, int x, int y, std::string_view text, int pixels, const std::uint8_t c[3]);

/// draw_text() over a box of white at 80 % (4 pixels of padding), so that a label laid over the
/// particles or the walls reads; returns the text's advance width.
int draw_label(Image& img, int x, int y, std::string_view text, int pixels,
               const std::uint8_t c[3]);

/// The advance width in pixels of `text` at `pixels`.
int text_width(std::string_view text, int pixels);

/// The height of a line of text at `pixels` (ascender to descender).
int line_height(int pixels);

} // namespace render
