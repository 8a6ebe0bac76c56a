// The landmark flight loop, templated on the filter variant; instantiated in
// one translation unit per variant (landmark_variant_*.cpp) so they build in
// parallel.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "sim/world/camera_trigger.hpp"
#include "sim/world/imu_model.hpp"
#include "sim/world/keyframe_vo_sensor.hpp"
#include "sim/world/landmark_flight.hpp"
#include "sim/world/prf_sensor.hpp"
#include "sim/world/seed_streams.hpp"
#include "sim/scenarios/covariance_health.hpp"
#include "rt_core/estimation/imu_noise_densities.hpp"
#include "sim/world/imu_noise.hpp"
#include "sim/world/initial_estimate.hpp"
#include "sim/scenarios/sensor_batch.hpp"
#include "rt_core/executive/allocation_counter.hpp"

#include "sim/scenarios/landmark_scenario.hpp"

namespace navbox::sim {

namespace detail {

/// The truth's navigation frame: x_nav = R^T (x_world - origin). It follows
/// the filter's switches with the true pose of the reference.
struct TruthFrame {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();

  TruthState express(const TruthState& w) const {
    TruthState s = w;
    s.p_nav_body_m = r.transpose() * (w.p_nav_body_m - origin);
    s.v_nav_body_mps = r.transpose() * w.v_nav_body_mps;
    s.q_nav_body = (Eigen::Quaterniond(r.transpose()) * w.q_nav_body).normalized();
    return s;
  }
  /// A pose of this frame in the world frame.
  TumPose in_world(double t_s, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) const {
    return {t_s, r * p + origin, (Eigen::Quaterniond(r) * q).normalized()};
  }
  void switch_into(const Eigen::Vector3d& p_world, const Eigen::Quaterniond& q_world,
                   const estimation::SwitchEvent& e) {
    const estimation::SwitchRotation rotation = e.rotation;
    origin = p_world;
    const Eigen::Matrix3d c = q_world.toRotationMatrix();
    switch (rotation) {
      case estimation::SwitchRotation::kFull: {
        const Eigen::Matrix3d estimate = r * e.r_apply;
        r = math::rotation_about_z<double>(math::yaw_of<double>(c) - math::yaw_of<double>(estimate)) * estimate;
        break;
      }
      case estimation::SwitchRotation::kYawOnly:
        r = math::rotation_about_z<double>(math::yaw_of<double>(c));
        break;
      case estimation::SwitchRotation::kIdentity: r.setIdentity(); break;
    }
  }
};

template <typename Filter>
LandmarkResult run_landmark(const LandmarkConfig& config) {
  const auto wall_start = std::chrono::steady_clock::now();
  LandmarkFlight world(config.seed, config.imu_hz);
  const ImuNoise imu_noise = ImuNoise::paper4_table1();
  ImuModel imu(imu_noise, config.imu_hz, derive_seed(config.seed, 201));
  CameraTriggerOptions trigger_options;
  trigger_options.rate_hz = 5.0;
  CameraTrigger trigger(trigger_options);
  KeyframeVoOptions vo_options = KeyframeVoOptions::paper4_table1();
  vo_options.delay_ns = std::int64_t(config.delay_s * 1e9);
  KeyframeVoSensor vo(vo_options, derive_seed(config.seed, 202));
  PrfSensorOptions prf_options;
  prf_options.delay_ns = std::int64_t(config.delay_s * 1e9);
  prf_options.extrinsics = vo_options.extrinsics;
  PrfSensor prf(prf_options, world.landmarks(), derive_seed(config.seed, 203));

  estimation::LrInsOptions options;
  options.imu = estimation::imu_noise_densities(imu_noise);
  options.camera = vo_options.extrinsics;
  options.odometry[0].line = trigger_options.line;
  options.odometry[0].max_delay_s = config.delay_s + 0.25;
  options.prf_enabled = true;
  options.prf_line = trigger_options.line;
  options.prf_max_delay_s = config.delay_s + 0.25;
  options.gravity_enabled = config.gravity;
  options.first_estimate_jacobians = config.first_estimate_jacobians;
  auto filter = std::make_unique<Filter>(options);
  estimation::InitialSigmas sigma;
  sigma.pos_m = 1e-3;
  sigma.vel_mps = 0.01;
  sigma.att_rad = 1e-3;
  sigma.accel_bias_mps2 = 1e-3;
  sigma.gyro_bias_radps = 1e-5;
  filter->initialize(initial_estimate(world.state(), sigma, derive_seed(config.seed, 204)),
                     world.state().t_ns, sigma);

  LandmarkResult result;
  TruthFrame frame;
  const double total_s = config.hours * 3600.0;
  const std::int64_t zoom_start_ns = std::int64_t(config.zoom_start_h * 3600e9);
  const std::int64_t zoom_end_ns = zoom_start_ns + std::int64_t(config.zoom_length_s * 1e9);
  long long tick = 0;
  std::int64_t next_record_ns = 0, next_progress_s = config.progress_every_s;
  std::uint64_t augmented_seen = 0;
  bool switch_done_for_visit = false;
  double leg_peak_m = 0.0;  // position 3 sigma peak since the last switch
  CovarianceHealth health;
  SensorBatch batch;  // reused: filled each tick, fed inside the allocation scope
  while (world.time_s() < total_s) {
    const TruthState& truth_world = world.step();
    const estimation::ImuSample sample = imu.measure(truth_world);
    const auto t = trigger.update(world.previous(), truth_world);
    if (t) {
      const TruthState& at = *trigger.truth_at(t->seq);
      vo.on_trigger(*t, at);
      prf.on_trigger(*t, at);
    }
    batch.clear();
    while (auto d = vo.poll(truth_world.t_ns)) batch.add(*d);
    while (auto o = prf.poll(truth_world.t_ns)) batch.add(*o);
    const bool cycle_now = ++tick % config.imu_ticks_per_cycle == 0;
    // Switch into the target's PRF once per visit, when the vehicle reached it.
    if (!world.at_target()) switch_done_for_visit = false;
    const std::uint32_t target = world.current_target_landmark();
    std::optional<estimation::SwitchEvent> event;
    {
      const executive::AllocationScope scope;  // the filter never allocates after initialize()
      filter->add_imu(sample);
      if (t) filter->add_trigger(*t);
      batch.feed(*filter);
      if (cycle_now) {
        if (world.at_target() && !switch_done_for_visit && filter->prf_slot(target) &&
            !filter->request_switch_to_prf(target, config.rotation)) {
          switch_done_for_visit = true;
        }
        filter->cycle();
        event = filter->take_switch_event();
      }
      result.filter_allocations += scope.allocations();
    }
    if (!cycle_now) continue;
    const bool in_zoom = config.record && truth_world.t_ns >= zoom_start_ns && truth_world.t_ns < zoom_end_ns;
    if (event) {
      result.leg_peaks_m[world.time_s() < 0.5 * total_s ? 0 : 1].push_back(leg_peak_m);
      leg_peak_m = 0.0;
      const Landmark& l = world.landmarks()[event->landmark];
      frame.switch_into(l.p_nav_prf_m, l.q_nav_prf, *event);
      if (in_zoom) result.series.zoom_switch_t_s.push_back(double(truth_world.t_ns - zoom_start_ns) * 1e-9);
    }
    if (filter->counters().prfs_augmented != augmented_seen) {
      augmented_seen = filter->counters().prfs_augmented;
      if (in_zoom) result.series.zoom_augment_t_s.push_back(double(truth_world.t_ns - zoom_start_ns) * 1e-9);
    }
    result.max_slots = std::max(result.max_slots, filter->slot_count());
    if (!health.check(filter->covariance(), tick)) ++result.psd_violations;

    const TruthState truth = frame.express(truth_world);
    const PoseErrors err = pose_errors(*filter, truth);
    if (!err.p_m.allFinite() || err.p_m.norm() > 100.0) {
      result.diverged = true;
      break;
    }
    result.stats.add(err);
    const double t_s = double(truth.t_ns) * 1e-9;
    // The sample at the very end belongs to the last hour, not to one of its own.
    const auto hour = std::min(std::size_t(t_s / 3600.0), std::size_t(std::ceil(config.hours)) - 1);
    if (result.hourly.size() <= hour) result.hourly.resize(hour + 1);
    const double position_3sigma_m = 3.0 * std::sqrt(err.cov_p.diagonal().maxCoeff());
    leg_peak_m = std::max(leg_peak_m, position_3sigma_m);
    for (HalfMaxima* m : {&result.halves[t_s < 0.5 * total_s ? 0 : 1], &result.hourly[hour]}) {
      m->position_3sigma_m = std::max(m->position_3sigma_m, position_3sigma_m);
      m->yaw_3sigma_rad = std::max(m->yaw_3sigma_rad, 3.0 * std::sqrt(err.cov_att(2, 2)));
    }
    if (config.record && truth.t_ns >= next_record_ns) {
      next_record_ns += 1'000'000'000;
      LandmarkSeries& s = result.series;
      s.t_h.push_back(t_s / 3600.0);
      s.e_px.push_back(err.p_m.x());
      s.s3_px.push_back(3.0 * std::sqrt(err.cov_p(0, 0)));
      s.e_yaw.push_back(err.att_rad.z());
      s.s3_yaw.push_back(3.0 * std::sqrt(err.cov_att(2, 2)));
      s.nees_p.push_back(result.stats.position.nees_mean());
      s.nees_v.push_back(result.stats.velocity.nees_mean());
      s.nees_att.push_back(result.stats.attitude.nees_mean());
      s.truth_poses.push_back({t_s, truth_world.p_nav_body_m, truth_world.q_nav_body});
      const auto& x = filter->state();
      s.estimate_poses.push_back(frame.in_world(t_s, x.p_nav_body_m.template cast<double>(),
                                                x.q_nav_body.template cast<double>()));
    }
    if (in_zoom) {
      LandmarkSeries& s = result.series;
      s.zoom_t_s.push_back(double(truth.t_ns - zoom_start_ns) * 1e-9);
      s.zoom_e_px.push_back(err.p_m.x());
      s.zoom_s3_px.push_back(3.0 * std::sqrt(err.cov_p(0, 0)));
      s.zoom_e_yaw.push_back(err.att_rad.z());
      s.zoom_s3_yaw.push_back(3.0 * std::sqrt(err.cov_att(2, 2)));
    }
    if (config.progress_every_s > 0 && t_s >= double(next_progress_s)) {
      next_progress_s += config.progress_every_s;
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      std::fprintf(stderr, "[%s] %5.1f / %.1f h sim, %6.1f s wall, %llu switches, NEES p/v/att %.2f %.2f %.2f\n",
                   config.label, t_s / 3600.0, config.hours, wall,
                   static_cast<unsigned long long>(filter->counters().switches),
                   result.stats.position.nees_mean(), result.stats.velocity.nees_mean(),
                   result.stats.attitude.nees_mean());
    }
  }
  result.counters = filter->counters();
  result.rejections = filter->rejections();
  result.targets_reached = world.targets_reached();
  result.sim_hours = world.time_s() / 3600.0;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace detail

}  // namespace navbox::sim
