// Axis limits and "nice" tick values (1, 2, 5 x 10^k) with their labels.
#pragma once

#include <string>
#include <vector>

namespace navbox::plot {

struct AxisLimits {
  double lo = 0.0;
  double hi = 1.0;
};

// Limits that show [data_lo, data_hi] with `pad_fraction` of the span added on
// each side. An empty range (lo == hi) is widened around its value; no data
// (non-finite bounds) gives [0, 1].
AxisLimits autoscale_limits(double data_lo, double data_hi, double pad_fraction);

// Smallest step from {1, 2, 5} x 10^k that splits `span` into at most
// `max_intervals` intervals.
double nice_tick_step(double span, int max_intervals);

struct AxisTicks {
  double step = 1.0;
  std::vector<double> values;       // multiples of step inside the limits
  std::vector<std::string> labels;  // one per value
};

AxisTicks make_ticks(AxisLimits limits, int max_intervals);

// Label of one tick: fixed notation with just enough decimals for `step`,
// scientific notation for very large or very small magnitudes; never "-0".
std::string format_tick(double value, double step);

}  // namespace navbox::plot
