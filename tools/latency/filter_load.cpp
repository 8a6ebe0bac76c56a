// The LR-INS load thread of --with-filter (see filter_load.hpp).
#include "filter_load.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cinttypes>
#include <cstdio>

#include "sim/world/baro_model.hpp"
#include "sim/world/camera_trigger.hpp"
#include "rt_core/estimation/imu_noise_densities.hpp"
#include "sim/world/imu_noise.hpp"
#include "sim/world/imu_model.hpp"
#include "sim/world/initial_estimate.hpp"
#include "sim/world/keyframe_vo_sensor.hpp"
#include "sim/world/seed_streams.hpp"
#include "sim/world/thesis_flight.hpp"
#include "hal/linux/linux_clock.hpp"
#include "rt_core/executive/periodic_timer.hpp"

namespace navbox::latency {
namespace {

constexpr double kImuHz = 1000.0;
constexpr int kImuPerCycle = 10;          // 100 Hz filter cycle
constexpr double kTapeS = 20.0;           // take-off, flip and the start of the square
constexpr double kTriggerHz = 40.0;       // with the delay below: ~12 clones in flight + keyframes
constexpr double kVoDelayS = 0.30;
constexpr std::uint64_t kSeed = 2015;

}  // namespace

FilterLoad::FilterLoad(const std::atomic<bool>& stop) : stop_(stop) {}

std::unique_ptr<FilterLoad> FilterLoad::create(const std::atomic<bool>& stop, double rate_hz, std::string& error) {
  using namespace navbox::sim;
  if (rate_hz < 0 || rate_hz > kImuHz) {
    error = "--filter-rate must be 0 (flat out) or in (0, 1000] Hz";
    return nullptr;
  }
  auto load = std::make_unique<FilterLoad>(stop);
  load->rate_hz_ = rate_hz;
  const int imu_per_cycle = rate_hz > 0 ? std::max(1, static_cast<int>(std::lround(kImuHz / rate_hz))) : kImuPerCycle;
  ThesisFlightOptions flight_options;
  flight_options.duration_s = kTapeS;
  ThesisFlight world(kSeed, kImuHz, flight_options);
  const ImuNoise imu_noise = ImuNoise::adis16407();
  ImuModel imu(imu_noise, kImuHz, derive_seed(kSeed, 101));
  CameraTriggerOptions trigger_options;
  trigger_options.rate_hz = kTriggerHz;
  CameraTrigger trigger(trigger_options);
  KeyframeVoOptions vo_options = KeyframeVoOptions::paper3();
  vo_options.delay_ns = static_cast<std::int64_t>(kVoDelayS * 1e9);
  KeyframeVoSensor vo(vo_options, derive_seed(kSeed, 102));
  BaroModel baro(BaroOptions{}, derive_seed(kSeed, 103));

  load->options_.imu = estimation::imu_noise_densities(imu_noise);
  load->options_.camera = vo_options.extrinsics;
  load->options_.odometry[0].line = trigger_options.line;
  load->options_.odometry[0].max_delay_s = kVoDelayS + 1.0 / kTriggerHz + 0.05;
  load->options_.gravity_enabled = true;
  load->sigma_.pos_m = 1e-3;
  load->sigma_.accel_bias_mps2 = imu_noise.accel_bias_init_sigma_mps2;
  load->sigma_.gyro_bias_radps = imu_noise.gyro_bias_init_sigma_radps;
  load->x0_ = initial_estimate(world.state(), load->sigma_, derive_seed(kSeed, 104));
  load->t0_ns_ = world.state().t_ns;

  std::uint64_t tick = 0;
  while (!world.finished()) {
    const TruthState& truth = world.step();
    Tick t;
    t.imu = imu.measure(truth);
    if (const auto tr = trigger.update(world.previous(), truth)) {
      t.trigger = *tr;
      t.has_trigger = true;
      vo.on_trigger(*tr, *trigger.truth_at(tr->seq));
    }
    t.first_delta = static_cast<std::uint32_t>(load->deltas_.size());
    while (auto d = vo.poll(truth.t_ns)) load->deltas_.push_back(*d);
    t.delta_count = static_cast<std::uint32_t>(load->deltas_.size()) - t.first_delta;
    if (const auto b = baro.update(truth)) {
      t.baro = *b;
      t.has_baro = true;
    }
    t.cycle = ++tick % static_cast<std::uint64_t>(imu_per_cycle) == 0;
    load->ticks_.push_back(t);
  }
  load->filter_ = std::make_unique<estimation::LrIns<double>>(load->options_);
  if (!load->filter_->initialize(load->x0_, load->t0_ns_, load->sigma_)) {
    error = "the LR-INS refused the recorded initial state";
    return nullptr;
  }
  if (load->deltas_.empty()) {
    error = "the recorded flight produced no delta poses";
    return nullptr;
  }
  return load;
}

void FilterLoad::body(void* self) { static_cast<FilterLoad*>(self)->run(); }

void FilterLoad::run() noexcept {
  const auto t0 = std::chrono::steady_clock::now();
  estimation::LrIns<double>& f = *filter_;
  hal::linux_port::LinuxClock clock;
  const auto period_ns = rate_hz_ > 0 ? static_cast<std::int64_t>(1e9 / rate_hz_) : 1;
  executive::PeriodicTimer timer(clock, period_ns);
  executive::Release release;
  if (rate_hz_ > 0) timer.start();
  bool first = true;
  while (!stop_.load(std::memory_order_relaxed)) {
    if (!first && !f.initialize(x0_, t0_ns_, sigma_)) break;
    first = false;
    for (const Tick& t : ticks_) {
      if (stop_.load(std::memory_order_relaxed)) break;
      refused_inputs_ += f.add_imu(t.imu).has_value() ? 1 : 0;
      if (t.has_trigger) refused_inputs_ += f.add_trigger(t.trigger).has_value() ? 1 : 0;
      for (std::uint32_t i = 0; i < t.delta_count; ++i) {
        refused_inputs_ += f.add_delta_pose(deltas_[t.first_delta + i]).has_value() ? 1 : 0;
      }
      if (t.has_baro) refused_inputs_ += f.add_baro(t.baro).has_value() ? 1 : 0;
      if (t.cycle) {
        if (rate_hz_ > 0) {
          if (!timer.wait_next(release).ok()) return;
          overruns_ += release.skipped;
        }
        cycle_probe_.begin();
        f.cycle();
        cycle_probe_.end();
        ++cycles_;
        if (f.slot_count() > max_slots_) max_slots_ = f.slot_count();
      }
    }
    ++replays_;
  }
  cycle_probe_.publish();
  run_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string FilterLoad::summary_line() const {
  const auto& e = cycle_probe_.local().execution;
  char line[320];
  std::snprintf(line, sizeof line,
                "# filter: LrIns<double> %s, %" PRIu64 " cycles in %.1f s (%.0f/s), skipped periods %" PRIu64 ", %" PRIu64
                " tape replays, slots max %d of %d, cycle time p50 %.1f us p99 %.1f us max %.1f us, refused inputs %" PRIu64,
                rate_hz_ > 0 ? "real time" : "flat out", cycles_, run_s_,
                run_s_ > 0 ? static_cast<double>(cycles_) / run_s_ : 0.0, overruns_, replays_,
                max_slots_, estimation::kMaxSlots, static_cast<double>(e.p50_ns()) * 1e-3,
                static_cast<double>(e.p99_ns()) * 1e-3, static_cast<double>(e.max_ns) * 1e-3, refused_inputs_);
  return line;
}

nlohmann::ordered_json FilterLoad::summary_json() const {
  const auto& e = cycle_probe_.local().execution;
  const auto rounded = [](double v, double scale) { return std::round(v * scale) / scale; };
  return {{"rate_hz", rounded(rate_hz_, 10.0)},
          {"skipped_periods", overruns_},
          {"cycles", cycles_},
          {"run_s", rounded(run_s_, 1000.0)},
          {"replays", replays_},
          {"max_slots", max_slots_},
          {"slot_capacity", estimation::kMaxSlots},
          {"cycle_min_ns", e.count ? e.min_ns : 0},
          {"cycle_mean_ns", std::round(e.mean_ns())},
          {"cycle_p50_ns", e.p50_ns()},
          {"cycle_p99_ns", e.p99_ns()},
          {"cycle_max_ns", e.max_ns},
          {"refused_inputs", refused_inputs_}};
}

}  // namespace navbox::latency
