// Draws one Panel into its rectangle of a figure: layout, grid, ticks, labels,
// series and legend. Used by Figure::render().
#pragma once

#include "axis_ticks.hpp"
#include "canvas.hpp"
#include "plot.hpp"

namespace navbox::plot {

class PanelRenderer {
 public:
  // `scale` is the figure's font scale; line widths and sizes follow it.
  PanelRenderer(const Panel& panel, Canvas& canvas, int scale);

  // Fits the axes and lays out the panel inside `area`; returns the smallest
  // left edge of the plot area that leaves room for the y labels. Call first.
  int measure(PixelRect area);
  // Draws the panel with its plot area starting at `plot_left_px` (at least
  // measure()'s result; a figure passes the largest one so panels line up).
  void render(int plot_left_px);

 private:
  AxisLimits fit_x_limits() const;
  AxisLimits fit_y_limits(AxisLimits x) const;
  AxisTicks fit_x_ticks(AxisLimits limits, int plot_width_px) const;

  double to_pixel_x(double x) const;
  double to_pixel_y(double y) const;

  Pen pen_for(const Panel::Series& series) const;
  int marker_size_for(const Panel::Series& series) const;

  void draw_grid(const AxisTicks& x_ticks, const AxisTicks& y_ticks);
  void draw_line_series(const Panel::Series& series);
  void draw_scatter_series(const Panel::Series& series);
  void draw_axes(const AxisTicks& x_ticks);
  void draw_legend();

  const Panel& panel_;
  Canvas& canvas_;
  int scale_;
  PixelRect area_;
  PixelRect plot_;
  bool fits_ = false;
  AxisLimits x_;
  AxisLimits y_;
  AxisTicks y_ticks_;
};

}  // namespace navbox::plot
