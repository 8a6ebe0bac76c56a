// The measuring loop of navbox-latency (see cyclic_measurement.hpp).
#include "cyclic_measurement.hpp"

#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>

#include "hal/linux/linux_clock.hpp"
#include "rt_core/executive/periodic_timer.hpp"

namespace navbox::latency {

CyclicMeasurement::CyclicMeasurement(const CyclicConfig& config, const std::atomic<bool>& stop)
    : config_(config),
      stop_(stop),
      monitor_({.period_ns = config.interval_ns,
                .late_threshold_ns = std::max<std::int64_t>(config.interval_ns / 10, 1),
                .publish_every = 100}),
      histogram_(static_cast<std::size_t>(std::max(config.histogram_us, 0)), 0),
      overflow_cycles_(static_cast<std::size_t>(std::max(config.histogram_us, 0)), 0) {}

void CyclicMeasurement::body(void* self) { static_cast<CyclicMeasurement*>(self)->run(); }

CyclicSummary CyclicMeasurement::summary() const {
  CyclicSummary s;
  published_.read(s);
  return s;
}

void CyclicMeasurement::run() noexcept {
  tid_.store(static_cast<int>(::syscall(SYS_gettid)), std::memory_order_release);
  hal::linux_port::LinuxClock clock;
  executive::PeriodicTimer timer(clock, config_.interval_ns);
  CyclicSummary s;
  timer.start();
  executive::Release r;
  while (!stop_.load(std::memory_order_relaxed) && (config_.loops == 0 || s.cycles < config_.loops)) {
    const hal::Status st = timer.wait_next(r);
    if (!st.ok()) {
      failure_ = st.what;
      break;
    }
    const std::int64_t latency_ns = monitor_.on_wakeup(r.release_ns, r.wake_ns);
    monitor_.on_skipped(r.skipped);
    const std::int64_t latency_us = latency_ns / 1000;  // truncated, as cyclictest's calcdiff
    s.act_us = latency_us;
    s.min_us = std::min(s.min_us, latency_us);
    s.max_us = std::max(s.max_us, latency_us);
    s.sum_us += latency_us;
    if (!histogram_.empty()) {
      if (latency_us >= 0 && latency_us < static_cast<std::int64_t>(histogram_.size())) {
        ++histogram_[static_cast<std::size_t>(latency_us)];
      } else {
        ++overflows_;
        if (overflow_cycles_used_ < overflow_cycles_.size()) overflow_cycles_[overflow_cycles_used_++] = s.cycles;
      }
    }
    ++s.cycles;
    published_.write(s);
    monitor_.on_step_end(r.release_ns, clock.now_ns());
  }
  published_.write(s);
  monitor_.publish();
  finished_.store(true, std::memory_order_release);
}

}  // namespace navbox::latency
