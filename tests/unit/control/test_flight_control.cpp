// FlightControl (rt_core/control/flight_control.hpp), the control thread's
// flight logic as one object, in closed loop. The pieces have their own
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
#include "tests/unit/alloc_counter.hpp"

namespace navbox::control {
namespace {

constexpr double kPeriod_s = 0.01;  // 100 Hz control
constexpr int kPhysicsSteps = 10;   // 1 kHz physics
constexpr int kBaroEvery = 4;       // 25 Hz barometer
constexpr double kBaroSigma_m = 0.3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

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

bool motors_idle(const AttitudeThrustCommand& u) {
  return u.roll_rad == 0.0 && u.pitch_rad == 0.0 && u.yaw_rate_radps == 0.0 &&
         u.thrust_fraction == 0.0;
}
bool level(const AttitudeThrustCommand& u) {
  return u.roll_rad == 0.0 && u.pitch_rad == 0.0 && u.yaw_rate_radps == 0.0;
}
bool finite(const AttitudeThrustCommand& u) {
  return std::isfinite(u.roll_rad) && std::isfinite(u.pitch_rad) &&
         std::isfinite(u.yaw_rate_radps) && std::isfinite(u.thrust_fraction);
}
double max_difference(const AttitudeThrustCommand& a, const AttitudeThrustCommand& b) {
  return std::max({std::abs(a.roll_rad - b.roll_rad), std::abs(a.pitch_rad - b.pitch_rad),
                   std::abs(a.yaw_rate_radps - b.yaw_rate_radps),
                   std::abs(a.thrust_fraction - b.thrust_fraction)});
}
std::string fmt(double x) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.4g", x);
  return text.data();
}
void figure(const char* name, double value) {
  ::testing::Test::RecordProperty(name, fmt(value));
  std::printf("[ figure   ] %s = %s\n", name, fmt(value).c_str());
}

/// Preparation (or powered off) -> powered off -> landed -> taking off ->
/// flying, with a little time in each ground state.
::testing::AssertionResult arm_and_take_off(Rig& rig, double max_takeoff_s = 15.0) {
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

::testing::AssertionResult land(Rig& rig, double max_s = 20.0) {
  const Refusal r = rig.command(FlightCommand::kLand);
  if (r != Refusal::kNone) return ::testing::AssertionFailure() << "land: " << refusal_name(r);
  if (!rig.run_until([&] { return rig.state() == FlightState::kLanded; }, max_s))
    return ::testing::AssertionFailure() << "no touchdown: " << flight_state_name(rig.state());
  return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------------------
// The nominal flow.

TEST(FlightControlFlow, NominalFlightPreparationToMotorsOffIdleOnGroundHoverOneMetreUp) {
  PlantOptions plant;
  plant.external_force_nav_n = Eigen::Vector3d(0.3, -0.2, -0.4);  // light wind and payload
  const Eigen::Vector3d start(0.4, -0.3, 0.0);
  Rig rig(plant, start, 0.3, 7);
  rig.world.errors.sigma_p_m = 0.002;  // a slightly noisy fusion
  rig.world.errors.sigma_v_mps = 0.005;

  int ground_periods = 0, ground_not_idle = 0;
  auto ground_run = [&](double s) {
    const auto n = static_cast<int>(std::lround(s / kPeriod_s));
    for (int i = 0; i < n; ++i) {
      ++ground_periods;
      if (!motors_idle(rig.period())) ++ground_not_idle;
    }
  };

  EXPECT_EQ(rig.state(), FlightState::kPreparation);
  ground_run(0.5);
  ASSERT_EQ(rig.command(FlightCommand::kFinishPreparation), Refusal::kNone);
  EXPECT_EQ(rig.state(), FlightState::kPoweredOff);
  ground_run(0.5);
  EXPECT_TRUE(rig.fc.machine().fusion_ready());
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOn), Refusal::kNone);
  EXPECT_EQ(rig.state(), FlightState::kLanded);
  ground_run(0.5);

  const Eigen::Vector3d takeoff_point = rig.world.plant.p_nav_m();
  ASSERT_EQ(rig.command(FlightCommand::kTakeOff), Refusal::kNone);
  EXPECT_EQ(rig.state(), FlightState::kTakingOff);
  rig.period();  // the take-off's first period sets the hover point
  EXPECT_LT((rig.fc.generator().target_nav_m() - (takeoff_point + 1.0 * kUp)).norm(), 0.01)
      << "hover point " << rig.fc.generator().target_nav_m().transpose();
  double max_takeoff_thrust = 0.0;
  const double takeoff_t_s = rig.world.t_s();
  ASSERT_TRUE(rig.run_until(
      [&] {
        max_takeoff_thrust = std::max(max_takeoff_thrust, rig.command_sent.thrust_fraction);
        return rig.state() == FlightState::kFlying;
      },
      15.0));
  figure("takeoff_to_flying_s", rig.world.t_s() - takeoff_t_s);
  EXPECT_GT(max_takeoff_thrust, 0.5);  // the motors really lifted it
  const Eigen::Vector3d hover_point = rig.fc.generator().target_nav_m();
  EXPECT_LT((hover_point - (takeoff_point + 1.0 * kUp)).norm(), 0.01);
  EXPECT_NEAR(rig.world.plant.p_nav_m().z(), takeoff_point.z() + 1.0, 0.15);  // waypoint radius
  rig.run_for(3.0);
  const double hover_error_m = (rig.world.plant.p_nav_m() - hover_point).norm();
  figure("hover_error_after_3s_m", hover_error_m);
  EXPECT_LT(hover_error_m, 0.03);

  const std::array<Waypoint, 2> path{{
      {.p_nav_m = takeoff_point + Eigen::Vector3d(1.0, 0.0, 1.2), .yaw_rad = 0.8},
      {.p_nav_m = takeoff_point + Eigen::Vector3d(1.0, 1.0, 1.0), .yaw_rad = -0.4},
  }};
  const PathCommandResult accepted = rig.fly_path(path);
  EXPECT_TRUE(accepted.accepted());
  ASSERT_TRUE(rig.run_until([&] { return rig.fc.path_complete(); }, 30.0));
  EXPECT_EQ(rig.state(), FlightState::kFlying);
  EXPECT_LT((rig.world.plant.p_nav_m() - path[1].p_nav_m).norm(), 0.15);
  EXPECT_NEAR(wrap_pi(rig.world.plant.yaw_rad() - path[1].yaw_rad), 0.0, 0.1);

  rig.world.plant.forget_contacts();
  ASSERT_EQ(rig.command(FlightCommand::kLand), Refusal::kNone);
  EXPECT_EQ(rig.state(), FlightState::kLanding);
  const double land_t_s = rig.world.t_s();
  double contact_t_s = kNaN;
  ASSERT_TRUE(rig.run_until(
      [&] {
        if (rig.world.plant.on_ground() && !std::isfinite(contact_t_s))
          contact_t_s = rig.world.t_s();
        return rig.state() == FlightState::kLanded;
      },
      20.0));
  figure("land_to_touchdown_s", rig.world.t_s() - land_t_s);
  figure("contact_to_touchdown_s", rig.world.t_s() - contact_t_s);
  figure("landing_contact_speed_mps", rig.world.plant.max_contact_speed_mps());
  EXPECT_TRUE(motors_idle(rig.command_sent)) << "the touchdown period stops the motors";
  EXPECT_TRUE(rig.world.plant.on_ground());
  EXPECT_EQ(rig.world.plant.contacts(), 1);
  EXPECT_LT(rig.world.plant.max_contact_speed_mps(), 0.5);
  EXPECT_LT((rig.world.plant.p_nav_m().head<2>() - path[1].p_nav_m.head<2>()).norm(), 0.1);
  ground_run(1.0);
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOff), Refusal::kNone);
  EXPECT_EQ(rig.state(), FlightState::kPoweredOff);
  ground_run(0.5);
  EXPECT_EQ(ground_not_idle, 0) << "of " << ground_periods << " periods on the ground";

  // Fig. 4's path, each edge once.
  struct Edge {
    FlightState from, to;
    FlightEvent event;
  };
  const std::array<Edge, 7> expected{{
      {FlightState::kPreparation, FlightState::kPoweredOff, FlightEvent::kCommand},
      {FlightState::kPoweredOff, FlightState::kLanded, FlightEvent::kCommand},
      {FlightState::kLanded, FlightState::kTakingOff, FlightEvent::kCommand},
      {FlightState::kTakingOff, FlightState::kFlying, FlightEvent::kTakeoffComplete},
      {FlightState::kFlying, FlightState::kLanding, FlightEvent::kCommand},
      {FlightState::kLanding, FlightState::kLanded, FlightEvent::kTouchdown},
      {FlightState::kLanded, FlightState::kPoweredOff, FlightEvent::kCommand},
  }};
  const TransitionLog& log = rig.fc.machine().transitions();
  ASSERT_EQ(log.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(log.at(i).from, expected[i].from) << i;
    EXPECT_EQ(log.at(i).to, expected[i].to) << i;
    EXPECT_EQ(log.at(i).event, expected[i].event) << i;
  }
  EXPECT_FALSE(rig.fc.last_failure().has_value());
}

