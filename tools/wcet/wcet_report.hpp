// Results of navbox-wcet and their presentation: per-step statistics of the
// execution times (min / median / p99 / max, warm and cold), instruction
// counts, an execution-time estimate for the thesis' Cortex-A8 board, and the
// Markdown table and JSON document written from them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace navbox::wcet {

struct TimeSummary {
  int runs = 0;
  double min_us = 0.0, median_us = 0.0, p99_us = 0.0, max_us = 0.0;
};

/// Nearest-rank statistics of the samples (sorted in place).
TimeSummary summarize(std::vector<double>& samples_us);

/// Cortex-A8 (OMAP3730 @ 1 GHz) estimate from an x86-64 instruction count:
/// t = I_x86 * (ARMv7 instructions per x86-64 instruction) * (A8 cycles per
/// instruction) / f. The assumptions, with their sources, are in a8_assumptions().
struct A8Estimate {
  double low_us = 0.0, mid_us = 0.0, high_us = 0.0;
};
A8Estimate a8_estimate(std::uint64_t x86_instructions, bool float_scalar);
std::string a8_assumptions(bool float_scalar);

struct StepResult {
  std::string name, what;
  std::optional<TimeSummary> warm, cold;
  /// --cold-split: after the flush the step ran once on a copy of its state
  /// (code warm, its state cold); not part of the worst-case figures.
  std::optional<TimeSummary> cold_code_warm;
  std::optional<std::uint64_t> instructions;
  std::size_t allocations = 0;  ///< operator new calls inside the timed sections, all runs

  [[nodiscard]] double worst_max_us() const;
  [[nodiscard]] double worst_p99_us() const;
  [[nodiscard]] double worst_median_us() const;
  [[nodiscard]] double best_min_us() const;
};

struct Report {
  std::string scalar = "double";
  int imu_per_cycle = 10;
  int runs = 0;
  double period_us = 1000.0;
  double target_us = 250.0;
  bool timed = true;  ///< false in --callgrind mode (no meaningful times)
  std::string cpu_model;
  int pinned_cpu = -1;
  std::string scheduling;  ///< "SCHED_FIFO 80 (timed sections only)" or "SCHED_OTHER (...)"
  bool memory_locked = false;
  std::size_t llc_bytes = 0;
  std::string llc_source;
  std::size_t flush_bytes = 0;
  std::string instructions_source;  ///< perf, callgrind (file), or why none
  std::string instructions_hint;    ///< how to get them when missing
  std::string build_type;
  std::vector<StepResult> steps;

  /// Of the steps named worst_cycle*, the one with the largest maximum time
  /// (untimed: the most instructions); nullptr if there is none.
  [[nodiscard]] const StepResult* worst_cycle() const;
};

std::string markdown(const Report& r);
std::string json(const Report& r);

}  // namespace navbox::wcet
