#include "panel_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bitmap_font.hpp"
#include "decimate.hpp"

namespace navbox::plot {

namespace {

constexpr Rgb kGridColor{228, 228, 228};
constexpr Rgb kAxisColor{70, 70, 70};
constexpr Rgb kTextColor{25, 25, 25};
constexpr Rgb kLegendBorderColor{175, 175, 175};
constexpr double kPadFraction = 0.05;

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double value) {
    lo = std::min(lo, value);
    hi = std::max(hi, value);
  }
};

int round_px(double value) { return static_cast<int>(std::lround(value)); }

}  // namespace

PanelRenderer::PanelRenderer(const Panel& panel, Canvas& canvas, int scale)
    : panel_(panel), canvas_(canvas), scale_(std::max(scale, 1)) {}

AxisLimits PanelRenderer::fit_x_limits() const {
  if (panel_.x_fixed_) return *panel_.x_fixed_;
  Extent extent;
  bool any_line = false;
  for (const auto& series : panel_.series_) {
    any_line = any_line || !series.is_scatter;
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      if (std::isfinite(series.x[i]) && std::isfinite(series.y[i])) extent.add(series.x[i]);
    }
  }
  // Lines (usually time series) fill the width; scatter points get a margin.
  return autoscale_limits(extent.lo, extent.hi, any_line ? 0.0 : kPadFraction);
}

AxisLimits PanelRenderer::fit_y_limits(AxisLimits x) const {
  if (panel_.y_fixed_) return *panel_.y_fixed_;
  Extent extent;
  for (const auto& series : panel_.series_) {
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      const double xi = series.x[i];
      const double yi = series.y[i];
      if (std::isfinite(xi) && std::isfinite(yi) && xi >= x.lo && xi <= x.hi) extent.add(yi);
    }
  }
  return autoscale_limits(extent.lo, extent.hi, kPadFraction);
}

AxisTicks PanelRenderer::fit_x_ticks(AxisLimits limits, int plot_width_px) const {
  const int min_gap_px = 2 * kGlyphAdvancePx * scale_;
  AxisTicks ticks;
  for (int intervals = std::max(plot_width_px / (60 * scale_), 1); intervals >= 1; --intervals) {
    ticks = make_ticks(limits, intervals);
    int widest_px = 0;
    for (const auto& label : ticks.labels)
      widest_px = std::max(widest_px, text_width_px(label, scale_));
    const double step_px = ticks.step / (limits.hi - limits.lo) * plot_width_px;
    if (step_px >= widest_px + min_gap_px) break;
  }
  return ticks;
}

double PanelRenderer::to_pixel_x(double x) const {
  return plot_.x0 + (x - x_.lo) / (x_.hi - x_.lo) * (plot_.width() - 1);
}

double PanelRenderer::to_pixel_y(double y) const {
  return (plot_.y1 - 1) - (y - y_.lo) / (y_.hi - y_.lo) * (plot_.height() - 1);
}

Pen PanelRenderer::pen_for(const Panel::Series& series) const {
  Pen pen{series.color, series.width_px > 0 ? series.width_px : scale_, 0, 0};
  if (series.style == LineStyle::kDashed) {
    pen.dash_on_px = 7 * scale_ + 2 * pen.width_px;
    pen.dash_off_px = 4 * scale_ + pen.width_px;
  } else if (series.style == LineStyle::kDotted) {
    pen.dash_on_px = pen.width_px;
    pen.dash_off_px = 2 * scale_ + pen.width_px;
  }
  return pen;
}

int PanelRenderer::marker_size_for(const Panel::Series& series) const {
  return series.size_px > 0 ? series.size_px : 2 * scale_ + 3;
}