// ---------------------------------------------------------------------------
// Refusals.

TEST(FlightControlCommands, RefusalsOfTheStateMachineReachTheSenderUnchanged) {
  Rig rig;
  const StateMachineCounters& counters = rig.fc.machine().counters();
  auto expect_refused = [&](FlightCommand c, Refusal expected) {
    const FlightState before = rig.state();
    const std::uint64_t n_before = counters.refused(expected);
    EXPECT_EQ(rig.command(c), expected)
        << flight_command_name(c) << " in " << flight_state_name(before);
    EXPECT_EQ(rig.state(), before);
    EXPECT_EQ(counters.refused(expected), n_before + 1) << "the state machine's own refusal";
  };
  rig.run_for(0.2);
  expect_refused(FlightCommand::kTakeOff, Refusal::kNotLanded);
  expect_refused(FlightCommand::kMotorsOn, Refusal::kNotPoweredOff);
  ASSERT_EQ(rig.command(FlightCommand::kFinishPreparation), Refusal::kNone);
  rig.run_for(0.3);
  expect_refused(FlightCommand::kTakeOff, Refusal::kNotLanded);  // powered off
  expect_refused(FlightCommand::kLand, Refusal::kNotAirborne);
  expect_refused(FlightCommand::kEmergencyLand, Refusal::kNotAirborne);
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOn), Refusal::kNone);
  rig.run_for(0.3);

  // A path while landed: the state machine's reason; the generator never saw it.
  const std::array<Waypoint, 1> one{{{.p_nav_m = Eigen::Vector3d(1.0, 0.0, 1.0)}}};
  const PathCommandResult landed_path = rig.fly_path(one);
  EXPECT_EQ(landed_path.refusal, Refusal::kNotFlying);
  EXPECT_EQ(landed_path.path, PathRefusal::kNone);
  EXPECT_FALSE(landed_path.accepted());
  EXPECT_EQ(rig.state(), FlightState::kLanded);
  EXPECT_EQ(
      rig.fc.generator().counters().accepted_paths + rig.fc.generator().counters().refused_paths,
      0u);
  // kFlyPath without a path (a command message) is refused, nothing changes.
  EXPECT_EQ(rig.command(FlightCommand::kFlyPath), Refusal::kUnknownCommand);
  EXPECT_EQ(rig.state(), FlightState::kLanded);
  expect_refused(FlightCommand::kMotorsOn, Refusal::kNotPoweredOff);
  // A command earlier than the last event.
  EXPECT_EQ(rig.fc.command(FlightCommand::kTakeOff, rig.world.t_s() - 1.0), Refusal::kBadTime);
  EXPECT_EQ(rig.fc.command(FlightCommand::kTakeOff, kNaN), Refusal::kBadTime);
  EXPECT_EQ(rig.state(), FlightState::kLanded);

  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(1.0);
  const Eigen::Vector3d target = rig.fc.generator().target_nav_m();
  const std::uint64_t paths_before = rig.fc.generator().counters().accepted_paths;
  // An empty path while flying: the state machine accepts, the generator refuses.
  const PathCommandResult empty = rig.fly_path(std::span<const Waypoint>{});
  EXPECT_EQ(empty.refusal, Refusal::kNone);
  EXPECT_EQ(empty.path, PathRefusal::kEmpty);
  EXPECT_FALSE(empty.accepted());
  std::array<Waypoint, ReferenceGenerator::kMaxWaypoints + 1> too_long{};
  EXPECT_EQ(rig.fly_path(too_long).path, PathRefusal::kTooLong);
  std::array<Waypoint, 2> bad{
      {{.p_nav_m = Eigen::Vector3d(1.0, 0.0, 1.0)}, {.p_nav_m = Eigen::Vector3d(kNaN, 0.0, 1.0)}}};
  EXPECT_EQ(rig.fly_path(bad).path, PathRefusal::kNotFinite);
  EXPECT_EQ(rig.fc.generator().counters().accepted_paths, paths_before);
  EXPECT_EQ(rig.fc.generator().activity(), ReferenceActivity::kHold);
  EXPECT_EQ(rig.fc.generator().target_nav_m(), target);
  EXPECT_EQ(rig.state(), FlightState::kFlying);
  EXPECT_EQ(rig.command(FlightCommand::kFlyPath), Refusal::kUnknownCommand);
  expect_refused(FlightCommand::kMotorsOff, Refusal::kNotLanded);
  expect_refused(FlightCommand::kTakeOff, Refusal::kNotLanded);
  rig.run_for(1.0);  // nothing of it disturbed the hover
  EXPECT_EQ(rig.state(), FlightState::kFlying);
  EXPECT_LT((rig.world.plant.p_nav_m() - target).norm(), 0.05);
  ASSERT_TRUE(land(rig));
  expect_refused(FlightCommand::kLand, Refusal::kNotAirborne);
}

