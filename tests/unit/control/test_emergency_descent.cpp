// The emergency descent (Paper 2 §2.2) against a vertical point mass: mass
// 1.7 kg, thrust = fraction * 2 m g through a 30 ms first-order motor lag,
// linear drag, a hard ground at z = 0, and a seeded 25 Hz barometer of
// sigma 0.3 m. Monte Carlo: from a hover at 1-3 m, touchdown at <= 1 m/s true
// vertical speed every time, motors stopped on the ground (never in the air)
// in bounded time. Plus the behaviour on bad input, without altitude, from
// the ground, and no allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>

#include "rt_core/control/emergency_descent.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::control {
namespace {

constexpr double kControlPeriod_s = 0.01;
constexpr int kPhysicsSteps = 10;  // 1 kHz physics
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Vertical point mass: m z'' = u_motor * 2 m g - m g - c z', u_motor a
/// first-order lag of the commanded fraction; the ground carries it at z = 0.
class VerticalPointMass {
 public:
  VerticalPointMass(double z0_m, double drag_n_per_mps, double motor_tau_s = 0.03)
      : z_m_(z0_m), drag_(drag_n_per_mps), tau_s_(motor_tau_s), on_ground_(z0_m <= 0.0) {}

  void step(double thrust_fraction, double t_s, double dt_s) {
    u_ += (thrust_fraction - u_) * (1.0 - std::exp(-dt_s / tau_s_));
    const double a =
        (u_ * params_.max_thrust_n - params_.mass_kg * kGravity_mps2 - drag_ * v_mps_) /
        params_.mass_kg;
    if (on_ground_ && a <= 0.0) {
      v_mps_ = 0.0;
      return;
    }
    on_ground_ = false;
    v_mps_ += a * dt_s;
    z_m_ += v_mps_ * dt_s;
    if (z_m_ <= 0.0) {
      if (!contact_speed_mps_) {
        contact_speed_mps_ = -v_mps_;
        contact_t_s_ = t_s;
      }
      z_m_ = 0.0;
      v_mps_ = 0.0;
      on_ground_ = true;
    }
  }
  [[nodiscard]] double z_m() const { return z_m_; }
  [[nodiscard]] double v_mps() const { return v_mps_; }
  [[nodiscard]] bool on_ground() const { return on_ground_; }
  [[nodiscard]] std::optional<double> contact_speed_mps() const { return contact_speed_mps_; }
  [[nodiscard]] double contact_t_s() const { return contact_t_s_; }
  [[nodiscard]] static double hover_fraction() { return VehicleParameters{}.hover_fraction(); }

 private:
  VehicleParameters params_{};  // 1.7 kg, 2 m g
  double z_m_;
  double v_mps_ = 0.0;
  double u_ = VehicleParameters{}.hover_fraction();  // hovering
  double drag_;
  double tau_s_;
  bool on_ground_;
  std::optional<double> contact_speed_mps_;
  double contact_t_s_ = kNaN;
};

/// 25 Hz barometer, sigma 0.3 m, random phase; a sample is delivered at the
/// first control cycle at or after its time, with the altitude of its time.
class Barometer {
 public:
  explicit Barometer(std::mt19937_64& rng, double sigma_m = 0.3, double period_s = 0.04)
      : rng_(rng),
        noise_(0.0, sigma_m),
        period_s_(period_s),
        next_s_(std::uniform_real_distribution<double>(0.0, period_s)(rng)) {}
  /// Called at each physics step; keeps the sample due in this step.
  void sense(double t_s, double z_m) {
    if (t_s >= next_s_) {
      pending_ = z_m + noise_(rng_);
      next_s_ += period_s_;
    }
  }
  std::optional<double> take() {
    std::optional<double> s = pending_;
    pending_.reset();
    return s;
  }