int PanelRenderer::measure(PixelRect area) {
  const int lh = text_height_px(scale_);
  const int pad = 6 * scale_;
  const int tick_px = 4 * scale_;
  area_ = area;
  x_ = fit_x_limits();
  y_ = fit_y_limits(x_);

  plot_.y0 = area.y0 + (panel_.title_.empty() ? 2 * pad : 2 * pad + lh);
  plot_.y1 = area.y1 - (pad + tick_px + pad / 2 + lh + (panel_.x_label_.empty() ? 0 : pad + lh));
  fits_ = plot_.height() >= 2 * lh;
  if (!fits_) return area.x0;

  y_ticks_ = make_ticks(y_, std::clamp(plot_.height() / (3 * lh), 2, 12));
  int y_tick_label_width_px = 0;
  for (const auto& label : y_ticks_.labels) {
    y_tick_label_width_px = std::max(y_tick_label_width_px, text_width_px(label, scale_));
  }
  return area.x0 + pad + (panel_.y_label_.empty() ? 0 : lh + pad) + y_tick_label_width_px +
         pad / 2 + tick_px;
}

void PanelRenderer::render(int plot_left_px) {
  const int lh = text_height_px(scale_);
  plot_.x0 = plot_left_px;
  plot_.x1 = area_.x1 - (12 * scale_ + 3 * kGlyphAdvancePx * scale_);
  if (!fits_ || plot_.width() < 4 * lh) return;  // no room for a plot area: draw nothing
  const AxisTicks x_ticks = fit_x_ticks(x_, plot_.width());

  draw_grid(x_ticks, y_ticks_);
  canvas_.set_clip(plot_);
  for (const auto& series : panel_.series_) {
    if (series.is_scatter) {
      draw_scatter_series(series);
    } else {
      draw_line_series(series);
    }
  }
  canvas_.reset_clip();
  draw_axes(x_ticks);
  draw_legend();
}

void PanelRenderer::draw_grid(const AxisTicks& x_ticks, const AxisTicks& y_ticks) {
  for (const double value : x_ticks.values) {
    const int x = round_px(to_pixel_x(value));
    canvas_.fill_rect({x, plot_.y0, x + 1, plot_.y1}, kGridColor);
  }
  for (const double value : y_ticks.values) {
    const int y = round_px(to_pixel_y(value));
    canvas_.fill_rect({plot_.x0, y, plot_.x1, y + 1}, kGridColor);
  }
}

void PanelRenderer::draw_line_series(const Panel::Series& series) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<PixelPoint> points(series.x.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool finite = std::isfinite(series.x[i]) && std::isfinite(series.y[i]);
    points[i] = finite ? PixelPoint{to_pixel_x(series.x[i]), to_pixel_y(series.y[i])}
                       : PixelPoint{nan, nan};
  }
  const std::vector<PixelPoint> path = decimate_min_max(points);
  const Pen pen = pen_for(series);
  DashPhase phase;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PixelPoint& point = path[i];
    if (std::isnan(point.y)) continue;
    const bool has_previous = i > 0 && !std::isnan(path[i - 1].y);
    const bool has_next = i + 1 < path.size() && !std::isnan(path[i + 1].y);
    if (has_previous) {
      canvas_.line(path[i - 1].x, path[i - 1].y, point.x, point.y, pen, phase);
    } else if (!has_next) {
      canvas_.line(point.x, point.y, point.x, point.y, pen, phase);  // isolated point
    }
  }
}

void PanelRenderer::draw_scatter_series(const Panel::Series& series) {
  const int size_px = marker_size_for(series);
  for (std::size_t i = 0; i < series.x.size(); ++i) {
    if (!std::isfinite(series.x[i]) || !std::isfinite(series.y[i])) continue;
    canvas_.marker(to_pixel_x(series.x[i]), to_pixel_y(series.y[i]), series.shape, size_px,
                   series.color);
  }
}