// ---------------------------------------------------------------------------
// Reference reset (Paper 3 §4.5).

TEST(FlightControlReference, CarriedWhileLandedTakesOffAboveTheNewSpotWithoutTransient) {
  Rig rig;
  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(1.0);
  ASSERT_TRUE(land(rig));
  rig.run_for(0.5);
  const Eigen::Vector3d old_spot = rig.world.plant.p_nav_m();
  EXPECT_FALSE(rig.fc.machine().reference_reset_required());
  EXPECT_LT((rig.fc.generator().target_nav_m().head<2>() - old_spot.head<2>()).norm(), 0.05);

  // Carried 1 m sideways within 1 s, motors on (landed).
  const Eigen::Vector3d new_spot = old_spot + Eigen::Vector3d(0.0, 1.0, 0.0);
  for (int k = 1; k <= 100; ++k) {
    rig.world.plant.carry_to(old_spot + (k / 100.0) * (new_spot - old_spot));
    EXPECT_TRUE(motors_idle(rig.period()));
  }
  rig.run_for(0.5);
  EXPECT_EQ(rig.state(), FlightState::kLanded);
  // Reset while still landed, each time the estimate had moved more than
  // moved_threshold_m from the last rest position: the reference followed the
  // carried vehicle to within that threshold.
  const double threshold_m = LowLevelStateMachineOptions{}.moved_threshold_m;
  EXPECT_FALSE(rig.fc.machine().reference_reset_required());
  EXPECT_GT((rig.fc.reference().p_nav_m - old_spot).norm(), 1.0 - threshold_m);
  EXPECT_LE((rig.fc.reference().p_nav_m - new_spot).norm(), threshold_m);
  figure("carried_landed_reference_to_new_spot_m", (rig.fc.reference().p_nav_m - new_spot).norm());

  ASSERT_EQ(rig.command(FlightCommand::kTakeOff), Refusal::kNone);
  double max_plant_xy_m = 0.0, max_reference_xy_m = 0.0, max_tilt_rad = 0.0;
  rig.period();  // the take-off's first period: the reference starts at the new spot
  ASSERT_TRUE(rig.run_until(
      [&] {
        max_plant_xy_m =
            std::max(max_plant_xy_m, (rig.world.plant.p_nav_m() - new_spot).head<2>().norm());
        max_reference_xy_m =
            std::max(max_reference_xy_m, (rig.fc.reference().p_nav_m - new_spot).head<2>().norm());
        max_tilt_rad = std::max(max_tilt_rad,
                                std::hypot(rig.command_sent.roll_rad, rig.command_sent.pitch_rad));
        return rig.state() == FlightState::kFlying;
      },
      15.0));
  figure("carried_takeoff_max_xy_excursion_m", max_plant_xy_m);
  figure("carried_takeoff_max_tilt_rad", max_tilt_rad);
  EXPECT_LT((rig.fc.generator().target_nav_m() - (new_spot + kUp)).norm(), 1e-9);
  EXPECT_LT(max_reference_xy_m, 1e-9);
  EXPECT_LT(max_plant_xy_m, 0.02);
  EXPECT_LT(max_tilt_rad, 0.02);  // no lean toward the old spot
  rig.run_for(2.0);
  EXPECT_LT((rig.world.plant.p_nav_m() - (new_spot + kUp)).norm(), 0.03);
}

