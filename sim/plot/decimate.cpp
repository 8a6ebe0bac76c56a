#include "decimate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace navbox::plot {

namespace {

// Columns of far off-canvas points are clamped here; the clipper removes them.
constexpr double kColumnLimit = 1e7;

std::int64_t column_of(double x) {
  return static_cast<std::int64_t>(std::lround(std::clamp(x, -kColumnLimit, kColumnLimit)));
}

struct ColumnRun {
  std::int64_t column = 0;
  std::size_t count = 0;
  PixelPoint first;
  PixelPoint last;
  PixelPoint lowest;
  PixelPoint highest;
  std::size_t lowest_index = 0;
  std::size_t highest_index = 0;

  void start(std::int64_t column_px, const PixelPoint& point) {
    *this = {column_px, 1, point, point, point, point, 0, 0};
  }

  void add(const PixelPoint& point) {
    if (point.y < lowest.y) {
      lowest = point;
      lowest_index = count;
    }
    if (point.y > highest.y) {
      highest = point;
      highest_index = count;
    }
    last = point;
    ++count;
  }

  // first, the two extremes in the order they occurred, last; indices never
  // decrease along this list, so equal neighbours are the same point.
  void emit(std::vector<PixelPoint>& out) const {
    if (count == 0) return;
    const bool lowest_first = lowest_index <= highest_index;
    const std::array<std::pair<std::size_t, PixelPoint>, 4> candidates = {{
        {0, first},
        lowest_first ? std::pair{lowest_index, lowest} : std::pair{highest_index, highest},
        lowest_first ? std::pair{highest_index, highest} : std::pair{lowest_index, lowest},
        {count - 1, last},
    }};
    std::size_t previous = std::numeric_limits<std::size_t>::max();
    for (const auto& [index, point] : candidates) {
      if (index != previous) out.push_back(point);
      previous = index;
    }
  }
};

}  // namespace

std::vector<PixelPoint> decimate_min_max(std::span<const PixelPoint> points) {
  std::vector<PixelPoint> out;
  out.reserve(std::min<std::size_t>(points.size(), 4096));
  const PixelPoint line_break{0.0, std::numeric_limits<double>::quiet_NaN()};
  ColumnRun run;
  for (const PixelPoint& point : points) {
    if (!std::isfinite(point.x) || !std::isfinite(point.y)) {
      run.emit(out);
      run.count = 0;
      if (!out.empty() && !std::isnan(out.back().y)) out.push_back(line_break);
      continue;
    }
    const std::int64_t column = column_of(point.x);
    if (run.count == 0) {
      run.start(column, point);
    } else if (column != run.column) {
      run.emit(out);
      run.start(column, point);
    } else {
      run.add(point);
    }
  }
  run.emit(out);
  return out;
}

}  // namespace navbox::plot
