// The closed-loop rig of the FlightControl tests (test_flight_control_*.cpp):
// FlightControl (rt_core/control/flight_control.hpp), the control thread's
// flight logic as one object, on a simulated plant. The pieces have their own
// tests; these show what only the composite does: the flow of Paper 2 Fig. 4
// with the components of Table 1 (motors idle on the ground, the hover point
// a predefined height above the take-off point), the state machine's
// refusals reaching the sender unchanged, the reference reset after the
// vehicle was carried while landed (Paper 3 §4.5), a reference switch of the
// fusion without a transient in the command, the emergency landing on a
// fusion or autopilot-link failure (Paper 2 §2.2: level, raw altitude only,
// motors stop on the ground), the integrators only with the loop closed, and
// no allocation in step().
//
// The plant: a 1.7 kg point mass; the thrust, thrust_fraction *
// VehicleParameters::max_thrust_n, acts along the body z of an attitude that
// follows the command through a first-order lag of 0.1 s (the autopilot's
// attitude loop); linear drag; a ground at z = 0 that carries the vehicle
// (level, held by friction) while the thrust is below its weight. Physics at
// 1 kHz under the 100 Hz control period. The fusion is the truth (optionally
// noisy or biased) and healthy unless a test breaks it: health times = now,
// small sigmas, delta poses accepted at 14.6 Hz, VO alive. A 25 Hz barometer
// (truth + sigma 0.3 m, datum the ground) feeds the emergency descent.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <string>

#include "rt_core/control/flight_control.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::control::fc_test {

constexpr double kPeriod_s = 0.01;  // 100 Hz control
constexpr int kPhysicsSteps = 10;   // 1 kHz physics
constexpr int kBaroEvery = 4;       // 25 Hz barometer
constexpr double kBaroSigma_m = 0.3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// ---------------------------------------------------------------------------
// The plant.

struct PlantOptions {
  double attitude_lag_s = 0.1;  ///< the autopilot's attitude loop (first order)
  double drag_n_per_mps = 0.2;  ///< linear drag
  Eigen::Vector3d external_force_nav_n = Eigen::Vector3d::Zero();  ///< wind, payload
  double autopilot_roll_offset_rad = 0.0;  ///< the autopilot's own attitude error
};

class PointMass {
 public:
  PointMass(const PlantOptions& options, const Eigen::Vector3d& p0_nav_m, double yaw0_rad)
      : options_(options), p_nav_m_(p0_nav_m), yaw_rad_(yaw0_rad), on_ground_(p0_nav_m.z() <= 0.0) {
    if (on_ground_) p_nav_m_.z() = 0.0;
    height_since_contact_m_ = p_nav_m_.z();
  }

  /// One control period with the autopilot input u held.
  void step(const AttitudeThrustCommand& u) {
    const double h = kPeriod_s / kPhysicsSteps;
    const double blend = -std::expm1(-h / options_.attitude_lag_s);
    const double thrust_n = std::clamp(u.thrust_fraction, 0.0, 1.0) * vehicle_.max_thrust_n;
    for (int i = 0; i < kPhysicsSteps; ++i) {
      if (!on_ground_) {
        roll_rad_ += blend * (u.roll_rad + options_.autopilot_roll_offset_rad - roll_rad_);
        pitch_rad_ += blend * (u.pitch_rad - pitch_rad_);
        yaw_rad_ = wrap_pi(yaw_rad_ + h * u.yaw_rate_radps);
      }
      const Eigen::Vector3d f_nav_n =
          thrust_n * body_z_nav() - vehicle_.mass_kg * kGravity_mps2 * kUp +
          options_.external_force_nav_n - options_.drag_n_per_mps * v_nav_mps_;
      const Eigen::Vector3d a_nav_mps2 = f_nav_n / vehicle_.mass_kg;
      if (on_ground_) {
        if (a_nav_mps2.z() <= 0.0) {  // the ground carries it
          v_nav_mps_.setZero();
          a_nav_mps2_.setZero();
          continue;
        }
        on_ground_ = false;
      }
      a_nav_mps2_ = a_nav_mps2;
      v_nav_mps_ += h * a_nav_mps2;
      p_nav_m_ += h * v_nav_mps_;
      height_since_contact_m_ = std::max(height_since_contact_m_, p_nav_m_.z());
      if (p_nav_m_.z() <= 0.0) {  // contact
        last_contact_speed_mps_ = std::max(0.0, -v_nav_mps_.z());
        max_contact_speed_mps_ = std::max(max_contact_speed_mps_, last_contact_speed_mps_);
        // A touch after a rise of more than 1 cm; not the sub-millimetre
        // chatter of a thrust within a hair of the weight.
        if (height_since_contact_m_ > kHopHeight_m) ++contacts_;
        height_since_contact_m_ = 0.0;
        p_nav_m_.z() = 0.0;
        v_nav_mps_.setZero();
        a_nav_mps2_.setZero();
        roll_rad_ = pitch_rad_ = 0.0;  // on its legs
        on_ground_ = true;
      }
    }
  }