// ---------------------------------------------------------------------------
// Reference switch.

/// The estimate as the fusion reports it after a switch x' = R^T (x - p_ref).
FlightControlInputs in_switched_frame(FlightControlInputs in, const Eigen::Matrix3d& r,
                                      const Eigen::Vector3d& p_ref) {
  EstimateSample& e = in.fusion.estimate;
  e.p_nav_m = r.transpose() * (e.p_nav_m - p_ref);
  e.v_nav_mps = r.transpose() * e.v_nav_mps;
  e.a_nav_mps2 = r.transpose() * e.a_nav_mps2;
  e.q_nav_body = Eigen::Quaterniond(r.transpose()) * e.q_nav_body;
  return in;
}

TEST(FlightControlReference, ReferenceSwitchInHoverLeavesTheCommandUnchanged) {
  // Wind and an autopilot roll error, so that observer and integrators hold
  // non-zero states that the switch must carry over.
  PlantOptions plant;
  plant.external_force_nav_n = Eigen::Vector3d(0.8, -0.5, -0.3);
  plant.autopilot_roll_offset_rad = 0.03;
  World world(plant, Eigen::Vector3d(0.2, 0.1, 0.0), 0.4, 3);
  FlightControl a{FlightControlOptions{}}, b{FlightControlOptions{}};
  bool switched = false;
  const double yaw_shift_rad = 0.5;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw_shift_rad, kUp).toRotationMatrix();
  const Eigen::Vector3d p_ref(0.7, -0.4, 0.2);
  double max_diff_before = 0.0, max_diff_after = 0.0, max_reference_diff_m = 0.0;
  int state_mismatches = 0, periods_after = 0;
  auto period = [&] {
    const FlightControlInputs in = world.sense();
    const AttitudeThrustCommand ua = a.step(in, kPeriod_s);
    const AttitudeThrustCommand ub =
        b.step(switched ? in_switched_frame(in, r, p_ref) : in, kPeriod_s);
    if (switched) {
      max_diff_after = std::max(max_diff_after, max_difference(ua, ub));
      const Eigen::Vector3d rb = r * b.reference().p_nav_m + p_ref;  // back in a's frame
      max_reference_diff_m = std::max(max_reference_diff_m, (rb - a.reference().p_nav_m).norm());
      ++periods_after;
    } else {
      max_diff_before = std::max(max_diff_before, max_difference(ua, ub));
    }
    if (a.state() != b.state()) ++state_mismatches;
    world.advance(ua);
  };
  auto both = [&](FlightCommand c) {
    const Refusal ra = a.command(c, world.t_s());
    const Refusal rb = b.command(c, world.t_s());
    EXPECT_EQ(ra, rb);
    return ra;
  };
  auto run_until = [&](auto done, double max_s) {
    for (int k = 0; k < std::lround(max_s / kPeriod_s); ++k) {
      if (done()) return true;
      period();
    }
    return done();
  };
  for (int k = 0; k < 20; ++k) period();
  ASSERT_EQ(both(FlightCommand::kFinishPreparation), Refusal::kNone);
  for (int k = 0; k < 30; ++k) period();
  ASSERT_EQ(both(FlightCommand::kMotorsOn), Refusal::kNone);
  for (int k = 0; k < 30; ++k) period();
  ASSERT_EQ(both(FlightCommand::kTakeOff), Refusal::kNone);
  ASSERT_TRUE(run_until([&] { return a.state() == FlightState::kFlying; }, 15.0));
  for (int k = 0; k < 300; ++k) period();  // hover: observer and integrators settle
  EXPECT_EQ(max_diff_before, 0.0);
  EXPECT_GT(a.controller().disturbance_estimate_n().head<2>().norm(), 0.5);
  EXPECT_GT(std::abs(a.controller().attitude_integral_rad().x()), 0.01);

  b.on_reference_switch(r, p_ref);
  switched = true;
  for (int k = 0; k < 200; ++k) period();  // hover on
  const std::array<Waypoint, 2> path_a{{
      {.p_nav_m = Eigen::Vector3d(1.2, 0.6, 1.4), .yaw_rad = -0.6},
      {.p_nav_m = Eigen::Vector3d(0.0, 1.0, 1.0), .yaw_rad = 1.2},
  }};
  std::array<Waypoint, 2> path_b = path_a;
  for (Waypoint& w : path_b) {
    w.p_nav_m = r.transpose() * (w.p_nav_m - p_ref);
    w.yaw_rad = wrap_pi(w.yaw_rad - yaw_shift_rad);
  }
  EXPECT_TRUE(a.fly_path(path_a, world.t_s()).accepted());
  EXPECT_TRUE(b.fly_path(path_b, world.t_s()).accepted());
  ASSERT_TRUE(run_until([&] { return a.path_complete(); }, 30.0));
  EXPECT_TRUE(b.path_complete());
  ASSERT_EQ(both(FlightCommand::kLand), Refusal::kNone);
  ASSERT_TRUE(run_until([&] { return a.state() == FlightState::kLanded; }, 20.0));
  for (int k = 0; k < 20; ++k) period();
  figure("switch_max_command_difference", max_diff_after);
  figure("switch_max_reference_difference_m", max_reference_diff_m);
  figure("switch_periods_compared", periods_after);
  EXPECT_EQ(b.state(), FlightState::kLanded);
  EXPECT_EQ(state_mismatches, 0);
  EXPECT_LT(max_diff_after, 1e-6);
  EXPECT_LT(max_reference_diff_m, 1e-6);
}

