// Raster drawing on an RgbImage: clipped lines with width and dash pattern,
// rectangles, markers and bitmap-font text.
#pragma once

#include <string_view>

#include "png_writer.hpp"

namespace navbox::plot {

// Half-open pixel rectangle [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

struct Pen {
  Rgb color;
  int width_px = 1;
  int dash_on_px = 0;  // 0: solid line
  int dash_off_px = 0;
};

// Where a dashed polyline is in its dash pattern; carry it from segment to
// segment so the pattern runs on across joints.
struct DashPhase {
  int travelled_px = 0;
};

enum class MarkerShape { kCircle, kSquare, kCross, kPlus, kDiamond };

struct TextStyle {
  Rgb color;
  int scale = 1;
  bool bold = false;
};

class Canvas {
 public:
  explicit Canvas(RgbImage& image);

  // Every primitive draws only inside the clip rectangle (default: the image).
  void set_clip(PixelRect clip);
  void reset_clip();
  const PixelRect& clip() const { return clip_; }

  void put(int x, int y, Rgb color);
  void fill_rect(PixelRect rect, Rgb color);
  void outline_rect(PixelRect rect, Rgb color, int width_px = 1);

  // Line between pixel-centre coordinates; clipped before rasterizing, so far
  // off-canvas end points are fine. Non-finite end points draw nothing.
  void line(double x0, double y0, double x1, double y1, const Pen& pen, DashPhase& phase);
  void line(double x0, double y0, double x1, double y1, const Pen& pen);

  void marker(double x, double y, MarkerShape shape, int size_px, Rgb color);

  // Text with its top-left corner at (x, y).
  void text(int x, int y, std::string_view text, const TextStyle& style);
  // Text turned 90 degrees counter-clockwise, read bottom to top; (x, y) is
  // the bottom-left corner of the turned text, the glyph tops face -x.
  void text_vertical(int x, int y, std::string_view text, const TextStyle& style);

 private:
  void brush(int x, int y, int width_px, Rgb color);
  void glyph(int x, int y, char c, const TextStyle& style, bool vertical);

  RgbImage& image_;
  PixelRect clip_;
};

}  // namespace navbox::plot
