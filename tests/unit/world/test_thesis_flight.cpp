// The Paper 3 §5.1 flight: flip, slow square, random fast flight.
#include <gtest/gtest.h>

#include <array>
#include <cstring>

#include "sim/world/gravity.hpp"
#include "sim/world/thesis_flight.hpp"
#include "world_test_util.hpp"

namespace navbox::sim {
namespace {

using test::angle_between;
using test::kRadToDeg;
using test::tilt_rad;

struct PhaseStats {
  double max_speed_mps = 0.0;
  double max_tilt_deg = 0.0;
  double max_f_g = 0.0;
  double max_horizontal_accel_g = 0.0;
  int ticks = 0;
};

struct FlightSummary {
  std::array<PhaseStats, 7> phase{};
  double roll_integral_rad = 0.0;      // ∫ω_x dt over the flip's roll ticks
  double roll_other_axes_radps = 0.0;  // max |ω_y|, |ω_z| during the roll
  Eigen::Quaterniond q_before_roll = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_after_roll = Eigen::Quaterniond::Identity();
  TruthState at_100s, at_250s, final_state;
  std::int64_t ticks = 0;
};

FlightSummary fly(std::uint64_t seed, double rate_hz) {
  ThesisFlight flight(seed, rate_hz);
  FlightSummary sum;
  bool in_roll = false;
  while (!flight.finished()) {
    const double t0 = flight.time_s();
    const Eigen::Quaterniond q0 = flight.state().q_nav_body;
    const TruthState& s = flight.step();
    ++sum.ticks;
    // Phase of the tick by its start (the flip's ticks by the manoeuvre's own schedule below).
    const auto ph = static_cast<std::size_t>(flight.phase(t0));
    PhaseStats& st = sum.phase[ph];
    st.max_speed_mps = std::max(st.max_speed_mps, s.v_nav_body_mps.norm());
    st.max_tilt_deg = std::max(st.max_tilt_deg, tilt_rad(s.q_nav_body) * kRadToDeg);
    st.max_f_g = std::max(st.max_f_g, s.f_body_mps2.norm() / kGravity_mps2);
    st.max_horizontal_accel_g =
        std::max(st.max_horizontal_accel_g, s.a_nav_body_mps2.head<2>().norm() / kGravity_mps2);
    ++st.ticks;
    // The roll: open-loop ticks with reduced thrust and a pure body-x rate.
    const bool roll_tick =
        t0 >= flight.options().flip_start_s && t0 < flight.options().square_start_s &&
        std::abs(s.f_body_mps2.z() - flight.options().flip.roll_thrust_mps2) < 1e-12;
    if (roll_tick) {
      if (!in_roll) sum.q_before_roll = q0;
      in_roll = true;
      sum.roll_integral_rad += s.omega_body_radps.x() * static_cast<double>(flight.dt_ns()) * 1e-9;
      sum.roll_other_axes_radps =
          std::max({sum.roll_other_axes_radps, std::abs(s.omega_body_radps.y()),
                    std::abs(s.omega_body_radps.z())});
      sum.q_after_roll = s.q_nav_body;
    }
    if (s.t_ns == 100'000'000'000) sum.at_100s = s;
    if (s.t_ns == 250'000'000'000) sum.at_250s = s;
  }
  sum.final_state = flight.state();
  return sum;
}

class ThesisFlightTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The Paper 3 rate (1 kHz) in optimized builds; 250 Hz in debug/sanitizer builds.
    summary_1khz_ = new FlightSummary(fly(42, test::kOptimizedBuild ? 1000.0 : 250.0));
    summary_180hz_ = new FlightSummary(fly(42, 180.0));
  }
  static void TearDownTestSuite() {
    delete summary_1khz_;
    delete summary_180hz_;
  }
  static const PhaseStats& phase(const FlightSummary& s, ThesisPhase p) {
    return s.phase[static_cast<std::size_t>(p)];
  }
  static FlightSummary* summary_1khz_;
  static FlightSummary* summary_180hz_;
};
FlightSummary* ThesisFlightTest::summary_1khz_ = nullptr;
FlightSummary* ThesisFlightTest::summary_180hz_ = nullptr;

TEST_F(ThesisFlightTest, LastsThreeHundredSeconds) {
  EXPECT_EQ(summary_1khz_->ticks, test::kOptimizedBuild ? 300'000 : 75'000);
  EXPECT_EQ(summary_1khz_->final_state.t_ns, 300'000'000'000);
  EXPECT_NEAR(static_cast<double>(summary_180hz_->final_state.t_ns) * 1e-9, 300.0, 0.006);
}

TEST_F(ThesisFlightTest, FlipReachesThreeG) {
  for (const FlightSummary* s : {summary_1khz_, summary_180hz_}) {
    EXPECT_GE(phase(*s, ThesisPhase::kFlipClimb).max_f_g, 2.5);
    EXPECT_LE(phase(*s, ThesisPhase::kFlipClimb).max_f_g, 3.2);
  }
}

TEST_F(ThesisFlightTest, FlipIsAFull360Roll) {
  for (const FlightSummary* s : {summary_1khz_, summary_180hz_}) {
    EXPECT_NEAR(s->roll_integral_rad, 2.0 * std::numbers::pi, 1e-9);
    EXPECT_EQ(s->roll_other_axes_radps, 0.0);
    EXPECT_GT(phase(*s, ThesisPhase::kFlipRoll).max_tilt_deg, 179.0);   // upside down on the way
    EXPECT_LT(angle_between(s->q_before_roll, s->q_after_roll), 1e-9);  // and back level
  }
}

TEST_F(ThesisFlightTest, HoversBeforeTheFlipAndRecoversBeforeTheSquare) {
  const PhaseStats& hover = phase(*summary_1khz_, ThesisPhase::kHover);
  EXPECT_GT(hover.ticks, 0);
  EXPECT_LT(hover.max_speed_mps, 0.1);
  EXPECT_LT(hover.max_tilt_deg, 1.0);
  EXPECT_LT(phase(*summary_1khz_, ThesisPhase::kTakeoff).max_speed_mps, 0.6);
}

TEST_F(ThesisFlightTest, SquareIsSlow) {
  for (const FlightSummary* s : {summary_1khz_, summary_180hz_}) {
    const PhaseStats& sq = phase(*s, ThesisPhase::kSquare);
    EXPECT_LE(sq.max_speed_mps, 0.6);
    EXPECT_GE(sq.max_speed_mps, 0.3);
    EXPECT_LT(sq.max_tilt_deg, 5.0);
  }
  EXPECT_NEAR(summary_1khz_->at_100s.p_nav_body_m.z(), 2.0, 0.05);
}

TEST_F(ThesisFlightTest, RandomPartIsFastButBounded) {
  for (const FlightSummary* s : {summary_1khz_, summary_180hz_}) {
    const PhaseStats& rf = phase(*s, ThesisPhase::kRandomFast);
    EXPECT_LE(rf.max_speed_mps, 4.2);
    EXPECT_LE(rf.max_tilt_deg, 50.0);
    EXPECT_GE(rf.max_speed_mps, 3.0);
    EXPECT_GE(rf.max_tilt_deg, 35.0);
    EXPECT_GE(rf.max_horizontal_accel_g, 0.7);
    EXPECT_LE(rf.max_horizontal_accel_g, 1.2);
  }
}

TEST(ThesisFlight, RandomPartBoundedForManySeeds) {
  const std::uint64_t seeds = test::kOptimizedBuild ? 6 : 1;
  for (std::uint64_t seed = 100; seed < 100 + seeds; ++seed) {
    ThesisFlight flight(seed, 200.0);
    double vmax = 0.0, tilt_max = 0.0;
    while (!flight.finished()) {
      const TruthState& s = flight.step();
      if (flight.time_s() < 150.0) continue;
      vmax = std::max(vmax, s.v_nav_body_mps.norm());
      tilt_max = std::max(tilt_max, tilt_rad(s.q_nav_body) * kRadToDeg);
    }
    EXPECT_LE(vmax, 4.2) << seed;
    EXPECT_GE(vmax, 3.0) << seed;
    EXPECT_LE(tilt_max, 50.0) << seed;
    EXPECT_GE(tilt_max, 35.0) << seed;
  }
}

TEST(ThesisFlight, DeterministicGivenSeed) {
  ThesisFlight a(5, 200.0), b(5, 200.0), c(6, 200.0);
  while (a.time_s() < 152.0) {
    a.step();
    b.step();
    c.step();
  }
  EXPECT_EQ(a.state().p_nav_body_m, b.state().p_nav_body_m);
  EXPECT_EQ(a.state().q_nav_body.coeffs(), b.state().q_nav_body.coeffs());
  EXPECT_GT((a.state().p_nav_body_m - c.state().p_nav_body_m).norm(), 1e-3);  // random part differs
}

TEST(ThesisFlight, PhaseNames) {
  ThesisFlight f(1, 1000.0);
  EXPECT_STREQ(f.phase_name(0.5), "takeoff");
  EXPECT_STREQ(f.phase_name(11.0), "hover");
  EXPECT_STREQ(f.phase_name(12.1), "flip_climb");
  EXPECT_STREQ(f.phase_name(12.5), "flip_roll");
  EXPECT_STREQ(f.phase_name(14.0), "flip_recovery");
  EXPECT_STREQ(f.phase_name(100.0), "square");
  EXPECT_STREQ(f.phase_name(200.0), "random_fast");
  EXPECT_DOUBLE_EQ(f.duration_s(), 300.0);
}

TEST(ThesisFlight, StartsAtRestOnTheGround) {
  ThesisFlight f(1, 1000.0);
  EXPECT_EQ(f.state().p_nav_body_m, Eigen::Vector3d::Zero());
  EXPECT_NEAR(f.state().f_body_mps2.z(), kGravity_mps2, 1e-12);
  const TruthState& s = f.step();
  EXPECT_NEAR(s.f_body_mps2.z(), kGravity_mps2, 1e-6);
  EXPECT_LT(s.v_nav_body_mps.norm(), 1e-9);
}

}  // namespace
}  // namespace navbox::sim