// ---------------------------------------------------------------------------
// Emergency landing (Paper 2 §2.2).

enum class Fault : std::uint8_t { kNotFiniteEstimate, kFrozenFilterCycle, kAutopilotLink };

struct EmergencyRun {
  double detection_latency_s = kNaN;  ///< failure -> emergency landing
  std::optional<FusionFailure> failure;
  bool level_throughout = true;  ///< roll = pitch = yaw rate = 0 in every emergency period
  bool finite_throughout = true;
  double min_thrust = 1.0, max_thrust = 0.0;  ///< while descending
  bool touched_down = false;                  ///< the descent's own verdict
  double motors_stop_after_s = kNaN;          ///< failure -> powered off
  double altitude_at_failure_m = kNaN;
  bool stopped_on_ground = false;   ///< the plant was on the ground when the motors stopped
  double contact_speed_mps = kNaN;  ///< hardest contact after the failure
  bool idle_after = true;           ///< motors idle once powered off
  double descent_hover_fraction = kNaN;
  double true_hover_fraction = kNaN;
  std::uint64_t descent_bad_times = 0;  ///< EmergencyDescentCounters::bad_times at the end
  FlightState final_state = FlightState::kPreparation;
};

/// Autopilot failsafe while the link is down (drivers/autopilot_can/PROTOCOL.md:
/// level, thrust below hover).
constexpr AttitudeThrustCommand kAutopilotFailsafe{0.0, 0.0, 0.0, 0.45};
constexpr double kLinkDown_s = 0.3;