 private:
  std::mt19937_64& rng_;
  std::normal_distribution<double> noise_;
  double period_s_;
  double next_s_;
  std::optional<double> pending_;
};

struct Landing {
  std::optional<double> contact_speed_mps;
  double contact_t_s = kNaN;
  double touchdown_t_s = kNaN;      ///< when the descent stopped the motors
  bool stopped_in_the_air = false;  ///< touched_down() while z > 0
  double max_descent_speed_mps = 0.0;
  bool commands_level = true;  ///< roll = pitch = yaw rate = 0, thrust in [0, 1]
};

Landing fly(EmergencyDescent& descent, VerticalPointMass& mass, Barometer& baro,
            double hover_assumed, double altitude_estimate_m, double t_end_s) {
  Landing out;
  descent.start(0.0, hover_assumed, altitude_estimate_m, 0.0);
  AttitudeThrustCommand cmd = descent.last_command();
  double t = 0.0;
  for (int k = 1; t < t_end_s; ++k) {
    for (int i = 0; i < kPhysicsSteps; ++i) {
      const double tp = t + (i + 1) * kControlPeriod_s / kPhysicsSteps;
      mass.step(cmd.thrust_fraction, tp, kControlPeriod_s / kPhysicsSteps);
      baro.sense(tp, mass.z_m());
      out.max_descent_speed_mps = std::max(out.max_descent_speed_mps, -mass.v_mps());
    }
    t = k * kControlPeriod_s;
    cmd = descent.update(t, baro.take());
    out.commands_level = out.commands_level && cmd.roll_rad == 0.0 && cmd.pitch_rad == 0.0 &&
                         cmd.yaw_rate_radps == 0.0 && cmd.thrust_fraction >= 0.0 &&
                         cmd.thrust_fraction <= 1.0 && std::isfinite(cmd.thrust_fraction);
    if (descent.touched_down()) {
      out.touchdown_t_s = t;
      out.stopped_in_the_air = !mass.on_ground();
      break;
    }
  }
  out.contact_speed_mps = mass.contact_speed_mps();
  out.contact_t_s = mass.contact_t_s();
  return out;
}

TEST(EmergencyDescentMonteCarlo, TouchdownBelowOneMeterPerSecondFromOneToThreeMeters) {
  double worst = 0.0, sum = 0.0, worst_delay = 0.0, worst_total = 0.0;
  int runs = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    for (const bool ground_known : {true, false}) {
      std::mt19937_64 rng(seed * 7919 + (ground_known ? 1 : 0));
      std::uniform_real_distribution<double> u01(0.0, 1.0);
      const double h0 = 1.0 + 2.0 * u01(rng);
      const double hover_error = -0.03 + 0.06 * u01(rng);  // +-3 % (header's tolerance)
      const double drag = 0.1 + 0.5 * u01(rng);            // N per m/s
      const double estimate_error = std::normal_distribution<double>(0.0, 0.1)(rng);
      EmergencyDescentOptions options;
      options.ground_altitude_m = ground_known ? 0.0 : kNaN;
      EmergencyDescent descent(options);
      VerticalPointMass mass(h0, drag);
      Barometer baro(rng);
      const Landing l =
          fly(descent, mass, baro, VerticalPointMass::hover_fraction() * (1.0 + hover_error),
              h0 + estimate_error, 60.0);
      SCOPED_TRACE(::testing::Message()
                   << "seed " << seed << " ground_known " << ground_known << " h0 " << h0
                   << " hover_error " << hover_error << " drag " << drag);
      ASSERT_TRUE(l.contact_speed_mps.has_value()) << "never reached the ground";
      EXPECT_LE(*l.contact_speed_mps, 1.0);
      ASSERT_TRUE(std::isfinite(l.touchdown_t_s)) << "touchdown never detected";
      EXPECT_FALSE(l.stopped_in_the_air);
      EXPECT_GE(l.touchdown_t_s, l.contact_t_s);
      EXPECT_LE(l.touchdown_t_s - l.contact_t_s, 15.0);  // motors stop in bounded time
      EXPECT_LE(l.touchdown_t_s, 25.0);
      EXPECT_TRUE(l.commands_level);
      EXPECT_EQ(descent.counters().samples_rejected, 0U);
      worst = std::max(worst, *l.contact_speed_mps);
      worst_delay = std::max(worst_delay, l.touchdown_t_s - l.contact_t_s);
      worst_total = std::max(worst_total, l.touchdown_t_s);
      sum += *l.contact_speed_mps;
      ++runs;
    }
  }
  std::printf(
      "emergency descent, %d runs: touchdown speed mean %.3f m/s, worst %.3f m/s; "
      "motors stopped at most %.2f s after contact, %.2f s after the start\n",
      runs, sum / runs, worst, worst_delay, worst_total);
}

TEST(EmergencyDescentMonteCarlo, HoverThrustAtTheEdgeOfItsToleranceNeverStopsInTheAir) {
  // +3 %: the vehicle climbs first and the controller turns it round (an apex
  // with low thrust and a flat altitude); -3 %: it sinks before the
  // alpha-beta sees it.
  for (const double hover_error : {0.03, -0.03}) {
    for (std::uint64_t seed = 100; seed < 120; ++seed) {
      std::mt19937_64 rng(seed);
      const double h0 = 1.0 + 2.0 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      EmergencyDescent descent;
      VerticalPointMass mass(h0, 0.3);
      Barometer baro(rng);
      const Landing l = fly(descent, mass, baro,
                            VerticalPointMass::hover_fraction() * (1.0 + hover_error), h0, 60.0);
      SCOPED_TRACE(::testing::Message() << "seed " << seed << " hover_error " << hover_error);
      EXPECT_FALSE(l.stopped_in_the_air);
      ASSERT_TRUE(l.contact_speed_mps.has_value());
      EXPECT_LE(*l.contact_speed_mps, 1.0);
      EXPECT_TRUE(std::isfinite(l.touchdown_t_s));
    }
  }
}

