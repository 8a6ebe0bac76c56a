// What navbox-rt tells its user: the health line each second (rates, queue
// depths, deadline misses, filter size, estimate error against the simulated
// truth) and the final report (per-thread execution times and wake-up
// latencies, allocations after start-up, filter, trigger and link counters)
// as text and JSON. Runs on the main thread, reading only what the threads
// publish (seqlocks, atomics).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rt_core/app/link_task.hpp"
#include "rt_core/app/rt_channels.hpp"
#include "rt_core/app/task_stats.hpp"

namespace navbox::app {

/// Error of the 1 kHz direct state against the simulated truth.
struct EstimateError {
  bool valid = false;
  double position_m = 0.0;
  double velocity_mps = 0.0;
  double yaw_rad = 0.0;
};

EstimateError estimate_error(const RtChannels& channels);

class HealthReporter {
 public:
  HealthReporter(std::vector<TaskStats*> tasks, RtChannels& channels, const LinkTask& link, std::int64_t t0_ns);

  /// One line, from the counters' change since the previous call.
  void print_line(std::FILE* out, std::int64_t now_ns);
  /// The health sample published on DDS (rt/navbox/health): per thread rate,
  /// deadline misses and execution time, queue depths and drops, filter
  /// rejections. Call right after print_line (it reuses its rates).
  void fill(link::Health& out, std::int64_t now_ns) const;
  /// Accumulate the error statistics (call at the health rate or faster).
  void sample_error();

  /// The final report as a table on `out`.
  void print_final(std::FILE* out) const;
  /// The final report's members: board, wall time, threads, filter, link, estimate error.
  [[nodiscard]] nlohmann::json report_json(const std::string& board_name, double wall_s) const;

 private:
  std::vector<TaskStats*> tasks_;
  RtChannels& channels_;
  const LinkTask& link_;
  std::int64_t t0_ns_;
  std::int64_t last_ns_ = 0;
  std::vector<std::uint64_t> last_steps_;
  std::vector<double> rates_hz_;
  std::uint64_t last_delta_poses_ = 0;
  double sum_p2_ = 0.0, sum_v2_ = 0.0, sum_yaw2_ = 0.0, max_p_ = 0.0;
  std::uint64_t error_samples_ = 0;
};

}  // namespace navbox::app