EmergencyRun fly_into(Fault fault, Rig& rig) {
  EmergencyRun run;
  run.true_hover_fraction = rig.world.plant.true_hover_fraction();
  const double t_fault = rig.world.t_s();
  run.altitude_at_failure_m = rig.world.plant.p_nav_m().z();
  rig.world.plant.forget_contacts();
  switch (fault) {
    case Fault::kNotFiniteEstimate:
      rig.world.faults.estimate_not_finite = true;
      break;
    case Fault::kFrozenFilterCycle:
      rig.world.faults.filter_frozen_at_s = t_fault;
      break;
    case Fault::kAutopilotLink:
      rig.world.faults.autopilot_link_lost = true;
      break;
  }
  const auto max_periods = static_cast<int>(40.0 / kPeriod_s);
  for (int k = 0; k < max_periods; ++k) {
    const double t = rig.world.t_s();
    const bool link_down = fault == Fault::kAutopilotLink && t < t_fault + kLinkDown_s;
    rig.world.faults.autopilot_link_lost = link_down;
    const AttitudeThrustCommand u =
        rig.period(kPeriod_s, link_down ? std::optional(kAutopilotFailsafe) : std::nullopt);
    run.finite_throughout = run.finite_throughout && finite(u);
    const FlightState s = rig.state();
    if (s == FlightState::kEmergencyLanding) {
      if (!std::isfinite(run.detection_latency_s)) {
        run.detection_latency_s = t - t_fault;
        run.descent_hover_fraction = rig.fc.descent().hover_thrust_fraction();
      }
      run.level_throughout = run.level_throughout && level(u);
      run.min_thrust = std::min(run.min_thrust, u.thrust_fraction);
      run.max_thrust = std::max(run.max_thrust, u.thrust_fraction);
    } else if (std::isfinite(run.detection_latency_s)) {  // left the emergency landing
      if (!std::isfinite(run.motors_stop_after_s)) {
        run.motors_stop_after_s = t - t_fault;
        run.stopped_on_ground = rig.world.plant.on_ground();
        run.touched_down = rig.fc.descent().touched_down();
        run.level_throughout = run.level_throughout && level(u);
      }
      run.idle_after = run.idle_after && motors_idle(u);
      if (t > t_fault + run.motors_stop_after_s + 1.0) break;  // 1 s powered off
    }
  }
  run.failure = rig.fc.last_failure();
  run.contact_speed_mps =
      rig.world.plant.contacts() > 0 ? rig.world.plant.max_contact_speed_mps() : kNaN;
  run.final_state = rig.state();
  run.descent_bad_times = rig.fc.descent().counters().bad_times;
  return run;
}

/// A plant with a payload (the nominal hover thrust is 2.4 % wrong: the
/// descent must get the observer's trimmed one), in hover for 3 s.
PlantOptions payload_plant() {
  PlantOptions p;
  p.external_force_nav_n = Eigen::Vector3d(0.0, 0.0, -0.8);
  return p;
}

void expect_emergency_landing(const EmergencyRun& run, FusionFailure expected, const char* tag) {
  SCOPED_TRACE(tag);
  ASSERT_TRUE(std::isfinite(run.detection_latency_s)) << "no emergency landing";
  EXPECT_LE(run.detection_latency_s, 0.5);
  ASSERT_TRUE(run.failure.has_value());
  EXPECT_EQ(*run.failure, expected) << fusion_failure_name(*run.failure);
  EXPECT_TRUE(run.finite_throughout);
  EXPECT_TRUE(run.level_throughout);
  EXPECT_GT(run.min_thrust, 0.0);  // never dropped while descending
  EXPECT_LT(run.max_thrust, 1.0);
  EXPECT_NEAR(run.descent_hover_fraction, run.true_hover_fraction, 0.01);
  EXPECT_TRUE(run.touched_down);
  EXPECT_TRUE(run.stopped_on_ground) << "motors stopped in the air";
  EXPECT_EQ(run.final_state, FlightState::kPoweredOff);
  EXPECT_TRUE(run.idle_after);
  ASSERT_TRUE(std::isfinite(run.contact_speed_mps)) << "never reached the ground";
  EXPECT_LE(run.contact_speed_mps, 1.0);
  EXPECT_GT(run.altitude_at_failure_m, 0.8);  // it was really in the air
  const std::string prefix = std::string("emergency_") + tag + "_";
  figure((prefix + "detection_latency_s").c_str(), run.detection_latency_s);
  figure((prefix + "contact_speed_mps").c_str(), run.contact_speed_mps);
  figure((prefix + "motors_stop_after_s").c_str(), run.motors_stop_after_s);
  figure((prefix + "descent_hover_fraction").c_str(), run.descent_hover_fraction);
  figure((prefix + "descent_bad_times").c_str(), static_cast<double>(run.descent_bad_times));
}

TEST(FlightControlEmergency, NonFiniteEstimateAirborneLandsLevelOnRawAltitude) {
  Rig rig(payload_plant(), Eigen::Vector3d::Zero(), 0.0, 11);
  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(3.0);
  const EmergencyRun run = fly_into(Fault::kNotFiniteEstimate, rig);
  expect_emergency_landing(run, FusionFailure::kNotFinite, "not_finite");
  EXPECT_LE(run.detection_latency_s, kPeriod_s);            // the cycle that sees it
  EXPECT_GT(rig.fc.descent().counters().samples_used, 0u);  // it flew on the barometer
}

TEST(FlightControlEmergency, FrozenFilterCycleAirborneLandsLevelOnRawAltitude) {
  Rig rig(payload_plant(), Eigen::Vector3d::Zero(), 0.0, 12);
  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(3.0);
  const EmergencyRun run = fly_into(Fault::kFrozenFilterCycle, rig);
  expect_emergency_landing(run, FusionFailure::kFusionSilent, "frozen_filter");
  EXPECT_GT(run.detection_latency_s, 0.15);  // the silence threshold, not earlier
}

TEST(FlightControlEmergency, AutopilotLinkLostWhileFlyingEmergencyLands) {
  Rig rig(payload_plant(), Eigen::Vector3d::Zero(), 0.0, 13);
  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(3.0);
  const EmergencyRun run = fly_into(Fault::kAutopilotLink, rig);
  expect_emergency_landing(run, FusionFailure::kAutopilotLost, "autopilot_link");
  EXPECT_LE(run.detection_latency_s, kPeriod_s);
}

