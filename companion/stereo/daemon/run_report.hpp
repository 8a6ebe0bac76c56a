// The report of a navbox-stereo run: frames in and out, the pairs lost by
// reason, per-stage medians, trigger-to-disparity latency, rate, CPU load
// (getrusage) and the density of valid disparities per frame; as JSON
// (--json) and as a summary on stdout.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "companion/stereo/daemon/stereo_loop.hpp"

namespace navbox::stereo {

/// The process' CPU time so far (getrusage RUSAGE_SELF).
struct CpuTime {
  double user_s = 0.0;
  double system_s = 0.0;
};
[[nodiscard]] CpuTime process_cpu_time();

struct RunFacts {
  std::string source;       ///< "euroc"
  std::string source_path;  ///< the dataset folder
  std::string calibration;  ///< where the calibration came from
  std::string backend;      ///< "cpu", "offload"
  std::string simd;         ///< the matcher's kernels
  int width_px = 0, height_px = 0;
  int disparities = 0;
  int threads = 0;
  int depth_every = 0;
  double fx_px = 0.0, baseline_m = 0.0;
  double wall_s = 0.0;
  CpuTime cpu{};                     ///< over the run (after start-up)
  std::uint64_t depth_samples = 0;   ///< depth images written
  std::uint64_t write_failures = 0;  ///< DDS writes that failed
};

[[nodiscard]] nlohmann::json make_run_report(const RunFacts& facts,
                                             const StereoLoopCounters& counters,
                                             const StereoLoopSeries& series);

/// A few lines for a person, from the report.
void print_run_summary(const nlohmann::json& report);

}  // namespace navbox::stereo