TEST(EmergencyDescent, FromTheGroundStopsTheMotorsWithoutLiftingOff) {
  // Emergency during a take-off before lift-off: the descent is never seen,
  // the thrust-low criterion stops the motors.
  std::mt19937_64 rng(3);
  EmergencyDescent descent;
  VerticalPointMass mass(0.0, 0.3);
  Barometer baro(rng);
  double max_z = 0.0;
  descent.start(0.0, VerticalPointMass::hover_fraction(), 0.0, 0.0);
  AttitudeThrustCommand cmd = descent.last_command();
  double t = 0.0;
  for (int k = 1; k <= 3000 && !descent.touched_down(); ++k) {
    for (int i = 0; i < kPhysicsSteps; ++i) {
      const double tp = t + (i + 1) * kControlPeriod_s / kPhysicsSteps;
      mass.step(cmd.thrust_fraction, tp, kControlPeriod_s / kPhysicsSteps);
      baro.sense(tp, mass.z_m());
      max_z = std::max(max_z, mass.z_m());
    }
    t = k * kControlPeriod_s;
    cmd = descent.update(t, baro.take());
  }
  ASSERT_TRUE(descent.touched_down());
  EXPECT_LT(descent.touchdown_t_s(), 15.0);
  EXPECT_LT(max_z, 0.05);  // it never took off
  EXPECT_DOUBLE_EQ(descent.update(t + 0.01, 0.0).thrust_fraction, 0.0);
}

/// Descends a noiseless altitude ramp for `seconds`; returns the last command.
AttitudeThrustCommand descend_ramp(EmergencyDescent& d, double& t, double seconds, double& z) {
  AttitudeThrustCommand cmd{};
  const int steps = static_cast<int>(std::lround(seconds / kControlPeriod_s));
  for (int k = 0; k < steps; ++k) {
    t += kControlPeriod_s;
    z -= 0.3 * kControlPeriod_s;
    const bool sample = (std::lround(t / kControlPeriod_s) % 4) == 0;
    cmd = d.update(t, sample ? std::optional<double>(z) : std::nullopt);
  }
  return cmd;
}

TEST(EmergencyDescent, AltitudeLostHoldsTheTrimmedThrustAndRecovers) {
  EmergencyDescent d;
  d.start(0.0, 0.5, 3.0, 0.0);
  double t = 0.0, z = 3.0;
  (void)descend_ramp(d, t, 4.0, z);
  ASSERT_EQ(d.phase(), EmergencyDescentPhase::kDescending);
  // No samples: lost after altitude_timeout_s (0.5 s) + one cycle.
  int lost_after = -1;
  double trim_at_loss = kNaN;
  AttitudeThrustCommand cmd{};
  for (int k = 1; k <= 100; ++k) {
    cmd = d.update(t += kControlPeriod_s, std::nullopt);
    if (lost_after < 0 && d.phase() == EmergencyDescentPhase::kAltitudeLost) {
      lost_after = k;
      trim_at_loss = d.trim_fraction();
    }
  }
  EXPECT_GE(lost_after, 50);
  EXPECT_LE(lost_after, 52);
  // The trimmed thrust of the descent so far, frozen.
  EXPECT_DOUBLE_EQ(d.trim_fraction(), trim_at_loss);
  EXPECT_NEAR(cmd.thrust_fraction, 0.5 + trim_at_loss, 1e-12);
  EXPECT_FALSE(d.touched_down());
  EXPECT_GE(d.counters().altitude_lost_cycles, 49U);
  // Samples again: back to the descent.
  z -= 0.3;
  (void)descend_ramp(d, t, 0.1, z);
  EXPECT_EQ(d.phase(), EmergencyDescentPhase::kDescending);
}

TEST(EmergencyDescent, WithoutAltitudeSeedItHoldsHoverUntilTheFirstSample) {
  EmergencyDescent d;
  d.start(0.0, 0.55, kNaN);
  EXPECT_EQ(d.phase(), EmergencyDescentPhase::kAltitudeLost);
  AttitudeThrustCommand cmd = d.update(0.01, std::nullopt);
  EXPECT_DOUBLE_EQ(cmd.thrust_fraction, 0.55);
  cmd = d.update(0.02, 2.0);
  EXPECT_EQ(d.phase(), EmergencyDescentPhase::kDescending);
  EXPECT_DOUBLE_EQ(d.altitude_m(), 2.0);
}

