// A CLI11 check that a number lies in an interval whose ends may be open or
// closed, e.g. number_in(0, 100, Ends::kOpen) for "in (0, 100)".
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace navbox::sim {

enum class Ends { kClosed, kOpen, kOpenBelow, kOpenAbove };

inline CLI::Validator number_in(double lo, double hi, Ends ends, const std::string& why = "") {
  const bool lo_open = ends == Ends::kOpen || ends == Ends::kOpenBelow;
  const bool hi_open = ends == Ends::kOpen || ends == Ends::kOpenAbove;
  const std::string range = std::string(lo_open ? "(" : "[") + CLI::detail::to_string(lo) + ", " +
                            CLI::detail::to_string(hi) + (hi_open ? ")" : "]");
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v)) return "'" + text + "' is not a number";
        const bool above_lo = lo_open ? v > lo : v >= lo;
        const bool below_hi = hi_open ? v < hi : v <= hi;
        if (above_lo && below_hi) return std::string();
        return "value " + text + " not in " + range + (why.empty() ? "" : " " + why);
      },
      "in " + range);
}

}  // namespace navbox::sim
