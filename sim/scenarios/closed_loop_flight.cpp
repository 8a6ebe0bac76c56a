#include "sim/scenarios/closed_loop_flight.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "drivers/autopilot_can/autopilot_link.hpp"
#include "hal/mock/can/mock_can_bus.hpp"
#include "sim/devices/autopilot/simulated_autopilot.hpp"
#include "sim/mission/script_runner.hpp"
#include "sim/vehicle/simulated_quadrotor.hpp"
#include "sim/world/baro_model.hpp"
#include "sim/world/camera_trigger.hpp"
#include "rt_core/estimation/imu_noise_densities.hpp"
#include "sim/world/imu_noise.hpp"
#include "sim/world/imu_model.hpp"
#include "sim/world/initial_estimate.hpp"
#include "sim/world/keyframe_vo_sensor.hpp"
#include "sim/world/seed_streams.hpp"
#include "rt_core/control/autopilot_setpoint.hpp"
#include "rt_core/control/flight_control.hpp"
#include "rt_core/estimation/lr_ins.hpp"
#include "sim/scenarios/fly_metrics.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::sim {

namespace {

using control::FlightState;
using estimation::kPos;
using estimation::kVel;

constexpr int kControlEvery = 10;  // 1 kHz truth and IMU, 100 Hz filter and control
constexpr double kVoLivelinessLease_s = 0.2;  // messages/QOS.md

/// Where the filter's current navigation frame lies in the world frame of
/// the truth (it moves at each reference switch): x_world = r x + p.
struct FrameInWorld {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  [[nodiscard]] Eigen::Vector3d position(const Eigen::Vector3d& x) const { return r * x + p; }
  /// After a switch x_old = r_apply x_new + p_ref.
  void compose(const Eigen::Matrix3d& r_apply, const Eigen::Vector3d& p_ref) {
    p = r * p_ref + p;
    r = r * r_apply;
  }
};

/// Everything of the simulated world and the RT core's estimator, wired as
/// navbox-rt wires them.
struct Rig {
  explicit Rig(const FlyConfig& config, const Mission& mission)
      : vehicle(vehicle_options(mission), derive_seed(config.seed, 200)),
        imu(ImuNoise::adis16407(), 1e9 / double(vehicle.dt_ns()), derive_seed(config.seed, 101)),
        trigger(CameraTriggerOptions{.rate_hz = config.camera_hz}),
        vo(vo_options(config), derive_seed(config.seed, 102)),
        baro(BaroOptions{}, derive_seed(config.seed, 103)),
        bus(2),
        link(bus.endpoint(0)),
        autopilot(bus.endpoint(1)),
        filter(std::make_unique<estimation::LrIns<double>>(filter_options(config))) {}

  static SimulatedQuadrotorOptions vehicle_options(const Mission& m) {
    SimulatedQuadrotorOptions o;
    o.wind = m.wind;
    return o;
  }
  static KeyframeVoOptions vo_options(const FlyConfig& c) {
    KeyframeVoOptions o = KeyframeVoOptions::paper3();
    o.delay_ns = std::int64_t(c.vo_delay_s * 1e9);
    o.noise_factor_enabled = false;  // the base noise of Paper 3 §5.1, constant
    return o;
  }
  static estimation::LrInsOptions filter_options(const FlyConfig& c) {
    estimation::LrInsOptions o;
    o.imu = estimation::imu_noise_densities(ImuNoise::adis16407());
    o.camera = default_camera_extrinsics();
    o.odometry[0].line = 0;
    o.odometry[0].max_delay_s = c.vo_delay_s + 1.0 / c.camera_hz + 0.05;
    return o;
  }

  SimulatedQuadrotor vehicle;
  ImuModel imu;
  CameraTrigger trigger;
  KeyframeVoSensor vo;
  BaroModel baro;
  mock::MockCanBus bus;
  drivers::AutopilotLink link;
  mock::SimulatedAutopilot autopilot;
  std::unique_ptr<estimation::LrIns<double>> filter;
};

/// FlightControl as the mission script's pilot, counting the heap
/// allocations of its command calls (in navbox-rt the control thread runs them).
struct CountingPilot {
  control::FlightControl& fc;
  std::uint64_t& allocations;

