#include "sim/scenarios/flight_scenario.hpp"

#include <chrono>
#include <memory>
#include <random>

#include "sim/world/baro_model.hpp"
#include "sim/world/camera_trigger.hpp"
#include "sim/world/imu_model.hpp"
#include "sim/world/keyframe_vo_sensor.hpp"
#include "sim/world/seed_streams.hpp"
#include "sim/world/thesis_flight.hpp"
#include "rt_core/estimation/imu_noise_densities.hpp"
#include "sim/world/imu_noise.hpp"
#include "sim/world/initial_estimate.hpp"
#include "sim/scenarios/sensor_batch.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::sim {

namespace {

void record(FlightSeries& s, double t, double factor, const TruthState& truth,
            const estimation::DirectState<double>& x, const PoseErrors& e) {
  s.t_s.push_back(t);
  s.noise_factor.push_back(factor);
  s.truth_poses.push_back({t, truth.p_nav_body_m, truth.q_nav_body});
  s.estimate_poses.push_back({t, x.p_nav_body_m, x.q_nav_body});
  const Eigen::Vector3d rpy_t = euler_rpy(truth.q_nav_body), rpy_e = euler_rpy(x.q_nav_body);
  for (int i = 0; i < 3; ++i) {
    const auto k = std::size_t(i);
    s.p_true[k].push_back(truth.p_nav_body_m(i));
    s.p_est[k].push_back(x.p_nav_body_m(i));
    s.v_true[k].push_back(truth.v_nav_body_mps(i));
    s.v_est[k].push_back(x.v_nav_body_mps(i));
    s.rpy_true[k].push_back(rpy_t(i));
    s.rpy_est[k].push_back(rpy_e(i));
    s.e_p[k].push_back(e.p_m(i));
    s.s3_p[k].push_back(3.0 * std::sqrt(e.cov_p(i, i)));
    s.e_v[k].push_back(e.v_mps(i));
    s.s3_v[k].push_back(3.0 * std::sqrt(e.cov_v(i, i)));
    s.e_att[k].push_back(e.att_rad(i));
    s.s3_att[k].push_back(3.0 * std::sqrt(e.cov_att(i, i)));
  }
}

}  // namespace

FlightResult run_flight(const FlightConfig& config) {
  const auto wall_start = std::chrono::steady_clock::now();
  ThesisFlightOptions flight_options;
  flight_options.duration_s = config.duration_s;
  ThesisFlight world(config.seed, config.imu_hz, flight_options);
  const ImuNoise imu_noise = ImuNoise::adis16407();
  ImuModel imu(imu_noise, config.imu_hz, derive_seed(config.seed, 101));
  CameraTriggerOptions trigger_options;
  trigger_options.rate_hz = config.f_hz;
  CameraTrigger trigger(trigger_options);
  KeyframeVoOptions vo_options = KeyframeVoOptions::paper3();
  vo_options.delay_ns = std::int64_t(config.delay_s * 1e9);
  vo_options.noise_factor_enabled = config.noise_bumps;
  KeyframeVoSensor vo(vo_options, derive_seed(config.seed, 102));
  BaroModel baro(BaroOptions{}, derive_seed(config.seed, 103));

  estimation::LrInsOptions options;
  options.imu = estimation::imu_noise_densities(imu_noise);
  options.camera = vo_options.extrinsics;
  options.odometry[0].line = trigger_options.line;
  options.odometry[0].max_delay_s = config.delay_s + 1.0 / config.f_hz + 0.05;
  options.gravity_enabled = config.gravity;
  options.first_estimate_jacobians = config.first_estimate_jacobians;
  auto filter = std::make_unique<estimation::LrIns<double>>(options);
  estimation::InitialSigmas sigma;
  sigma.pos_m = 1e-3;
  sigma.vel_mps = 0.01;
  sigma.att_rad = 0.01;
  sigma.accel_bias_mps2 = imu_noise.accel_bias_init_sigma_mps2;
  sigma.gyro_bias_radps = imu_noise.gyro_bias_init_sigma_radps;
  filter->initialize(initial_estimate(world.state(), sigma, derive_seed(config.seed, 104)),
                     world.state().t_ns, sigma);

  FlightResult result;
  const int cycle_every = std::max(1, int(std::lround(config.imu_hz / config.filter_hz)));
  long long tick = 0;
  SensorBatch batch;  // reused: filled each tick, fed inside the allocation scope
  while (!world.finished()) {
    const TruthState& truth = world.step();
    const estimation::ImuSample sample = imu.measure(truth);
    const auto t = trigger.update(world.previous(), truth);
    if (t) vo.on_trigger(*t, *trigger.truth_at(t->seq));
    batch.clear();
    while (auto d = vo.poll(truth.t_ns)) batch.add(*d);
    if (auto b = baro.update(truth)) batch.add(*b);
    const bool cycle_now = ++tick % cycle_every == 0;
    {
      const executive::AllocationScope scope;  // the filter never allocates after initialize()
      filter->add_imu(sample);
      if (t) filter->add_trigger(*t);
      batch.feed(*filter);
      if (cycle_now) filter->cycle();
      result.filter_allocations += scope.allocations();
    }
    if (!cycle_now) continue;
    result.max_slots = std::max(result.max_slots, filter->slot_count());
    const PoseErrors e = pose_errors(*filter, truth);
    result.stats.add(e);
    if (config.record) {
      record(result.series, double(truth.t_ns) * 1e-9, vo.noise_factor(truth.t_ns), truth,
             filter->state(), e);
    }
  }
  result.counters = filter->counters();
  result.rejections = filter->rejections();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace navbox::sim
