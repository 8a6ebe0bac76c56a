// The imu thread (DESIGN.md "Threads", highest priority): wakes on the IMU's
// data-ready edge (or every period when the board has no data-ready line),
// reads one sample with the board's IMU driver (validated; the driver counts
// its rejections), runs one strapdown step of the output predictor,
// publishes the 1 kHz direct state through a seqlock and hands the sample to
// the filter thread, and the barometric altitude of the chip's pressure
// sensor (ADIS16407; the ADIS16470 has none) to the control thread. Never
// allocates or blocks on anything but its device.
#pragma once

#include <cstdint>

#include "drivers/imu_driver.hpp"
#include "hal/interfaces/clock.hpp"
#include "hal/interfaces/gpio_edge_input.hpp"
#include "rt_core/app/rt_channels.hpp"
#include "rt_core/app/task_stats.hpp"
#include "rt_core/estimation/barometric_height.hpp"
#include "rt_core/estimation/output_predictor.hpp"

namespace navbox::app {

struct ImuTaskOptions {
  std::int64_t period_ns = 1'000'000;
  std::int64_t data_ready_timeout_ns = 20'000'000;  ///< wait per edge before counting a silence
};

struct ImuTaskCounters {
  std::atomic<std::uint64_t> samples_ok{0};
  std::atomic<std::uint64_t> samples_rejected{0};
  std::atomic<std::uint64_t> data_ready_timeouts{0};
  std::atomic<std::uint64_t> gpio_errors{0};
};

class ImuTask {
 public:
  /// data_ready: nullptr polls every period on `clock`.
  ImuTask(drivers::ImuDriver& imu, hal::GpioEdgeInput* data_ready, hal::Clock& clock, RtChannels& channels,
          const ImuTaskOptions& options, const estimation::FilterSnapshot& initial);

  static void body(void* self) { static_cast<ImuTask*>(self)->run(); }

  [[nodiscard]] TaskStats& stats() { return stats_; }
  [[nodiscard]] const ImuTaskCounters& counters() const { return counters_; }

 private:
  void run();
  void step(std::int64_t t_ns);
  static void bump(std::atomic<std::uint64_t>& c) { c.store(c.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed); }

  drivers::ImuDriver& imu_;
  hal::GpioEdgeInput* data_ready_;
  hal::Clock& clock_;
  RtChannels& channels_;
  ImuTaskOptions options_;
  void publish_altitude(std::int64_t t_ns, double pressure_mbar);

  estimation::OutputPredictor<128> predictor_;
  double last_pressure_mbar_ = 0.0;
  double datum_mbar_ = 0.0;
  RawAltitude altitude_{};
  TaskStats stats_;
  ImuTaskCounters counters_;
};

}  // namespace navbox::app
