#include "canvas.hpp"

#include <algorithm>
#include <cmath>

#include "bitmap_font.hpp"

namespace navbox::plot {

namespace {

// Liang-Barsky clip of the segment to [lo_x, hi_x] x [lo_y, hi_y]; false when
// nothing is left.
bool clip_segment(double& x0, double& y0, double& x1, double& y1, double lo_x, double lo_y,
                  double hi_x, double hi_y) {
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  double t_enter = 0.0;
  double t_leave = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - lo_x, hi_x - x0, y0 - lo_y, hi_y - y0};
  for (int edge = 0; edge < 4; ++edge) {
    if (p[edge] == 0.0) {
      if (q[edge] < 0.0) return false;
      continue;
    }
    const double t = q[edge] / p[edge];
    if (p[edge] < 0.0) {
      t_enter = std::max(t_enter, t);
    } else {
      t_leave = std::min(t_leave, t);
    }
    if (t_enter > t_leave) return false;
  }
  const double start_x = x0;
  const double start_y = y0;
  x0 = start_x + t_enter * dx;
  y0 = start_y + t_enter * dy;
  x1 = start_x + t_leave * dx;
  y1 = start_y + t_leave * dy;
  return true;
}

int to_pixel(double coordinate) { return static_cast<int>(std::lround(coordinate)); }

}  // namespace

Canvas::Canvas(RgbImage& image) : image_(image) { reset_clip(); }

void Canvas::set_clip(PixelRect clip) {
  clip_ = {std::max(clip.x0, 0), std::max(clip.y0, 0), std::min(clip.x1, image_.width()),
           std::min(clip.y1, image_.height())};
}

void Canvas::reset_clip() { clip_ = {0, 0, image_.width(), image_.height()}; }

void Canvas::put(int x, int y, Rgb color) {
  if (clip_.contains(x, y)) image_.set_pixel(x, y, color);
}

void Canvas::fill_rect(PixelRect rect, Rgb color) {
  const int x0 = std::max(rect.x0, clip_.x0);
  const int x1 = std::min(rect.x1, clip_.x1);
  const int y0 = std::max(rect.y0, clip_.y0);
  const int y1 = std::min(rect.y1, clip_.y1);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) image_.set_pixel(x, y, color);
  }
}

void Canvas::outline_rect(PixelRect rect, Rgb color, int width_px) {
  const int w = std::max(width_px, 1);
  fill_rect({rect.x0, rect.y0, rect.x1, rect.y0 + w}, color);
  fill_rect({rect.x0, rect.y1 - w, rect.x1, rect.y1}, color);
  fill_rect({rect.x0, rect.y0, rect.x0 + w, rect.y1}, color);
  fill_rect({rect.x1 - w, rect.y0, rect.x1, rect.y1}, color);
}

void Canvas::brush(int x, int y, int width_px, Rgb color) {
  if (width_px <= 1) {
    put(x, y, color);
    return;
  }
  const int before = (width_px - 1) / 2;
  fill_rect({x - before, y - before, x - before + width_px, y - before + width_px}, color);
}

void Canvas::line(double x0, double y0, double x1, double y1, const Pen& pen) {
  DashPhase phase;
  line(x0, y0, x1, y1, pen, phase);
}

void Canvas::line(double x0, double y0, double x1, double y1, const Pen& pen, DashPhase& phase) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) {
    return;
  }
  const double margin = pen.width_px;
  const double segment_length = std::hypot(x1 - x0, y1 - y0);
  if (!clip_segment(x0, y0, x1, y1, clip_.x0 - margin, clip_.y0 - margin, clip_.x1 + margin,
                    clip_.y1 + margin)) {
    phase.travelled_px += static_cast<int>(segment_length);
    return;
  }
  const int steps =
      std::max(std::abs(to_pixel(x1) - to_pixel(x0)), std::abs(to_pixel(y1) - to_pixel(y0)));
  const int period = pen.dash_on_px + pen.dash_off_px;
  for (int step = 0; step <= steps; ++step) {
    const bool is_joint = step == steps && steps > 0;
    const bool ink =
        period <= 0 || pen.dash_off_px <= 0 || phase.travelled_px % period < pen.dash_on_px;
    if (ink) {
      const double t = steps == 0 ? 0.0 : static_cast<double>(step) / steps;
      brush(to_pixel(x0 + t * (x1 - x0)), to_pixel(y0 + t * (y1 - y0)), pen.width_px, pen.color);
    }
    // The last pixel is the next segment's first: count it once.
    if (!is_joint) ++phase.travelled_px;
  }
}

void Canvas::marker(double x, double y, MarkerShape shape, int size_px, Rgb color) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  const int cx = to_pixel(x);
  const int cy = to_pixel(y);
  const int r = std::max(size_px / 2, 1);
  switch (shape) {
    case MarkerShape::kCircle:
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy <= r * r + r / 2) put(cx + dx, cy + dy, color);
        }
      }
      break;
    case MarkerShape::kSquare:
      fill_rect({cx - r, cy - r, cx + r + 1, cy + r + 1}, color);
      break;
    case MarkerShape::kDiamond:
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (std::abs(dx) + std::abs(dy) <= r) put(cx + dx, cy + dy, color);
        }
      }
      break;
    case MarkerShape::kCross:
      for (int d = -r; d <= r; ++d) {
        brush(cx + d, cy + d, 2, color);
        brush(cx + d, cy - d, 2, color);
      }
      break;
    case MarkerShape::kPlus:
      for (int d = -r; d <= r; ++d) {
        brush(cx + d, cy, 2, color);
        brush(cx, cy + d, 2, color);
      }
      break;
  }
}

void Canvas::glyph(int x, int y, char c, const TextStyle& style, bool vertical) {
  const int s = std::max(style.scale, 1);
  for (int row = 0; row < kGlyphHeightPx; ++row) {
    for (int column = 0; column < kGlyphWidthPx; ++column) {
      if (!glyph_pixel(c, column, row)) continue;
      const int extra = style.bold ? 1 : 0;
      if (vertical) {
        // (column, row) of upright text maps to (+row, -column).
        fill_rect({x + row * s, y - (column + 1) * s - extra, x + (row + 1) * s, y - column * s},
                  style.color);
      } else {
        fill_rect({x + column * s, y + row * s, x + (column + 1) * s + extra, y + (row + 1) * s},
                  style.color);
      }
    }
  }
}

void Canvas::text(int x, int y, std::string_view text, const TextStyle& style) {
  const int advance = kGlyphAdvancePx * std::max(style.scale, 1);
  for (const char c : text) {
    glyph(x, y, c, style, false);
    x += advance;
  }
}

void Canvas::text_vertical(int x, int y, std::string_view text, const TextStyle& style) {
  const int advance = kGlyphAdvancePx * std::max(style.scale, 1);
  for (const char c : text) {
    glyph(x, y, c, style, true);
    y -= advance;
  }
}

}  // namespace navbox::plot