TEST(EmergencyDescent, BadInputHasDefinedResults) {
  EmergencyDescent d;
  // Before start: thrust 0, counted.
  EXPECT_DOUBLE_EQ(d.update(1.0, 1.0).thrust_fraction, 0.0);
  EXPECT_EQ(d.counters().updates_inactive, 1U);
  // Invalid hover thrust: the nominal one.
  d.start(0.0, kNaN, 2.0);
  EXPECT_DOUBLE_EQ(d.hover_thrust_fraction(), 0.5);
  EXPECT_EQ(d.counters().invalid_hover_inputs, 1U);
  d.start(0.0, 1.5, 2.0);
  EXPECT_DOUBLE_EQ(d.hover_thrust_fraction(), 0.5);
  EXPECT_EQ(d.counters().invalid_hover_inputs, 2U);
  // NaN / Inf samples are ignored and counted.
  const AttitudeThrustCommand a = d.update(0.01, kNaN);
  const AttitudeThrustCommand b = d.update(0.02, std::numeric_limits<double>::infinity());
  EXPECT_EQ(d.counters().samples_rejected, 2U);
  EXPECT_TRUE(std::isfinite(a.thrust_fraction));
  EXPECT_TRUE(std::isfinite(b.thrust_fraction));
  EXPECT_DOUBLE_EQ(d.altitude_m(), 2.0);
  // Non-increasing or non-finite times return the last command, unchanged.
  const AttitudeThrustCommand last = d.update(0.03, 2.0);
  EXPECT_DOUBLE_EQ(d.update(0.03, 1.0).thrust_fraction, last.thrust_fraction);
  EXPECT_DOUBLE_EQ(d.update(0.02, 1.0).thrust_fraction, last.thrust_fraction);
  EXPECT_DOUBLE_EQ(d.update(kNaN, 1.0).thrust_fraction, last.thrust_fraction);
  EXPECT_EQ(d.counters().bad_times, 3U);
  EXPECT_DOUBLE_EQ(d.altitude_m(), d.filter().altitude_m());
}

TEST(EmergencyDescent, ThrustStaysInsideItsBoundsAgainstWildSamples) {
  EmergencyDescent d;
  d.start(0.0, 0.5, 2.0);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> wild(-100.0, 100.0);
  for (int k = 1; k <= 2000; ++k) {
    const AttitudeThrustCommand c =
        d.update(k * kControlPeriod_s, k % 4 == 0 ? std::optional(wild(rng)) : std::nullopt);
    if (d.touched_down()) break;
    ASSERT_GE(c.thrust_fraction, 0.25 - 1e-12);  // min_thrust_ratio * hover
    ASSERT_LE(c.thrust_fraction, 0.75 + 1e-12);  // max_thrust_ratio * hover
    ASSERT_LE(std::abs(d.trim_fraction()), 0.15 + 1e-12);
  }
}

TEST(EmergencyDescent, ReferenceRampsInAndSlowsNearAKnownGround) {
  EmergencyDescent d;
  d.start(0.0, 0.5, 3.0, 0.0);
  double t = 0.0, z = 3.0;
  (void)descend_ramp(d, t, 1.5, z);
  EXPECT_NEAR(d.reference_velocity_mps(), -0.35 * 0.5, 1e-9);  // half way up the 3 s ramp
  (void)descend_ramp(d, t, 2.0, z);
  EXPECT_NEAR(d.reference_velocity_mps(), -0.35, 1e-9);
  (void)descend_ramp(d, t, 5.0, z);  // z now 0.45 m: within 0.8 m of the ground
  EXPECT_LT(d.altitude_m(), 0.8);
  EXPECT_NEAR(d.reference_velocity_mps(), -0.3, 1e-9);
}

TEST(EmergencyDescentNoAlloc, UpdateDoesNotAllocate) {
  EmergencyDescent d;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::array<double, 4000> samples{};  // a descent at 0.35 m/s from 20 m, noisy
  for (std::size_t k = 0; k < samples.size(); ++k)
    samples[k] = 20.0 - 0.0035 * (k + 1) + noise(rng);
  std::size_t allocations = 0;
  {
    executive::AllocationScope scope;
    d.start(0.0, 0.5, 20.0);
    for (int k = 1; k <= 4000; ++k) {
      (void)d.update(k * kControlPeriod_s,
                     k % 4 == 0 ? std::optional<double>(samples[static_cast<std::size_t>(k - 1)])
                                : std::nullopt);
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_TRUE(d.active());
  EXPECT_EQ(d.counters().samples_used, 1000U);
}

}  // namespace
}  // namespace navbox::control
