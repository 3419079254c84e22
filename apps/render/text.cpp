#include "text.hpp"
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <ft2build.h>
#include <mutex>
#include <stdexcept>
#include <string>
#include FT_FREETYPE_H

namespace render {

namespace {

/// The one FreeType face, loaded at first use (FreeType faces are not shared between threads:
/// every use holds the mutex).
struct Font {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::mutex mutex;
  Font() {
    const char* named = std::getenv("ISPH_FONT");
    const std::string file = named && *named ? named : ISPH_FONT_FILE;
    if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FreeType cannot start");
    if (FT_New_Face(library, file.c_str(), 0, &face) != 0) {
      FT_Done_FreeType(library);
      throw std::runtime_error(fmt::format(
          "cannot load the font {} for the text in the frames: install fonts-dejavu-core "
          "(scripts/install-deps.sh), or name a TrueType font file in ISPH_FONT",
          file));
    }
  }
  ~Font() {
    FT_Done_Face(face);
    FT_Done_FreeType(library);
  }
};

Font& font() {
  static Font f;
  return f;
}

/// The next code point of UTF-8 `text` at `at` (advanced past it); U+FFFD for a broken sequence.
char32_t next_code_point(std::string_view text, std::size_t& at) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(at);
  const int extra = lead < 0x80       ? 0
                    : lead >> 5 == 6  ? 1
                    : lead >> 4 == 14 ? 2
                    : lead >> 3 == 30 ? 3
                                      : -1;
  if (extra < 0 || at + extra >= text.size()) {
    ++at;
    return U'\uFFFD';
  }
  char32_t cp = extra == 0 ? lead : lead & (0x3F >> extra);
  for (int k = 1; k <= extra; ++k) {
    if (byte(at + k) >> 6 != 2) {
      at += k;
      return U'\uFFFD';
    }
    cp = cp << 6 | (byte(at + k) & 0x3F);
  }
  at += extra + 1;
  return cp;
}

/// The font's face set to `pixels`; the caller holds the font's mutex.
FT_Face sized(Font& f, int pixels) {
  FT_Set_Pixel_Sizes(f.face, 0, static_cast<FT_UInt>(pixels));
  return f.face;
}

/// Lays out `text` in the face as sized(), calling draw(glyph slot, pen x) for each glyph;
/// returns the advance width. The caller holds the font's mutex.
template <class Draw>
int lay_out(Font& f, std::string_view text, bool render, Draw draw) {
  int pen = 0;
  FT_UInt previous = 0;
  for (std::size_t at = 0; at < text.size();) {
    const FT_UInt glyph = FT_Get_Char_Index(f.face, next_code_point(text, at));
    if (previous && glyph && FT_HAS_KERNING(f.face)) {
      FT_Vector k;
      FT_Get_Kerning(f.face, previous, glyph, FT_KERNING_DEFAULT, &k);
      pen += static_cast<int>(k.x >> 6);
    }
    if (FT_Load_Glyph(f.face, glyph, render ? FT_LOAD_RENDER : FT_LOAD_DEFAULT) != 0) continue;
    draw(f.face->glyph, pen);
    pen += static_cast<int>(f.face->glyph->advance.x >> 6);
    previous = glyph;
  }
  return pen;
}

} // namespace

void Image::fill_rect(int x, int y, int w, int h, const std::uint8_t c[3]) {
  for (int r = std::max(0, y); r < std::min(height, y + h); ++r)
    for (int q = std::max(0, x); q < std::min(width, x + w); ++q)
      std::memcpy(&rgb[3 * (std::size_t(r) * width + q)], c, 3);
}

int draw_text(Image& img, int x, int y, std::string_view text, int pixels,
              const std::uint8_t c[3]) {
  Font& f = font();
  std::lock_guard lock(f.mutex);
  const int baseline = y + static_cast<int>(sized(f, pixels)->size->metrics.ascender >> 6);
  return lay_out(f, text, true, [&](FT_GlyphSlot g, int pen) {
    const FT_Bitmap& b = g->bitmap;
    const int left = x + pen + g->bitmap_left, top = baseline - g->bitmap_top;
    for (int r = 0; r < static_cast<int>(b.rows); ++r)
      for (int q = 0; q < static_cast<int>(b.width); ++q) {
        const int px = left + q, py = top + r;
        if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
        const int alpha = b.buffer[r * b.pitch + q];
        std::uint8_t* d = &img.rgb[3 * (std::size_t(py) * img.width + px)];
        for (int a = 0; a < 3; ++a)
          d[a] = static_cast<std::uint8_t>(d[a] + (c[a] - d[a]) * alpha / 255);
      }
  });
}

int draw_label(Image& img, int x, int y, std::string_view text, int pixels,
               const std::uint8_t c[3]) {
  const int pad = 4, w = text_width(text, pixels), h = line_height(pixels);
  for (int r = std::max(0, y - pad); r < std::min(img.height, y + h + pad); ++r)
    for (int q = std::max(0, x - pad); q < std::min(img.width, x + w + pad); ++q)
      for (int a = 0; a < 3; ++a) {
        std::uint8_t& d = img.rgb[3 * (std::size_t(r) * img.width + q) + a];
        d = static_cast<std::uint8_t>(d + (255 - d) * 4 / 5);
      }
  return draw_text(img, x, y, text, pixels, c);
}

int text_width(std::string_view text, int pixels) {
  Font& f = font();
  std::lock_guard lock(f.mutex);
  sized(f, pixels);
  return lay_out(f, text, false, [](FT_GlyphSlot, int) {});
}

int line_height(int pixels) {
  Font& f = font();
  std::lock_guard lock(f.mutex);
  const FT_Size_Metrics& m = sized(f, pixels)->size->metrics;
  return static_cast<int>((m.ascender - m.descender) >> 6);
}

} // namespace render
