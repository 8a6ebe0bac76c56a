#include "rt_core/app/imu_task.hpp"

#include "rt_core/executive/periodic_timer.hpp"

namespace navbox::app {

ImuTask::ImuTask(drivers::ImuDriver& imu, hal::GpioEdgeInput* data_ready, hal::Clock& clock,
                 RtChannels& channels, const ImuTaskOptions& options, const estimation::FilterSnapshot& initial)
    : imu_(imu),
      data_ready_(data_ready),
      clock_(clock),
      channels_(channels),
      options_(options),
      stats_("imu", options.period_ns, options.period_ns / 5) {
  predictor_.reset(initial);
}

void ImuTask::run() {
  executive::PeriodicTimer timer(clock_, options_.period_ns);
  timer.start();
  stats_.audit.begin();
  while (!channels_.stopping()) {
    std::int64_t release_ns = 0;
    if (data_ready_ != nullptr) {
      hal::EdgeEvent edge;
      const hal::Status s = data_ready_->wait_edge(options_.data_ready_timeout_ns, edge);
      if (s.code == hal::Errc::kTimeout) {
        bump(counters_.data_ready_timeouts);
        continue;
      }
      if (!s) {
        bump(counters_.gpio_errors);
        continue;
      }
      release_ns = edge.t_ns;  // the kernel's timestamp of the data-ready edge
    } else {
      executive::Release r;
      if (!timer.wait_next(r)) {
        bump(counters_.gpio_errors);
        continue;
      }
      if (r.skipped) stats_.deadline.on_skipped(r.skipped);
      release_ns = r.release_ns;
    }
    const std::int64_t wake_ns = clock_.now_ns();
    stats_.deadline.on_wakeup(release_ns, wake_ns);
    stats_.probe.begin(wake_ns);
    step(release_ns);
    const std::int64_t end_ns = clock_.now_ns();
    stats_.probe.end(end_ns);
    stats_.deadline.on_step_end(release_ns, end_ns);
    stats_.count_step();
    stats_.audit.update();
  }
  stats_.finish();
}

void ImuTask::step(std::int64_t t_ns) {
  estimation::ImuSample sample;
  double pressure_mbar = 0.0;
  if (!imu_.read_imu(t_ns, sample, pressure_mbar)) {
    bump(counters_.samples_rejected);
    return;
  }
  bump(counters_.samples_ok);
  channels_.watchdog.heartbeat(channels_.imu_source);
  // The newest filter snapshot, if one came: rebase and replay.
  estimation::FilterSnapshot snapshot;
  bool have_snapshot = false;
  while (channels_.snapshots.try_pop(snapshot)) have_snapshot = true;
  if (have_snapshot) predictor_.rebase(snapshot);
  if (predictor_.add_sample(sample)) {
    FastState fast;
    fast.t_ns = predictor_.time_ns();
    fast.frame_id = predictor_.frame_id();
    fast.x = predictor_.state();
    fast.a_nav_mps2 = estimation::measured_acceleration_nav(fast.x, sample.f_body_mps2, predictor_.gravity_nav());
    channels_.fast_state.write(fast);
  }
  publish_altitude(t_ns, pressure_mbar);
  if (!channels_.imu_samples.try_push(sample)) channels_.imu_samples_drops.count();
}

void ImuTask::publish_altitude(std::int64_t t_ns, double pressure_mbar) {
  // A new pressure sample shows as a new value (the sensor updates slower
  // than the IMU); the first one is the datum.
  if (!(pressure_mbar > 0.0) || pressure_mbar == last_pressure_mbar_) return;
  last_pressure_mbar_ = pressure_mbar;
  if (datum_mbar_ <= 0.0) datum_mbar_ = pressure_mbar;
  altitude_.t_ns = t_ns;
  ++altitude_.seq;
  altitude_.height_m = estimation::barometric_height_m(pressure_mbar, datum_mbar_);
  channels_.raw_altitude.write(altitude_);
}

}  // namespace navbox::app
