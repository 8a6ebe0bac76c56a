// Min/max-per-pixel-column reduction of a polyline that is already in pixel
// coordinates, so drawing 300k-point series costs a few points per column.
#pragma once

#include <span>
#include <vector>

namespace navbox::plot {

struct PixelPoint {
  double x = 0.0;
  double y = 0.0;
};

// Replaces each run of consecutive points that fall into the same pixel
// column (x rounded to the nearest integer) by at most four points: the
// run's first point, its extreme y values in the order they occur, and its
// last point. What a 1-pixel-wide column shows is unchanged. A point with a
// non-finite coordinate breaks the line; the output marks each break with one
// point whose y is NaN.
std::vector<PixelPoint> decimate_min_max(std::span<const PixelPoint> points);

}  // namespace navbox::plot
