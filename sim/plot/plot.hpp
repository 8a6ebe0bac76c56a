// Figures for test and simulation reports: a vertical stack of panels, each
// with title, axis labels, nice ticks, grid, line and scatter series and a
// legend, rendered to an RgbImage or a PNG file. No dependencies beyond the
// standard library.
//
//   navbox::plot::Figure figure(1200, 1600, 2);
//   figure.title("flight 1");
//   figure.panel(0).title("position").x_label("t [s]").y_label("x [m]")
//       .line(t, x_true, {.label = "truth"})
//       .line(t, x_est, {.label = "LR-INS", .style = navbox::plot::LineStyle::kDashed});
//   figure.save_png("out/flight.png");
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "axis_ticks.hpp"
#include "canvas.hpp"
#include "png_writer.hpp"

namespace navbox::plot {

namespace colors {
inline constexpr Rgb kBlue{31, 119, 180};
inline constexpr Rgb kOrange{255, 127, 14};
inline constexpr Rgb kGreen{44, 160, 44};
inline constexpr Rgb kRed{214, 39, 40};
inline constexpr Rgb kPurple{148, 103, 189};
inline constexpr Rgb kBrown{140, 86, 75};
inline constexpr Rgb kPink{227, 119, 194};
inline constexpr Rgb kGray{127, 127, 127};
inline constexpr Rgb kOlive{188, 189, 34};
inline constexpr Rgb kCyan{23, 190, 207};
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kWhite{255, 255, 255};
}  // namespace colors

// The colour series get, in order, when they name none (cycles after 10).
Rgb palette_color(std::size_t index);

enum class LineStyle { kSolid, kDashed, kDotted };
enum class LegendPlacement { kUpperRight, kUpperLeft, kLowerRight, kLowerLeft, kHidden };

struct LineOptions {
  std::string label;  // listed in the legend when not empty
  std::optional<Rgb> color;
  LineStyle style = LineStyle::kSolid;
  int width_px = 0;  // 0: the figure's default line width
};

struct ScatterOptions {
  std::string label;
  std::optional<Rgb> color;
  MarkerShape shape = MarkerShape::kCircle;
  int size_px = 0;  // 0: the figure's default marker size
};

// One subplot. Series are copied in, so the caller's buffers may go away.
// Non-finite values are skipped: NaN in a line series breaks the line.
class Panel {
 public:
  Panel& title(std::string text);
  Panel& x_label(std::string text);
  Panel& y_label(std::string text);
  // Fixed limits; without them the axis is fitted to the data. Throw
  // std::invalid_argument unless lo < hi and both are finite.
  Panel& x_limits(double lo, double hi);
  Panel& y_limits(double lo, double hi);
  Panel& legend(LegendPlacement placement);

  // x and y must have the same length (std::invalid_argument otherwise).
  Panel& line(std::span<const double> x, std::span<const double> y, LineOptions options = {});
  Panel& scatter(std::span<const double> x, std::span<const double> y, ScatterOptions options = {});

  std::size_t series_count() const { return series_.size(); }

 private:
  friend class Figure;
  friend class PanelRenderer;

  struct Series {
    std::vector<double> x;
    std::vector<double> y;
    bool is_scatter = false;
    std::string label;
    Rgb color;
    LineStyle style = LineStyle::kSolid;
    int width_px = 0;
    MarkerShape shape = MarkerShape::kCircle;
    int size_px = 0;
  };

  Series& add_series(std::span<const double> x, std::span<const double> y,
                     const std::optional<Rgb>& color);

  std::string title_;
  std::string x_label_;
  std::string y_label_;
  std::optional<AxisLimits> x_fixed_;
  std::optional<AxisLimits> y_fixed_;
  LegendPlacement legend_ = LegendPlacement::kUpperRight;
  std::vector<Series> series_;
};

class Figure {
 public:
  // Throws std::invalid_argument for non-positive sizes or panel counts.
  Figure(int width_px, int height_px, std::size_t panel_count = 1);

  Figure& title(std::string text);
  // Text magnification; by default 1 below 1000 px on the short side, 2 up
  // to 1600 px, then 3. Line widths and marker sizes follow it.
  Figure& font_scale(int scale);

  // Panels are stacked top to bottom; throws std::out_of_range past the end.
  Panel& panel(std::size_t index);
  const Panel& panel(std::size_t index) const;
  std::size_t panel_count() const { return panels_.size(); }

  RgbImage render() const;
  // Renders and writes a PNG; throws std::runtime_error with the path and the
  // reason when the file cannot be written.
  void save_png(const std::filesystem::path& path) const;

 private:
  int width_px_;
  int height_px_;
  int font_scale_;
  std::string title_;
  std::vector<Panel> panels_;
};

}  // namespace navbox::plot