TEST(FlightControlEmergency, AutopilotLinkLostOnTheGroundRefusesWithTheAutopilotReason) {
  // On the ground the state stays; motors on / take off are refused, and the
  // reason is the autopilot's (flight_state.hpp: kAutopilotNotReady), not the
  // fusion's, which is healthy. (Fails while FlightControl::supervise()
  // withdraws the fusion's readiness on any failure, kAutopilotLost included.)
  Rig rig;
  rig.run_for(0.2);
  ASSERT_EQ(rig.command(FlightCommand::kFinishPreparation), Refusal::kNone);
  rig.run_for(0.3);
  rig.world.faults.autopilot_link_lost = true;
  rig.run_for(0.3);
  EXPECT_EQ(rig.state(), FlightState::kPoweredOff);
  EXPECT_EQ(rig.command(FlightCommand::kMotorsOn), Refusal::kAutopilotNotReady);
  rig.world.faults.autopilot_link_lost = false;
  rig.run_for(0.1);
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOn), Refusal::kNone);
  rig.run_for(0.3);
  rig.world.faults.autopilot_link_lost = true;
  rig.run_for(0.3);
  EXPECT_EQ(rig.state(), FlightState::kLanded);
  EXPECT_TRUE(motors_idle(rig.command_sent));
  EXPECT_EQ(rig.command(FlightCommand::kTakeOff), Refusal::kAutopilotNotReady);
  rig.world.faults.autopilot_link_lost = false;
  rig.run_for(0.1);
  EXPECT_EQ(rig.command(FlightCommand::kTakeOff), Refusal::kNone);
}

TEST(FlightControlEmergency, LastFailureNamesTheFailureOfTheCurrentEmergency) {
  // Two flights in one life of the object: the first ends in an emergency
  // landing on a lost autopilot link, the second on a non-finite estimate.
  // (Fails while FlightControl::supervise() keeps the first failure forever.)
  Rig rig(payload_plant(), Eigen::Vector3d::Zero(), 0.0, 14);
  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(2.0);
  const EmergencyRun first = fly_into(Fault::kAutopilotLink, rig);
  ASSERT_EQ(first.final_state, FlightState::kPoweredOff);
  ASSERT_EQ(rig.fc.last_failure(), std::optional(FusionFailure::kAutopilotLost));
  // Re-armed after the (healthy) fusion re-initialized on the ground.
  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(2.0);
  const EmergencyRun second = fly_into(Fault::kNotFiniteEstimate, rig);
  EXPECT_EQ(second.final_state, FlightState::kPoweredOff);
  const Transition& t =
      rig.fc.machine().transitions().at(rig.fc.machine().transitions().size() - 2);
  EXPECT_EQ(t.to, FlightState::kEmergencyLanding);
  EXPECT_EQ(t.failure, FusionFailure::kNotFinite);  // the state machine knows
  EXPECT_EQ(rig.fc.last_failure(), std::optional(FusionFailure::kNotFinite))
      << "last_failure() still names the first flight's failure";
}

// ---------------------------------------------------------------------------
// Integrators (Paper 3 "Low level state machine": only with the loop closed).

TEST(FlightControlIntegrators, AttitudeIntegralHeldWhileLandedMovesWhenFlying) {
  Rig rig;
  rig.world.errors.roll_bias_rad = 0.04;  // the fusion's attitude is off ...
  rig.world.errors.a_bias_nav_mps2 = Eigen::Vector3d(0.2, -0.1, 0.1);  // ... and its acceleration
  rig.run_for(0.2);
  ASSERT_EQ(rig.command(FlightCommand::kFinishPreparation), Refusal::kNone);
  rig.run_for(0.5);
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOn), Refusal::kNone);
  bool zero_while_landed = true;
  for (int k = 0; k < 300; ++k) {
    rig.period();
    zero_while_landed = zero_while_landed &&
                        rig.fc.controller().attitude_integral_rad().isZero(0.0) &&
                        rig.fc.controller().disturbance_estimate_n().isZero(0.0);
  }
  EXPECT_TRUE(zero_while_landed);
  ASSERT_EQ(rig.command(FlightCommand::kTakeOff), Refusal::kNone);
  ASSERT_TRUE(rig.run_until([&] { return rig.state() == FlightState::kFlying; }, 15.0));
  rig.run_for(6.0);
  const Eigen::Vector2d flying = rig.fc.controller().attitude_integral_rad();
  figure("roll_integral_in_hover_rad", flying.x());
  EXPECT_GT(flying.norm(), 0.02);
  // It takes out the bias: commanded (sent minus integral) = estimated.
  EXPECT_NEAR(flying.x(), -0.04, 0.01);
  EXPECT_NEAR(rig.world.plant.roll_rad(), 0.0, 0.01);  // the vehicle is level

  ASSERT_TRUE(land(rig));
  const Eigen::Vector2d at_touchdown = rig.fc.controller().attitude_integral_rad();
  const Eigen::Vector3d h_at_touchdown = rig.fc.controller().disturbance_estimate_n();
  bool held_while_landed = true;
  for (int k = 0; k < 300; ++k) {
    rig.period();
    held_while_landed = held_while_landed &&
                        rig.fc.controller().attitude_integral_rad() == at_touchdown &&
                        rig.fc.controller().disturbance_estimate_n() == h_at_touchdown;
  }
  EXPECT_TRUE(held_while_landed);
  ASSERT_EQ(rig.command(FlightCommand::kMotorsOff), Refusal::kNone);
  rig.run_for(0.2);
  EXPECT_TRUE(rig.fc.controller().attitude_integral_rad().isZero(0.0));
}