  /// Carried by hand while on the ground.
  void carry_to(const Eigen::Vector3d& p_nav_m) {
    p_nav_m_ = Eigen::Vector3d(p_nav_m.x(), p_nav_m.y(), 0.0);
    v_nav_mps_.setZero();
    a_nav_mps2_.setZero();
    on_ground_ = true;
  }

  [[nodiscard]] Eigen::Vector3d body_z_nav() const {
    return rotation_zyx({roll_rad_, pitch_rad_, yaw_rad_}) * kUp;
  }
  [[nodiscard]] Eigen::Quaterniond q_nav_body() const {
    return Eigen::Quaterniond(rotation_zyx({roll_rad_, pitch_rad_, yaw_rad_}));
  }
  [[nodiscard]] const Eigen::Vector3d& p_nav_m() const { return p_nav_m_; }
  [[nodiscard]] const Eigen::Vector3d& v_nav_mps() const { return v_nav_mps_; }
  [[nodiscard]] const Eigen::Vector3d& a_nav_mps2() const { return a_nav_mps2_; }
  [[nodiscard]] double roll_rad() const { return roll_rad_; }
  [[nodiscard]] double yaw_rad() const { return yaw_rad_; }
  [[nodiscard]] bool on_ground() const { return on_ground_; }
  /// Touchdowns (after a rise of more than 1 cm) since forget_contacts().
  [[nodiscard]] int contacts() const { return contacts_; }
  [[nodiscard]] double last_contact_speed_mps() const { return last_contact_speed_mps_; }
  [[nodiscard]] double max_contact_speed_mps() const { return max_contact_speed_mps_; }
  void forget_contacts() {
    contacts_ = 0;
    last_contact_speed_mps_ = max_contact_speed_mps_ = 0.0;
  }
  /// Thrust fraction that holds this plant in the air (the payload included).
  [[nodiscard]] double true_hover_fraction() const {
    return (vehicle_.mass_kg * kGravity_mps2 - options_.external_force_nav_n.z()) /
           vehicle_.max_thrust_n;
  }

 private:
  PlantOptions options_;
  VehicleParameters vehicle_{};  // 1.7 kg, full thrust 2 m g
  Eigen::Vector3d p_nav_m_;
  Eigen::Vector3d v_nav_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_nav_mps2_ = Eigen::Vector3d::Zero();
  double roll_rad_ = 0.0, pitch_rad_ = 0.0, yaw_rad_;
  bool on_ground_;
  static constexpr double kHopHeight_m = 0.01;
  double height_since_contact_m_ = 0.0;
  int contacts_ = 0;
  double last_contact_speed_mps_ = 0.0;
  double max_contact_speed_mps_ = 0.0;
};

// ---------------------------------------------------------------------------
// The sensors and the fusion as FlightControl sees them.

struct EstimateErrors {
  double sigma_p_m = 0.0;
  double sigma_v_mps = 0.0;
  double roll_bias_rad = 0.0;  ///< the fusion's attitude is off by this
  Eigen::Vector3d a_bias_nav_mps2 = Eigen::Vector3d::Zero();
};