  control::Refusal command(control::FlightCommand c, double t_s) {
    const executive::AllocationScope scope;
    const control::Refusal r = fc.command(c, t_s);
    allocations += scope.allocations();
    return r;
  }
  control::PathCommandResult fly_path(std::span<const control::Waypoint> path, double t_s) {
    const executive::AllocationScope scope;
    const control::PathCommandResult r = fc.fly_path(path, t_s);
    allocations += scope.allocations();
    return r;
  }
  [[nodiscard]] control::FlightState state() const { return fc.state(); }
  [[nodiscard]] bool path_complete() const { return fc.path_complete(); }
};

control::EstimateSample estimate_of(const estimation::LrIns<double>& f, const estimation::ImuSample& imu) {
  const auto& x = f.state();
  control::EstimateSample e;
  e.t_s = double(f.time_ns()) * 1e-9;
  e.p_nav_m = x.p_nav_body_m;
  e.v_nav_mps = x.v_nav_body_mps;
  e.q_nav_body = x.q_nav_body;
  e.a_nav_mps2 = estimation::measured_acceleration_nav(x, imu.f_body_mps2, f.gravity_nav());
  return e;
}

}  // namespace

FlyResult run_fly(const FlyConfig& config) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Mission mission = make_mission(config.mission, control::VehicleParameters{}.mass_kg);
  FlyResult result;
  result.mission = mission.name;
  Rig rig(config, mission);
  if (!rig.link.start().ok() || !rig.autopilot.start().ok()) {
    throw std::runtime_error("the simulated CAN segment refused the autopilot protocol's filters");
  }

  control::FlightControlOptions options;
  options.gains.observer_enabled = config.observer;
  control::FlightControl fc(options);
  ScriptRunner script(mission);

  estimation::InitialSigmas sigma;
  sigma.pos_m = 1e-3;
  sigma.vel_mps = 0.01;
  sigma.att_rad = 0.01;
  sigma.accel_bias_mps2 = rig.imu.noise().accel_bias_init_sigma_mps2;
  sigma.gyro_bias_radps = rig.imu.noise().gyro_bias_init_sigma_radps;

  bool fusion_running = false, fusion_dead = false, odometry_dead = false;
  double last_cycle_t_s = 0.0;
  std::size_t next_event = 0;
  double failure_t_s = -1.0;
  FrameInWorld frame;
  estimation::ImuSample last_imu{};
  bool have_altitude = false;
  double raw_altitude_m = 0.0;
  FlyMetrics metrics(result, config.record);
  const VehicleEnvelope envelope;

  for (long long tick = 1;; ++tick) {
    const std::int64_t now_ns = rig.vehicle.state().t_ns + rig.vehicle.dt_ns();
    const double t_s = double(now_ns) * 1e-9;
    // The world: events, the autopilot (protocol + attitude loop), the vehicle.
    while (next_event < mission.events.size() && config.events && mission.events[next_event].t_s <= t_s) {
      const MissionEvent& ev = mission.events[next_event++];
      switch (ev.kind) {
        case MissionEvent::Kind::kDisturbanceStep:
          rig.vehicle.set_external_force_nav(ev.force_nav_n);
          metrics.on_disturbance(frame.position(fc.reference().p_nav_m));
          break;
        case MissionEvent::Kind::kOdometryFailure:
          odometry_dead = true;
          failure_t_s = t_s;
          break;
        case MissionEvent::Kind::kFusionFailure:
          fusion_dead = true;
          failure_t_s = t_s;
          break;
        case MissionEvent::Kind::kReferenceSwitch:
          (void)rig.filter->request_switch_to_current_pose(estimation::SwitchRotation::kYawOnly);
          break;
      }
    }
    rig.autopilot.step(now_ns);
    const TruthState& truth = rig.vehicle.step(control::to_command(rig.autopilot.applied_command()));
    const double clearance_m = mission.obstacles.clearance_m(truth.p_nav_body_m, envelope);
    result.min_clearance_m = std::min(result.min_clearance_m, clearance_m);

    // Sensors into the fusion (Table 1: the fusion runs from powered off on).
    last_imu = rig.imu.measure(truth);
    const auto trig = rig.trigger.update(rig.vehicle.previous(), truth);
    if (trig) rig.vo.on_trigger(*trig, *rig.trigger.truth_at(trig->seq));
    const auto baro = rig.baro.update(truth);
    if (baro) {
      have_altitude = true;
      raw_altitude_m = baro->height_m;
    }
    const bool feed = fusion_running && !fusion_dead;
    if (feed) {
      (void)rig.filter->add_imu(last_imu);
      if (trig) (void)rig.filter->add_trigger(*trig);
      if (baro) (void)rig.filter->add_baro(*baro);
    }
    while (auto d = rig.vo.poll(truth.t_ns)) {
      if (!feed || odometry_dead) continue;
      (void)rig.filter->add_delta_pose(*d);
    }
    if (tick % kControlEvery != 0) continue;

    // The filter cycle (100 Hz), then the control period.
    if (feed) {
      rig.filter->cycle();
      last_cycle_t_s = t_s;
      if (auto sw = rig.filter->take_switch_event()) {
        fc.on_reference_switch(sw->r_apply, sw->p_ref_nav_m);
        frame.compose(sw->r_apply, sw->p_ref_nav_m);
      }
    }
    control::FlightControlInputs in;
    control::FusionHealthSample& health = in.fusion;
    health.t_s = t_s;
    if (fusion_running) {
      health.estimate = estimate_of(*rig.filter, last_imu);
      const auto& cov = rig.filter->covariance();
      double var_p = 0.0, var_v = 0.0;
      for (int i = 0; i < 3; ++i) {
        var_p = std::max(var_p, cov.covariance(kPos + i, kPos + i));
        var_v = std::max(var_v, cov.covariance(kVel + i, kVel + i));
      }
      health.sigma_p_m = std::sqrt(var_p);
      health.sigma_v_mps = std::sqrt(var_v);
    }
    health.last_filter_cycle_t_s = last_cycle_t_s;
    health.last_imu_t_s = t_s;  // the IMU itself keeps sampling (navbox-rt: the imu thread)
    // A dead VO process is seen when its DDS liveliness lease lapses (QOS.md).
    health.odometry_alive = !(odometry_dead && t_s - failure_t_s >= kVoLivelinessLease_s);
    health.odometry_accepted = rig.filter->counters().delta_pose_updates;
    health.odometry_rejected = rig.filter->rejections()[estimation::Rejection::kGateOutlier];
    rig.link.poll(now_ns);
    health.autopilot_link_lost = rig.link.link_state().state == drivers::LinkState::kLost;
    in.altitude_fresh = have_altitude;
    in.raw_altitude_m = raw_altitude_m;
    have_altitude = false;

    CountingPilot pilot{fc, result.control_allocations};
    script.step(pilot, t_s);
    control::AttitudeThrustCommand cmd;
    {
      const executive::AllocationScope scope;
      cmd = fc.step(in, 1.0 / 100.0);
      (void)rig.link.send_setpoint(control::to_setpoint(cmd));
      result.control_allocations += scope.allocations();
    }

    // Table 1: powered off starts the fusion (the vehicle is at rest).
    const FlightState state = fc.state();
    if (!fusion_running && state != FlightState::kPreparation) {
      rig.filter->initialize(initial_estimate(truth, sigma, derive_seed(config.seed, 104)), truth.t_ns, sigma);
      fusion_running = true;
      last_cycle_t_s = t_s;
    }
    metrics.on_state(t_s, state, failure_t_s);
    if (const auto f = fc.last_failure(); f && result.failures.empty()) {
      result.failures.emplace_back(control::fusion_failure_name(*f));
    }
    metrics.add({.t_s = t_s,
                 .state = state,
                 .fusion_running = fusion_running,
                 .fusion_valid = fusion_running && failure_t_s < 0.0 && control::activation(state).fusion,
                 .p_true_m = truth.p_nav_body_m,
                 .p_est_m = frame.position(in.fusion.estimate.p_nav_m),
                 .p_ref_m = frame.position(fc.reference().p_nav_m),
                 .thrust_fraction = cmd.thrust_fraction,
                 .clearance_m = clearance_m,
                 .q_true = truth.q_nav_body,
                 .q_est = Eigen::Quaterniond(frame.r) * in.fusion.estimate.q_nav_body,
                 .q_ref = Eigen::Quaterniond(frame.r) *
                          Eigen::Quaterniond(Eigen::AngleAxisd(fc.reference().yaw_rad, Eigen::Vector3d::UnitZ()))});

    const bool after_emergency = metrics.emergency_end_s() >= 0.0 && t_s > metrics.emergency_end_s() + 1.0;
    if ((script.finished() && state == FlightState::kPoweredOff) || after_emergency || t_s >= mission.timeout_s) {
      result.mission_complete = script.finished();
      result.refusals = script.refusals();
      result.flight_s = t_s;
      break;
    }
  }
  metrics.finish();
  result.touchdown_speed_mps = rig.vehicle.max_touchdown_speed_mps();  // the hardest contact counts
  result.crashed = result.min_clearance_m < 0.0 || result.touchdown_speed_mps > 2.0;
  for (int i = 0; i < 3; ++i) result.final_truth_p_m[i] = rig.vehicle.state().p_nav_body_m(i);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace navbox::sim
