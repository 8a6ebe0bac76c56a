#include "rt_core/app/filter_task.hpp"

#include <cmath>

#include "rt_core/app/periodic_loop.hpp"

namespace navbox::app {

FilterTask::FilterTask(RtFilter& filter, hal::Clock& clock, RtChannels& channels, const FilterTaskOptions& options)
    : filter_(filter),
      clock_(clock),
      channels_(channels),
      options_(options),
      stats_("filter", options.period_ns, options.period_ns / 5) {}

estimation::FilterSnapshot FilterTask::snapshot_of(const RtFilter& f) {
  return {f.time_ns(), f.frame_id(), f.state(), f.gravity_nav()};
}

void FilterTask::run() {
  run_periodic(stats_, clock_, channels_, options_.period_ns, [this](const executive::Release& r) {
    step(r.wake_ns);
    return true;
  });
}

void FilterTask::step(std::int64_t now_ns) {
  // Clone requests first: a trigger must be known before the cycle whose
  // prediction interval holds its time.
  estimation::TriggerEvent trigger;
  while (channels_.triggers.try_pop(trigger)) (void)filter_.add_trigger(trigger);
  estimation::ImuSample sample;
  while (channels_.imu_samples.try_pop(sample)) (void)filter_.add_imu(sample);
  estimation::DeltaPose delta_pose;
  while (channels_.delta_poses.try_pop(delta_pose)) {
    channels_.watchdog.heartbeat(channels_.companion_source);
    (void)filter_.add_delta_pose(delta_pose);
  }
  estimation::PrfObservation prf;
  while (channels_.prf_observations.try_pop(prf)) (void)filter_.add_prf(prf);
  if (options_.baro_sigma_m > 0.0) take_altitude();
  filter_.cycle();
  ++cycles_;
  channels_.watchdog.heartbeat(channels_.filter_source);
  publish(now_ns);
}

void FilterTask::take_altitude() {
  RawAltitude a;
  if (!channels_.raw_altitude.try_read(a) || a.seq == altitude_seq_) return;
  altitude_seq_ = a.seq;
  if (datum_samples_ < options_.baro_datum_samples) {
    datum_sum_m_ += a.height_m - filter_.state().p_nav_body_m.z();
    ++datum_samples_;
    return;
  }
  estimation::BaroSample b;
  b.t_ns = a.t_ns;
  b.height_m = a.height_m - datum_sum_m_ / double(datum_samples_);
  b.sigma_m = options_.baro_sigma_m;
  (void)filter_.add_baro(b);  // refused and counted after a reference switch
}

void FilterTask::publish(std::int64_t now_ns) {
  const estimation::FilterSnapshot snapshot = snapshot_of(filter_);
  if (!channels_.snapshots.try_push(snapshot)) channels_.snapshots_drops.count();

  const auto& cov = filter_.covariance();
  link::StateEstimate s;
  s.t_ns = snapshot.t_ns;
  s.reference_id = snapshot.frame_id;
  s.p_nav_body_m = snapshot.x.p_nav_body_m;
  s.v_nav_body_mps = snapshot.x.v_nav_body_mps;
  s.q_nav_body = snapshot.x.q_nav_body;
  s.accel_bias_mps2 = snapshot.x.accel_bias_mps2;
  s.gyro_bias_radps = snapshot.x.gyro_bias_radps;
  for (int i = 0; i < 3; ++i) {
    s.position_variance_m2(i) = cov.variance(estimation::kPos + i);
    s.velocity_variance_m2ps2(i) = cov.variance(estimation::kVel + i);
    s.attitude_variance_rad2(i) = cov.variance(estimation::kAtt + i);
  }
  s.filter_size = std::uint32_t(cov.size());
  if (!channels_.state_out.try_push(s)) channels_.state_out_drops.count();

  FilterStatus status;
  status.t_ns = now_ns;
  status.cycles = cycles_;
  status.slot_count = filter_.slot_count();
  status.clone_count = filter_.clone_count();
  status.frame_id = filter_.frame_id();
  status.queued_measurements = filter_.queued_measurements();
  status.counters = filter_.counters();
  status.rejections = filter_.rejections();
  status.rejections_total = status.rejections.total();
  status.sigma_p_m = s.position_variance_m2.cwiseMax(0.0).cwiseSqrt();
  status.sigma_v_mps = s.velocity_variance_m2ps2.cwiseMax(0.0).cwiseSqrt();
  status.healthy = !filter_.prediction_failed() && snapshot.x.p_nav_body_m.allFinite() &&
                   s.position_variance_m2.allFinite() && s.velocity_variance_m2ps2.allFinite() &&
                   (s.position_variance_m2.array() >= 0.0).all();
  channels_.filter_status.write(status);
}

}  // namespace navbox::app
