#include "axis_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace navbox::plot {

AxisLimits autoscale_limits(double data_lo, double data_hi, double pad_fraction) {
  if (!std::isfinite(data_lo) || !std::isfinite(data_hi) || data_lo > data_hi) return {0.0, 1.0};
  if (data_lo == data_hi) {
    const double half = data_lo == 0.0 ? 1.0 : std::abs(data_lo) * 0.1;
    return {data_lo - half, data_hi + half};
  }
  const double pad = (data_hi - data_lo) * pad_fraction;
  return {data_lo - pad, data_hi + pad};
}

double nice_tick_step(double span, int max_intervals) {
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(max_intervals, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double mantissa : {1.0, 2.0, 5.0, 10.0}) {
    const double step = mantissa * magnitude;
    if (step >= raw * (1.0 - 1e-9)) return step;
  }
  return 10.0 * magnitude;
}

AxisTicks make_ticks(AxisLimits limits, int max_intervals) {
  AxisTicks ticks;
  ticks.step = nice_tick_step(limits.hi - limits.lo, max_intervals);
  const double tolerance = ticks.step * 1e-9;
  const double first = std::ceil((limits.lo - tolerance) / ticks.step);
  const double last = std::floor((limits.hi + tolerance) / ticks.step);
  for (double k = first; k <= last && ticks.values.size() < 1000; k += 1.0) {
    double value = k * ticks.step;
    if (std::abs(value) < tolerance) value = 0.0;
    ticks.values.push_back(value);
    ticks.labels.push_back(format_tick(value, ticks.step));
  }
  return ticks;
}

std::string format_tick(double value, double step) {
  if (std::abs(value) < std::abs(step) * 1e-9) value = 0.0;
  char buffer[48];
  const double magnitude = std::max(std::abs(value), std::abs(step));
  const bool scientific = magnitude >= 1e6 || (value != 0.0 && std::abs(value) < 1e-4) ||
                          (value == 0.0 && std::abs(step) < 1e-4);
  if (scientific) {
    if (value == 0.0) return "0";
    // Enough significant digits that neighbouring ticks differ.
    const int digits = static_cast<int>(std::floor(std::log10(std::abs(value)))) -
                       static_cast<int>(std::floor(std::log10(std::abs(step))));
    std::snprintf(buffer, sizeof buffer, "%.*e", std::clamp(digits, 0, 8), value);
  } else {
    const int decimals =
        std::clamp(static_cast<int>(-std::floor(std::log10(std::abs(step)) + 1e-9)), 0, 10);
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  }
  return buffer;
}

}  // namespace navbox::plot
