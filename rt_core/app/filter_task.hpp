// The filter thread (DESIGN.md "Threads"): at the board's filter rate it
// hands the LR-INS everything that arrived since its last cycle — clone
// requests from the trigger thread, IMU samples from the imu thread, delta
// poses and PRF observations validated by the link thread — runs one cycle
// (the generalized prediction with clones, marginalizations and switches
// inside, then a bounded number of updates) with the barometric height of the
// IMU's pressure sensor when the board fuses it, and publishes: the snapshot the
// imu thread rebases on, the state estimate for the companion, and its
// status for the health line. The filter rejects and counts bad input itself.
#pragma once

#include <cstdint>

#include "hal/interfaces/clock.hpp"
#include "rt_core/app/rt_channels.hpp"
#include "rt_core/app/task_stats.hpp"
#include "rt_core/estimation/lr_ins.hpp"

namespace navbox::app {

using RtFilter = estimation::LrIns<double>;

struct FilterTaskOptions {
  std::int64_t period_ns = 10'000'000;
  /// The barometer as a height, 1 sigma (board [filter] baro_sigma_m); 0: not fused.
  double baro_sigma_m = 0.0;
  /// Its datum: the mean of the first samples' height minus the filter's own
  /// (the filter's frame starts at its initial height). Its error,
  /// baro_sigma_m / sqrt(samples), belongs in the initial height sigma.
  int baro_datum_samples = 125;  // 5 s at the ADIS16407's 25 Hz: 0.027 m for 0.3 m
};

class FilterTask {
 public:
  FilterTask(RtFilter& filter, hal::Clock& clock, RtChannels& channels, const FilterTaskOptions& options);

  static void body(void* self) { static_cast<FilterTask*>(self)->run(); }
  [[nodiscard]] TaskStats& stats() { return stats_; }

  /// The filter's state as a snapshot (also used for the imu thread's start).
  [[nodiscard]] static estimation::FilterSnapshot snapshot_of(const RtFilter& f);

 private:
  void run();
  void step(std::int64_t now_ns);
  void take_altitude();
  void publish(std::int64_t now_ns);

  RtFilter& filter_;
  hal::Clock& clock_;
  RtChannels& channels_;
  FilterTaskOptions options_;
  TaskStats stats_;
  std::uint64_t cycles_ = 0;
  std::uint64_t altitude_seq_ = 0;
  int datum_samples_ = 0;
  double datum_sum_m_ = 0.0;
};

}  // namespace navbox::app