// ---------------------------------------------------------------------------
// Bad input.

TEST(FlightControlInput, NonFinitePeriodDuringTouchdownDoesNotStallTheLanding) {
  // One step() with a NaN dt while the landing reference presses on the
  // ground: the command is the held one (finite), and the touchdown is still
  // detected after its dwell. (Fails while FlightControl::watch_touchdown()
  // adds dt_s unchecked: one NaN makes the dwell NaN for as long as the
  // touchdown condition holds, and the vehicle presses on the ground.)
  Rig rig;
  ASSERT_TRUE(arm_and_take_off(rig));
  rig.run_for(1.0);
  ASSERT_EQ(rig.command(FlightCommand::kLand), Refusal::kNone);
  const FlightControlOptions options{};
  ASSERT_TRUE(rig.run_until(
      [&] {
        return rig.world.plant.on_ground() &&
               rig.inputs.fusion.estimate.p_nav_m.z() - rig.fc.reference().p_nav_m.z() >
                   options.touchdown_press_m + 0.02;
      },
      20.0));
  ASSERT_EQ(rig.state(), FlightState::kLanding);
  const AttitudeThrustCommand held = rig.period(kNaN);
  EXPECT_TRUE(finite(held));
  EXPECT_TRUE(rig.run_until([&] { return rig.state() == FlightState::kLanded; }, 3.0))
      << "still " << flight_state_name(rig.state()) << " 3 s after the bad period";
}

// ---------------------------------------------------------------------------
// Real-time discipline.

TEST(FlightControlRealTime, NoAllocationInStepOverAWholeFlight) {
  Rig rig(payload_plant(), Eigen::Vector3d(0.1, 0.2, 0.0), 0.2, 21);
  rig.world.errors.sigma_p_m = 0.002;
  const std::array<Waypoint, 3> path{{
      {.p_nav_m = Eigen::Vector3d(1.0, 0.2, 1.0), .yaw_rad = 0.5, .mode = FlightModeId::kFast},
      {.p_nav_m = Eigen::Vector3d(1.0, 1.2, 1.3), .yaw_rad = -0.5},
      {.p_nav_m = Eigen::Vector3d(0.0, 0.0, 1.0), .yaw_rad = 0.0, .mode = FlightModeId::kAccurate},
  }};
  std::array<bool, kFlightStateCount> visited{};
  auto run_until = [&](FlightState s, double max_s) {
    for (int k = 0; k < std::lround(max_s / kPeriod_s) && rig.state() != s; ++k) {
      rig.period();
      visited[static_cast<std::size_t>(rig.state())] = true;
    }
    return rig.state() == s;
  };
  bool ok = true;
  std::size_t allocations = 0, deallocations = 0;
  {
    test::AllocationScope scope;
    for (int k = 0; k < 20; ++k) rig.period();
    ok = ok && rig.command(FlightCommand::kFinishPreparation) == Refusal::kNone;
    ok = ok && run_until(FlightState::kLanded, 0.3) == false;  // stays powered off
    ok = ok && rig.command(FlightCommand::kMotorsOn) == Refusal::kNone;
    for (int k = 0; k < 30; ++k) rig.period();
    ok = ok && rig.command(FlightCommand::kTakeOff) == Refusal::kNone;
    visited[static_cast<std::size_t>(rig.state())] = true;
    ok = ok && run_until(FlightState::kFlying, 15.0);
    ok = ok && rig.fly_path(path).accepted();
    for (int k = 0; k < 3000 && !rig.fc.path_complete(); ++k) rig.period();
    ok = ok && rig.fc.path_complete();
    ok = ok && rig.command(FlightCommand::kLand) == Refusal::kNone;
    ok = ok && run_until(FlightState::kLanded, 20.0);
    for (int k = 0; k < 30; ++k) rig.period();
    ok = ok && rig.command(FlightCommand::kTakeOff) == Refusal::kNone;
    ok = ok && run_until(FlightState::kFlying, 15.0);
    ok = ok && rig.command(FlightCommand::kEmergencyLand) == Refusal::kNone;
    visited[static_cast<std::size_t>(rig.state())] = true;
    ok = ok && run_until(FlightState::kPoweredOff, 40.0);
    allocations = scope.allocations();
    deallocations = scope.deallocations();
  }
  EXPECT_TRUE(ok);
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(deallocations, 0u);
  for (std::size_t s = 1; s < kFlightStateCount; ++s) {
    EXPECT_TRUE(visited[s]) << flight_state_name(static_cast<FlightState>(s));
  }
}

}  // namespace
}  // namespace navbox::control
