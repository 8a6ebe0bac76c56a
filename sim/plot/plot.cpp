#include "plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "bitmap_font.hpp"
#include "panel_renderer.hpp"

namespace navbox::plot {

namespace {

constexpr std::array<Rgb, 10> kPalette = {
    colors::kBlue,  colors::kOrange, colors::kGreen, colors::kRed,   colors::kPurple,
    colors::kBrown, colors::kPink,   colors::kGray,  colors::kOlive, colors::kCyan};

AxisLimits checked_limits(const char* axis, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
    throw std::invalid_argument(std::string("Panel::") + axis +
                                "_limits: need finite lo < hi, got [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  return {lo, hi};
}

int default_font_scale(int width_px, int height_px) {
  const int short_side_px = std::min(width_px, height_px);
  if (short_side_px < 1000) return 1;
  if (short_side_px < 1600) return 2;
  return 3;
}

}  // namespace

Rgb palette_color(std::size_t index) { return kPalette[index % kPalette.size()]; }

Panel& Panel::title(std::string text) {
  title_ = std::move(text);
  return *this;
}

Panel& Panel::x_label(std::string text) {
  x_label_ = std::move(text);
  return *this;
}

Panel& Panel::y_label(std::string text) {
  y_label_ = std::move(text);
  return *this;
}

Panel& Panel::x_limits(double lo, double hi) {
  x_fixed_ = checked_limits("x", lo, hi);
  return *this;
}

Panel& Panel::y_limits(double lo, double hi) {
  y_fixed_ = checked_limits("y", lo, hi);
  return *this;
}

Panel& Panel::legend(LegendPlacement placement) {
  legend_ = placement;
  return *this;
}

Panel::Series& Panel::add_series(std::span<const double> x, std::span<const double> y,
                                 const std::optional<Rgb>& color) {
  if (x.size() != y.size()) {
    throw std::invalid_argument("Panel: series x has " + std::to_string(x.size()) +
                                " values but y has " + std::to_string(y.size()));
  }
  Series& series = series_.emplace_back();
  series.x.assign(x.begin(), x.end());
  series.y.assign(y.begin(), y.end());
  series.color = color.value_or(palette_color(series_.size() - 1));
  return series;
}

Panel& Panel::line(std::span<const double> x, std::span<const double> y, LineOptions options) {
  Series& series = add_series(x, y, options.color);
  series.label = std::move(options.label);
  series.style = options.style;
  series.width_px = options.width_px;
  return *this;
}

Panel& Panel::scatter(std::span<const double> x, std::span<const double> y,
                      ScatterOptions options) {
  Series& series = add_series(x, y, options.color);
  series.is_scatter = true;
  series.label = std::move(options.label);
  series.shape = options.shape;
  series.size_px = options.size_px;
  return *this;
}

Figure::Figure(int width_px, int height_px, std::size_t panel_count)
    : width_px_(width_px),
      height_px_(height_px),
      font_scale_(default_font_scale(width_px, height_px)),
      panels_(panel_count) {
  if (width_px <= 0 || height_px <= 0 || panel_count == 0) {
    throw std::invalid_argument("Figure: need a positive size and at least one panel, got " +
                                std::to_string(width_px) + "x" + std::to_string(height_px) +
                                " with " + std::to_string(panel_count) + " panels");
  }
}

Figure& Figure::title(std::string text) {
  title_ = std::move(text);
  return *this;
}

Figure& Figure::font_scale(int scale) {
  if (scale < 1) throw std::invalid_argument("Figure::font_scale: scale must be >= 1");
  font_scale_ = scale;
  return *this;
}

Panel& Figure::panel(std::size_t index) { return panels_.at(index); }

const Panel& Figure::panel(std::size_t index) const { return panels_.at(index); }

RgbImage Figure::render() const {
  RgbImage image(width_px_, height_px_, colors::kWhite);
  Canvas canvas(image);
  const int pad = 6 * font_scale_;
  int top = 0;
  if (!title_.empty()) {
    const int title_scale = font_scale_ + 1;
    const TextStyle style{colors::kBlack, title_scale, true};
    canvas.text((width_px_ - text_width_px(title_, title_scale)) / 2, pad, title_, style);
    top = 2 * pad + text_height_px(title_scale);
  }
  const int count = static_cast<int>(panels_.size());
  const int panel_height_px = (height_px_ - top) / count;
  // Measure every panel first so all plot areas share one left edge.
  std::vector<PanelRenderer> renderers;
  renderers.reserve(panels_.size());
  int plot_left_px = 0;
  for (int i = 0; i < count; ++i) {
    const PixelRect area{0, top + i * panel_height_px, width_px_, top + (i + 1) * panel_height_px};
    renderers.emplace_back(panels_[static_cast<std::size_t>(i)], canvas, font_scale_);
    plot_left_px = std::max(plot_left_px, renderers.back().measure(area));
  }
  for (auto& renderer : renderers) renderer.render(plot_left_px);
  return image;
}

void Figure::save_png(const std::filesystem::path& path) const { write_png_file(path, render()); }

}  // namespace navbox::plot
