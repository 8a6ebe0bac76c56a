// --with-filter: an LR-INS filter (estimation::LrIns<double>) running flat
// out in its own thread while the 1 kHz threads measure their wake-up
// latency. Its inputs are a tape recorded before the RT phase from the
// simulated thesis flight (sim/world: IMU at 1 kHz, camera triggers and
// keyframe delta poses with a long delay so the clone slots fill up, baro);
// the thread replays the tape (re-initializing the filter at the end of it)
// either flat out, without sleeping (rate 0: the filter's full capacity of a
// CPU), or in real time at its cycle rate on a PeriodicTimer (as navbox-rt's
// filter thread runs). An ExecutionProbe times every cycle().
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rt_core/estimation/lr_ins.hpp"
#include "rt_core/executive/execution_probe.hpp"

namespace navbox::latency {

class FilterLoad {
 public:
  /// Records the tape and builds the filter (allocates; before the RT phase).
  /// nullptr with `error` set if the recorded flight cannot start the filter.
  /// rate_hz: 0 flat out, else real time with one cycle() per period (≤ 1000 Hz).
  static std::unique_ptr<FilterLoad> create(const std::atomic<bool>& stop, double rate_hz, std::string& error);

  static void body(void* self);  ///< thread entry (arg: a FilterLoad*)

  [[nodiscard]] std::string summary_line() const;  ///< "# filter: ..." after the join
  [[nodiscard]] nlohmann::ordered_json summary_json() const;

  struct Tick {
    estimation::ImuSample imu;
    estimation::TriggerEvent trigger;
    bool has_trigger = false;
    bool has_baro = false;
    bool cycle = false;
    estimation::BaroSample baro;
    std::uint32_t first_delta = 0;  ///< index into deltas_
    std::uint32_t delta_count = 0;
  };

  explicit FilterLoad(const std::atomic<bool>& stop);

 private:
  void run() noexcept;

  const std::atomic<bool>& stop_;
  std::vector<Tick> ticks_;
  std::vector<estimation::DeltaPose> deltas_;
  estimation::LrInsOptions options_;
  estimation::DirectState<double> x0_;
  std::int64_t t0_ns_ = 0;
  estimation::InitialSigmas sigma_;
  std::unique_ptr<estimation::LrIns<double>> filter_;
  executive::ExecutionProbe cycle_probe_{64};
  std::uint64_t replays_ = 0;
  std::uint64_t cycles_ = 0;
  int max_slots_ = 0;
  std::uint64_t refused_inputs_ = 0;
  double run_s_ = 0;
  double rate_hz_ = 0;
  std::uint64_t overruns_ = 0;
};

}  // namespace navbox::latency