struct FusionFaults {
  bool estimate_not_finite = false;
  double filter_frozen_at_s = kNaN;  ///< finite: the filter's last cycle stays there
  bool autopilot_link_lost = false;
};

class World {
 public:
  World(const PlantOptions& plant_options, const Eigen::Vector3d& p0_nav_m, double yaw0_rad,
        std::uint64_t seed)
      : plant(plant_options, p0_nav_m, yaw0_rad), rng_(seed) {}

  /// What the control thread hands FlightControl at t_s().
  FlightControlInputs sense() {
    FlightControlInputs in;
    FusionHealthSample& f = in.fusion;
    const double t = t_s();
    f.t_s = t;
    EstimateSample& e = f.estimate;
    e.t_s = t;
    e.p_nav_m = plant.p_nav_m();
    e.v_nav_mps = plant.v_nav_mps();
    e.a_nav_mps2 = plant.a_nav_mps2() + errors.a_bias_nav_mps2;
    for (int i = 0; i < 3; ++i) {
      e.p_nav_m(i) += errors.sigma_p_m * unit_(rng_);
      e.v_nav_mps(i) += errors.sigma_v_mps * unit_(rng_);
    }
    e.q_nav_body = plant.q_nav_body() * Eigen::Quaterniond(Eigen::AngleAxisd(
                                            errors.roll_bias_rad, Eigen::Vector3d::UnitX()));
    if (faults.estimate_not_finite) {
      e.p_nav_m.setConstant(kNaN);
      e.v_nav_mps.setConstant(kNaN);
    }
    f.sigma_p_m = 0.05;
    f.sigma_v_mps = 0.02;
    f.last_filter_cycle_t_s =
        std::isfinite(faults.filter_frozen_at_s) ? faults.filter_frozen_at_s : t;
    f.last_imu_t_s = t;
    f.odometry_accepted = static_cast<std::uint64_t>(tick_) * 146u / 1000u;  // 14.6 Hz
    f.odometry_rejected = 0;
    f.filter_healthy = true;
    f.odometry_alive = true;
    f.autopilot_link_lost = faults.autopilot_link_lost;
    if (tick_ % kBaroEvery == 0) {
      raw_altitude_m_ = plant.p_nav_m().z() + kBaroSigma_m * unit_(rng_);
      in.altitude_fresh = true;
    }
    in.raw_altitude_m = raw_altitude_m_;  // the last sample, as the control thread holds it
    return in;
  }

  void advance(const AttitudeThrustCommand& applied) {
    plant.step(applied);
    ++tick_;
  }
  [[nodiscard]] double t_s() const { return static_cast<double>(tick_) * kPeriod_s; }

  PointMass plant;
  EstimateErrors errors;
  FusionFaults faults;

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  std::int64_t tick_ = 0;
  double raw_altitude_m_ = 0.0;
};

/// World + FlightControl: one control period at a time.
class Rig {
 public:
  explicit Rig(const PlantOptions& plant = {},
               const Eigen::Vector3d& p0_nav_m = Eigen::Vector3d::Zero(), double yaw0_rad = 0.0,
               std::uint64_t seed = 1, const FlightControlOptions& options = {})
      : world(plant, p0_nav_m, yaw0_rad, seed), fc(options) {}

  /// One period: sense, step, and the plant flies `applied` if given (the
  /// autopilot's failsafe while the link is down), else the command.
  AttitudeThrustCommand period(double dt_s = kPeriod_s,
                               std::optional<AttitudeThrustCommand> applied = std::nullopt) {
    inputs = world.sense();
    command_sent = fc.step(inputs, dt_s);
    world.advance(applied ? *applied : command_sent);
    return command_sent;
  }
  /// Periods until done() (checked before each) or max_s; done()'s last value.
  template <class Done>
  bool run_until(Done done, double max_s) {
    const auto n = static_cast<std::int64_t>(std::lround(max_s / kPeriod_s));
    for (std::int64_t i = 0; i < n; ++i) {
      if (done()) return true;
      period();
    }
    return done();
  }
  void run_for(double s) {
    run_until([] { return false; }, s);
  }
  Refusal command(FlightCommand c) { return fc.command(c, world.t_s()); }
  PathCommandResult fly_path(std::span<const Waypoint> path) {
    return fc.fly_path(path, world.t_s());
  }
  [[nodiscard]] FlightState state() const { return fc.state(); }