void PanelRenderer::draw_axes(const AxisTicks& x_ticks) {
  const int lh = text_height_px(scale_);
  const int cap_px = 7 * scale_;  // height of capitals and digits
  const int pad = 6 * scale_;
  const int tick_px = 4 * scale_;
  const TextStyle style{kTextColor, scale_, false};

  canvas_.outline_rect({plot_.x0 - 1, plot_.y0 - 1, plot_.x1 + 1, plot_.y1 + 1}, kAxisColor);
  for (std::size_t i = 0; i < x_ticks.values.size(); ++i) {
    const int x = round_px(to_pixel_x(x_ticks.values[i]));
    canvas_.fill_rect({x, plot_.y1 + 1, x + 1, plot_.y1 + 1 + tick_px}, kAxisColor);
    const std::string& label = x_ticks.labels[i];
    canvas_.text(x - text_width_px(label, scale_) / 2, plot_.y1 + tick_px + pad / 2, label, style);
  }
  for (std::size_t i = 0; i < y_ticks_.values.size(); ++i) {
    const int y = round_px(to_pixel_y(y_ticks_.values[i]));
    canvas_.fill_rect({plot_.x0 - 1 - tick_px, y, plot_.x0 - 1, y + 1}, kAxisColor);
    const std::string& label = y_ticks_.labels[i];
    canvas_.text(plot_.x0 - tick_px - pad / 2 - text_width_px(label, scale_), y - cap_px / 2, label,
                 style);
  }
  if (!panel_.title_.empty()) {
    const TextStyle title_style{kTextColor, scale_, true};
    const int width_px = text_width_px(panel_.title_, scale_) + 1;
    canvas_.text(plot_.x0 + (plot_.width() - width_px) / 2, area_.y0 + pad, panel_.title_,
                 title_style);
  }
  if (!panel_.x_label_.empty()) {
    const int width_px = text_width_px(panel_.x_label_, scale_);
    canvas_.text(plot_.x0 + (plot_.width() - width_px) / 2, plot_.y1 + tick_px + pad / 2 + lh + pad,
                 panel_.x_label_, style);
  }
  if (!panel_.y_label_.empty()) {
    const int width_px = text_width_px(panel_.y_label_, scale_);
    canvas_.text_vertical(area_.x0 + pad, plot_.y0 + (plot_.height() + width_px) / 2,
                          panel_.y_label_, style);
  }
}

void PanelRenderer::draw_legend() {
  std::vector<const Panel::Series*> entries;
  for (const auto& series : panel_.series_) {
    if (!series.label.empty()) entries.push_back(&series);
  }
  if (entries.empty() || panel_.legend_ == LegendPlacement::kHidden) return;

  const int lh = text_height_px(scale_);
  const int inner = 5 * scale_;
  const int row_px = lh + 4 * scale_;
  const int sample_px = 24 * scale_;
  int label_width_px = 0;
  for (const auto* series : entries) {
    label_width_px = std::max(label_width_px, text_width_px(series->label, scale_));
  }
  const int count = static_cast<int>(entries.size());
  const int width_px = inner + sample_px + inner + label_width_px + inner;
  const int height_px = inner + count * row_px - 4 * scale_ + inner;
  const int inset = 6 * scale_;
  const bool at_left = panel_.legend_ == LegendPlacement::kUpperLeft ||
                       panel_.legend_ == LegendPlacement::kLowerLeft;
  const bool at_top = panel_.legend_ == LegendPlacement::kUpperLeft ||
                      panel_.legend_ == LegendPlacement::kUpperRight;
  const int x0 = at_left ? plot_.x0 + inset : plot_.x1 - inset - width_px;
  const int y0 = at_top ? plot_.y0 + inset : plot_.y1 - inset - height_px;
  const PixelRect box{x0, y0, x0 + width_px, y0 + height_px};

  canvas_.set_clip(plot_);
  canvas_.fill_rect(box, colors::kWhite);
  canvas_.outline_rect(box, kLegendBorderColor);
  const TextStyle style{kTextColor, scale_, false};
  for (int row = 0; row < count; ++row) {
    const Panel::Series& series = *entries[static_cast<std::size_t>(row)];
    const int text_y = box.y0 + inner + row * row_px;
    const double mid_y = text_y + (7 * scale_) / 2;
    const double sample_x0 = box.x0 + inner;
    if (series.is_scatter) {
      canvas_.marker(sample_x0 + sample_px / 2.0, mid_y, series.shape, marker_size_for(series),
                     series.color);
    } else {
      canvas_.line(sample_x0, mid_y, sample_x0 + sample_px, mid_y, pen_for(series));
    }
    canvas_.text(box.x0 + inner + sample_px + inner, text_y, series.label, style);
  }
  canvas_.reset_clip();
}

}  // namespace navbox::plot
