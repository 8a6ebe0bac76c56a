// Embedded 5x8 bitmap font for printable ASCII (32..126).
//
// Each glyph is 5 columns by 8 rows: rows 0..6 hold capitals, digits and the
// x-height body, row 7 holds descenders (g, j, p, q, y, comma). Glyphs advance
// 6 columns, so text is 6 * n - 1 pixels wide at scale 1. Characters outside
// 32..126 draw as '?'.
#pragma once

#include <string_view>

namespace navbox::plot {

inline constexpr int kGlyphWidthPx = 5;
inline constexpr int kGlyphHeightPx = 8;
inline constexpr int kGlyphAdvancePx = 6;

// True where glyph `c` has ink at (column, row); false outside the glyph.
bool glyph_pixel(char c, int column, int row);

// Width and height in pixels of `text` drawn with integer magnification `scale`.
int text_width_px(std::string_view text, int scale);
int text_height_px(int scale);

}  // namespace navbox::plot