  World world;
  FlightControl fc;
  FlightControlInputs inputs{};
  AttitudeThrustCommand command_sent{};
};

/// A plant with a payload (the nominal hover thrust is 2.4 % wrong: the
/// descent must get the observer's trimmed one).
inline PlantOptions payload_plant() {
  PlantOptions p;
  p.external_force_nav_n = Eigen::Vector3d(0.0, 0.0, -0.8);
  return p;
}

inline bool motors_idle(const AttitudeThrustCommand& u) {
  return u.roll_rad == 0.0 && u.pitch_rad == 0.0 && u.yaw_rate_radps == 0.0 &&
         u.thrust_fraction == 0.0;
}
inline bool level(const AttitudeThrustCommand& u) {
  return u.roll_rad == 0.0 && u.pitch_rad == 0.0 && u.yaw_rate_radps == 0.0;
}
inline bool finite(const AttitudeThrustCommand& u) {
  return std::isfinite(u.roll_rad) && std::isfinite(u.pitch_rad) &&
         std::isfinite(u.yaw_rate_radps) && std::isfinite(u.thrust_fraction);
}
inline double max_difference(const AttitudeThrustCommand& a, const AttitudeThrustCommand& b) {
  return std::max({std::abs(a.roll_rad - b.roll_rad), std::abs(a.pitch_rad - b.pitch_rad),
                   std::abs(a.yaw_rate_radps - b.yaw_rate_radps),
                   std::abs(a.thrust_fraction - b.thrust_fraction)});
}
inline std::string fmt(double x) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.4g", x);
  return text.data();
}
inline void figure(const char* name, double value) {
  ::testing::Test::RecordProperty(name, fmt(value));
  std::printf("[ figure   ] %s = %s\n", name, fmt(value).c_str());
}

/// Preparation (or powered off) -> powered off -> landed -> taking off ->
/// flying, with a little time in each ground state.
inline ::testing::AssertionResult arm_and_take_off(Rig& rig, double max_takeoff_s = 15.0) {
  if (rig.state() == FlightState::kPreparation) {
    rig.run_for(0.2);
    const Refusal r = rig.command(FlightCommand::kFinishPreparation);
    if (r != Refusal::kNone)
      return ::testing::AssertionFailure() << "finish preparation: " << refusal_name(r);
  }
  if (rig.state() == FlightState::kPoweredOff) {
    rig.run_for(0.3);  // the fusion (re)initializes, the reference follows it
    const Refusal r = rig.command(FlightCommand::kMotorsOn);
    if (r != Refusal::kNone)
      return ::testing::AssertionFailure() << "motors on: " << refusal_name(r);
  }
  if (rig.state() != FlightState::kLanded)
    return ::testing::AssertionFailure() << "not landed: " << flight_state_name(rig.state());
  rig.run_for(0.3);
  const Refusal r = rig.command(FlightCommand::kTakeOff);
  if (r != Refusal::kNone) return ::testing::AssertionFailure() << "take off: " << refusal_name(r);
  if (!rig.run_until([&] { return rig.state() == FlightState::kFlying; }, max_takeoff_s))
    return ::testing::AssertionFailure()
           << "take-off not complete: " << flight_state_name(rig.state());
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult land(Rig& rig, double max_s = 20.0) {
  const Refusal r = rig.command(FlightCommand::kLand);
  if (r != Refusal::kNone) return ::testing::AssertionFailure() << "land: " << refusal_name(r);
  if (!rig.run_until([&] { return rig.state() == FlightState::kLanded; }, max_s))
    return ::testing::AssertionFailure() << "no touchdown: " << flight_state_name(rig.state());
  return ::testing::AssertionSuccess();
}

}  // namespace navbox::control::fc_test
