// The reference generator (Paper 3 §4.5, Fig. 11; Paper 2 §2.2 flight modes):
// the speed law's values, velocity and acceleration bounds of the filtered
// reference, a reference that waits for a vehicle that does not follow, the
// waypoint dwell, flight modes per segment, hold/landing, invariance under a
// reference switch, path refusals and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "rt_core/control/reference_generator.hpp"

namespace navbox::control {
namespace {

constexpr double kDt = 0.01;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

EstimateSample at(const Eigen::Vector3d& p) {
  EstimateSample e;
  e.p_nav_m = p;
  return e;
}

std::string scientific(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

/// Peak of the impulse response of lambda^M/(s+lambda)^M (at t = (M-1)/lambda).
double impulse_peak(int m, double lambda) {
  double f = 1.0;
  for (int k = 2; k < m; ++k) f *= k;
  return lambda * std::pow(m - 1.0, m - 1.0) * std::exp(-(m - 1.0)) / f;
}

struct Extremes {
  double max_speed = 0.0, max_vertical_speed = 0.0, max_accel = 0.0, max_jump_v = 0.0;
};

/// A vehicle that follows the reference perfectly (estimate = last output).
Extremes follow(ReferenceGenerator& g, int periods) {
  Extremes x;
  Eigen::Vector3d v_prev = g.last_output().v_nav_mps;
  for (int k = 0; k < periods; ++k) {
    const ReferenceSample r = g.update(at(g.last_output().p_nav_m), kDt);
    x.max_speed = std::max(x.max_speed, r.v_nav_mps.norm());
    x.max_vertical_speed = std::max(x.max_vertical_speed, std::abs(r.v_nav_mps.z()));
    x.max_accel = std::max(x.max_accel, r.a_nav_mps2.norm());
    x.max_jump_v = std::max(x.max_jump_v, (r.v_nav_mps - v_prev).norm());
    v_prev = r.v_nav_mps;
  }
  return x;
}

TEST(ReferenceSpeedLaw, ValuesOfTheQuadraticLaw) {
  const double r = 0.8, v = 1.5;
  EXPECT_EQ(interpolation_speed_mps(0.0, r, v), v);
  EXPECT_DOUBLE_EQ(interpolation_speed_mps(0.5 * r, r, v), 0.25 * v);
  EXPECT_DOUBLE_EQ(interpolation_speed_mps(0.25 * r, r, v), 0.5625 * v);
  EXPECT_EQ(interpolation_speed_mps(r, r, v), 0.0);
  EXPECT_EQ(interpolation_speed_mps(2.0 * r, r, v), 0.0);  // (1 - 2)^2 = 1 would be wrong
  EXPECT_EQ(interpolation_speed_mps(kNan, r, v), 0.0);
  // Vertical limit: a 45 deg climb at 1 m/s with 0.4 m/s vertical.
  const Eigen::Vector3d d = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  EXPECT_NEAR(vertical_limited_speed_mps(1.0, d, 0.4), 0.4 * std::sqrt(2.0), 1e-15);
  EXPECT_EQ(vertical_limited_speed_mps(1.0, Eigen::Vector3d::UnitX(), 0.4), 1.0);
}

TEST(ReferenceGenerator, VelocityAndAccelerationBoundedOnAStepPath) {
  ReferenceGenerator g;
  ASSERT_TRUE(g.reset_to(Eigen::Vector3d(1.0, 1.0, 1.0), 0.0));
  const Waypoint wp[] = {{Eigen::Vector3d(11.0, 1.0, 1.0), 0.0, FlightModeId::kFast}};
  ASSERT_EQ(g.set_path(wp), PathRefusal::kNone);
  const FlightMode& fast = g.modes()[FlightModeId::kFast];
  const Extremes x = follow(g, 2000);
  RecordProperty("max_speed_mps", std::to_string(x.max_speed));
  RecordProperty("max_accel_mps2", std::to_string(x.max_accel));
  EXPECT_LE(x.max_speed, fast.max_speed_mps * (1.0 + 1e-12));
  EXPECT_GT(x.max_speed, 0.999 * fast.max_speed_mps);  // it does reach v_max
  // |a| <= v_max * peak of the impulse response (the speed steps once up, once down).
  const double a_bound = fast.max_speed_mps * impulse_peak(4, fast.bandwidth_radps);
  EXPECT_LE(x.max_accel, a_bound * (1.0 + 1e-9));
  EXPECT_GT(x.max_accel, 0.95 * a_bound);
  EXPECT_TRUE(g.path_complete());
  EXPECT_LT((g.last_output().p_nav_m - wp[0].p_nav_m).norm(), 1e-6);
}

TEST(ReferenceGenerator, CornersAndClimbsKeepTheLimits) {
  ReferenceGenerator g;
  g.reset_to(Eigen::Vector3d::Zero(), 0.0);
  const Waypoint wp[] = {{Eigen::Vector3d(4.0, 0.0, 0.0), 0.0, FlightModeId::kFast},
                         {Eigen::Vector3d(4.0, 4.0, 3.0), 0.0, FlightModeId::kFast},
                         {Eigen::Vector3d(0.0, 4.0, 3.0), 0.0, FlightModeId::kFast},
                         {Eigen::Vector3d(0.0, 0.0, 0.0), 0.0, FlightModeId::kFast}};
  ASSERT_EQ(g.set_path(wp), PathRefusal::kNone);
  const FlightMode& fast = g.modes()[FlightModeId::kFast];
  const Extremes x = follow(g, 4000);
  EXPECT_TRUE(g.path_complete());
  EXPECT_LE(x.max_speed, fast.max_speed_mps * (1.0 + 1e-12));
  EXPECT_LE(x.max_vertical_speed, fast.max_vertical_speed_mps * (1.0 + 1e-12));
  EXPECT_GT(x.max_vertical_speed, 0.99 * fast.max_vertical_speed_mps);
  EXPECT_EQ(g.counters().waypoints_reached, 4u);
}

TEST(ReferenceGenerator, ReferenceWaitsForAVehicleThatDoesNotFollow) {
  ReferenceGenerator g;
  g.reset_to(Eigen::Vector3d::Zero(), 0.0);
  const Waypoint wp[] = {{Eigen::Vector3d(10.0, 0.0, 0.0), 0.0, FlightModeId::kCareful}};
  g.set_path(wp);
  const FlightMode& careful = g.modes()[FlightModeId::kCareful];
  const EstimateSample stuck = at(Eigen::Vector3d::Zero());
  for (int k = 0; k < 2000; ++k) g.update(stuck, kDt);
  const Eigen::Vector3d held_point = g.interpolation_point_nav_m();
  const Eigen::Vector3d held_ref = g.last_output().p_nav_m;
  for (int k = 0; k < 1000; ++k) g.update(stuck, kDt);
  EXPECT_EQ(g.interpolation_speed_mps(), 0.0);
  EXPECT_EQ(g.interpolation_point_nav_m(), held_point);
  EXPECT_LT((g.last_output().p_nav_m - held_ref).norm(), 1e-6);
  EXPECT_GE(g.last_output().p_nav_m.norm(), careful.tracking_radius_m);
  // Beyond R by at most the filter's lag at full speed (M / lambda * v_max).
  EXPECT_LT(held_point.norm(),
            careful.tracking_radius_m + 4.0 / careful.bandwidth_radps * careful.max_speed_mps);
  EXPECT_LT((g.last_output().p_nav_m - held_point).norm(), 1e-6);
  EXPECT_FALSE(g.path_complete());
  // The vehicle catches up: the reference goes on and the path completes.
  follow(g, 4000);
  EXPECT_TRUE(g.path_complete());
}

TEST(ReferenceGenerator, SpeedFollowsTheTrackingError) {
  ReferenceGenerator g;
  g.reset_to(Eigen::Vector3d::Zero(), 0.0);
  const Waypoint wp[] = {{Eigen::Vector3d(10.0, 0.0, 0.0), 0.0, FlightModeId::kFast}};
  g.set_path(wp);
  const FlightMode& fast = g.modes()[FlightModeId::kFast];
  follow(g, 300);
  // Vehicle half of R behind the reference: a quarter of v_max.
  const Eigen::Vector3d behind =
      g.last_output().p_nav_m - Eigen::Vector3d(0.5 * fast.tracking_radius_m, 0.0, 0.0);
  g.update(at(behind), kDt);
  EXPECT_NEAR(g.interpolation_speed_mps(), 0.25 * fast.max_speed_mps, 1e-12);
}

TEST(ReferenceGenerator, WaypointReachedOnlyAfterTheDwell) {
  ReferenceGenerator g;
  g.reset_to(Eigen::Vector3d::Zero(), 0.0);
  const Waypoint wp[] = {{Eigen::Vector3d(0.5, 0.0, 0.0), 0.0, FlightModeId::kCareful},
                         {Eigen::Vector3d(1.0, 0.0, 0.0), 0.0, FlightModeId::kCareful}};
  g.set_path(wp);
  const FlightMode& careful = g.modes()[FlightModeId::kCareful];
  const int dwell_periods = int(std::lround(careful.dwell_s / kDt));
  ASSERT_GT(dwell_periods, 5);
  const EstimateSample inside =
      at(Eigen::Vector3d(0.5 + 0.9 * careful.waypoint_radius_m, 0.0, 0.0));
  const EstimateSample outside =
      at(Eigen::Vector3d(0.5 + 1.1 * careful.waypoint_radius_m, 0.0, 0.0));
  // Inside for less than the dwell, out once, inside again for less: not reached.
  for (int k = 0; k < dwell_periods; ++k) g.update(inside, kDt);
  g.update(outside, kDt);
  for (int k = 0; k < dwell_periods; ++k) g.update(inside, kDt);
  EXPECT_EQ(g.current_waypoint(), 0u);
  EXPECT_FALSE(g.target_reached());
  // One more period inside: dwell_periods * dt since the first sample inside.
  g.update(inside, kDt);
  EXPECT_EQ(g.current_waypoint(), 1u);
  EXPECT_EQ(g.counters().waypoints_reached, 1u);
  // The next segment starts from the interpolation point.
  EXPECT_FALSE(g.path_complete());
}

TEST(ReferenceGenerator, FlightModesChangePerSegment) {
  ReferenceGenerator g;
  g.reset_to(Eigen::Vector3d::Zero(), 0.0);
  const Waypoint wp[] = {{Eigen::Vector3d(6.0, 0.0, 0.0), 0.0, FlightModeId::kFast},
                         {Eigen::Vector3d(6.0, 1.0, 0.0), 0.0, FlightModeId::kAccurate},
                         {Eigen::Vector3d(6.0, 1.0, 4.0), 0.0, FlightModeId::kCareful}};
  ASSERT_EQ(g.set_path(wp), PathRefusal::kNone);
  const FlightModeTable& modes = g.modes();
  std::array<double, 3> max_speed{};
  double max_jump_v = 0.0, max_jump_a = 0.0;
  ReferenceSample prev = g.last_output();
  int switches = 0;
  FlightModeId mode = g.active_mode();
  for (int k = 0; k < 6000 && !g.path_complete(); ++k) {
    const ReferenceSample r = g.update(at(g.last_output().p_nav_m), kDt);
    if (g.active_mode() != mode) {
      ++switches;
      mode = g.active_mode();
      EXPECT_EQ(g.position_filter().bandwidth_radps(), modes[mode].bandwidth_radps);
    }
    const std::size_t i = g.current_waypoint();
    EXPECT_EQ(g.active_mode(), wp[i].mode);
    max_speed[i] = std::max(max_speed[i], r.v_nav_mps.norm());
    max_jump_v = std::max(max_jump_v, (r.v_nav_mps - prev.v_nav_mps).norm());
    max_jump_a = std::max(max_jump_a, (r.a_nav_mps2 - prev.a_nav_mps2).norm());
    prev = r;
  }
  EXPECT_TRUE(g.path_complete());
  EXPECT_EQ(switches, 2);
  // Each segment at its own mode's speed: fast, then accurate, then careful.
  EXPECT_GT(max_speed[0], 0.99 * modes[FlightModeId::kFast].max_speed_mps);
  EXPECT_LE(max_speed[1], modes[FlightModeId::kFast].max_speed_mps);  // decelerating from fast
  EXPECT_LE(max_speed[2], modes[FlightModeId::kCareful].max_vertical_speed_mps * (1.0 + 1e-12));
  EXPECT_GT(max_speed[2], 0.99 * modes[FlightModeId::kCareful].max_vertical_speed_mps);
  // Smooth through the switches: no jump in velocity or acceleration.
  EXPECT_LT(max_jump_v, 0.02);
  EXPECT_LT(max_jump_a, 0.05);
}

TEST(ReferenceGenerator, AccurateModeFliesSlowerThanFast) {
  auto duration_s = [](FlightModeId mode) {
    ReferenceGenerator g;
    g.reset_to(Eigen::Vector3d::Zero(), 0.0);
    const Waypoint wp[] = {{Eigen::Vector3d(2.0, 0.0, 0.0), 0.0, mode}};
    g.set_path(wp);
    int k = 0;
    for (; k < 100000 && !g.path_complete(); ++k) g.update(at(g.last_output().p_nav_m), kDt);
    return k * kDt;
  };
  const double fast = duration_s(FlightModeId::kFast);
  const double careful = duration_s(FlightModeId::kCareful);
  const double accurate = duration_s(FlightModeId::kAccurate);
  EXPECT_LT(fast, careful);
  EXPECT_LT(careful, accurate);
}

TEST(ReferenceGenerator, YawTurnsTheShortWayAtTheModesRate) {
  ReferenceGenerator g;
  g.reset_to(Eigen::Vector3d::Zero(), 3.0);
  const Waypoint wp[] = {{Eigen::Vector3d(0.0, 0.0, 0.0), -3.0, FlightModeId::kCareful}};
  g.set_path(wp);
  double prev = g.last_output().yaw_rad;
  double max_rate = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const double yaw = g.update(at(Eigen::Vector3d::Zero()), kDt).yaw_rad;
    const double rate = wrap_pi(yaw - prev) / kDt;
    EXPECT_GE(rate, -1e-9);  // 3 -> -3 through pi: increasing, 0.28 rad
    max_rate = std::max(max_rate, rate);
    prev = yaw;
  }
  EXPECT_NEAR(wrap_pi(g.last_output().yaw_rad + 3.0), 0.0, 1e-6);
  EXPECT_LE(max_rate, g.modes()[FlightModeId::kCareful].max_yaw_rate_radps * (1.0 + 1e-9));
}

TEST(ReferenceGenerator, HoldThenLandAtLimitedVerticalSpeed) {
  ReferenceGenerator g;
  const Eigen::Vector3d ground(2.0, -1.0, 0.0);
  g.reset_to(ground, 0.5);
  EXPECT_EQ(g.last_output().v_nav_mps.norm(), 0.0);
  ASSERT_TRUE(g.hold(ground + Eigen::Vector3d(0.0, 0.0, 1.0), 0.5));  // take-off target
  EXPECT_EQ(g.activity(), ReferenceActivity::kHold);
  Extremes x = follow(g, 2000);
  EXPECT_TRUE(g.target_reached());
  EXPECT_LE(x.max_vertical_speed, g.modes()[FlightModeId::kCareful].max_vertical_speed_mps + 1e-12);
  EXPECT_LT((g.last_output().p_nav_m - (ground + Eigen::Vector3d::UnitZ())).norm(), 1e-6);

  ASSERT_TRUE(g.land_at(ground - Eigen::Vector3d(0.0, 0.0, 0.3), 0.25));
  EXPECT_EQ(g.activity(), ReferenceActivity::kLanding);
  // The vehicle descends with the reference until it sits on the ground.
  double max_vz = 0.0;
  for (int k = 0; k < 3000; ++k) {
    Eigen::Vector3d p = g.last_output().p_nav_m;
    p.z() = std::max(p.z(), ground.z());
    const ReferenceSample r = g.update(at(p), kDt);
    max_vz = std::max(max_vz, std::abs(r.v_nav_mps.z()));
  }
  EXPECT_LE(max_vz, 0.25 * (1.0 + 1e-12));
  EXPECT_GT(max_vz, 0.24);
  EXPECT_NEAR(g.last_output().yaw_rad, 0.5, 1e-9);  // yaw kept
  // The point went below the ground, at most down to the ground point.
  EXPECT_LT(g.interpolation_point_nav_m().z(), ground.z());
  EXPECT_GE(g.interpolation_point_nav_m().z(), ground.z() - 0.3);
}

TEST(ReferenceGenerator, ResetToPutsEverythingAtRest) {
  ReferenceGenerator g;
  g.reset_to(Eigen::Vector3d::Zero(), 0.0);
  const Waypoint wp[] = {{Eigen::Vector3d(5.0, 0.0, 0.0), 1.0, FlightModeId::kFast}};
  g.set_path(wp);
  follow(g, 200);
  ASSERT_GT(g.last_output().v_nav_mps.norm(), 0.5);
  ASSERT_TRUE(g.reset_to(Eigen::Vector3d(-3.0, 2.0, 0.1), -1.0));
  EXPECT_EQ(g.activity(), ReferenceActivity::kHold);
  EXPECT_EQ(g.path_size(), 0u);
  EXPECT_EQ(g.active_mode(), FlightModeId::kCareful);
  for (int k = 0; k < 100; ++k) {
    const ReferenceSample r = g.update(at(Eigen::Vector3d(-3.0, 2.0, 0.1)), kDt);
    ASSERT_EQ(r.p_nav_m, Eigen::Vector3d(-3.0, 2.0, 0.1));
    ASSERT_EQ(r.v_nav_mps.norm(), 0.0);
    ASSERT_EQ(r.a_nav_mps2.norm(), 0.0);
    ASSERT_EQ(r.yaw_rad, -1.0);
  }
}

TEST(ReferenceGenerator, FrameChangeKeepsThePhysicalTrajectory) {
  // Generator b switches to a frame rotated by 0.9 rad about z and shifted,
  // in the middle of a segment, while turning; its estimates come in the new
  // frame. Its outputs must be a's outputs transformed.
  ReferenceGenerator a, b;
  a.reset_to(Eigen::Vector3d(0.5, 0.0, 1.0), 2.8);
  b.reset_to(Eigen::Vector3d(0.5, 0.0, 1.0), 2.8);
  const Waypoint wp[] = {{Eigen::Vector3d(5.0, 0.0, 1.0), -2.9, FlightModeId::kFast},
                         {Eigen::Vector3d(5.0, 4.0, 2.0), 1.0, FlightModeId::kAccurate},
                         {Eigen::Vector3d(0.0, 4.0, 1.0), 0.0, FlightModeId::kCareful}};
  a.set_path(wp);
  b.set_path(wp);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d p_ref(3.0, -2.0, 0.5);
  auto lagging = [](const ReferenceSample& s) {  // a vehicle 3 cm behind in x
    return at(s.p_nav_m - Eigen::Vector3d(0.03, 0.0, 0.0));
  };
  for (int k = 0; k < 150; ++k) {
    a.update(lagging(a.last_output()), kDt);
    b.update(lagging(b.last_output()), kDt);
  }
  ASSERT_GT(a.last_output().v_nav_mps.norm(), 0.5);  // moving
  ASSERT_TRUE(b.change_frame(r, p_ref));
  double worst_p = 0.0, worst_v = 0.0, worst_a = 0.0, worst_yaw = 0.0;
  auto compare = [&] {
    const ReferenceSample& ra = a.last_output();
    const ReferenceSample& rb = b.last_output();
    worst_p = std::max(worst_p, (rb.p_nav_m - r.transpose() * (ra.p_nav_m - p_ref)).norm());
    worst_v = std::max(worst_v, (rb.v_nav_mps - r.transpose() * ra.v_nav_mps).norm());
    worst_a = std::max(worst_a, (rb.a_nav_mps2 - r.transpose() * ra.a_nav_mps2).norm());
    worst_yaw = std::max(worst_yaw, std::abs(wrap_pi(rb.yaw_rad - (ra.yaw_rad - 0.9))));
  };
  compare();
  std::size_t reached_a = 0, reached_b = 0;
  for (int k = 0; k < 6000; ++k) {
    const EstimateSample ea = lagging(a.last_output());
    a.update(ea, kDt);
    b.update(at(r.transpose() * (ea.p_nav_m - p_ref)), kDt);
    compare();
    reached_a = a.current_waypoint();
    reached_b = b.current_waypoint();
    ASSERT_EQ(reached_a, reached_b) << "period " << k;
  }
  RecordProperty("worst_position_difference_m", scientific(worst_p));
  RecordProperty("worst_yaw_difference_rad", scientific(worst_yaw));
  EXPECT_TRUE(a.path_complete());
  EXPECT_TRUE(b.path_complete());
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_a, 1e-9);
  EXPECT_LT(worst_yaw, 1e-9);
  // The stored waypoints moved too.
  EXPECT_LT((b.waypoint(2).p_nav_m - r.transpose() * (wp[2].p_nav_m - p_ref)).norm(), 1e-12);

  // A switch that tilts the frame is refused, nothing changes.
  const ReferenceSample before = b.last_output();
  EXPECT_FALSE(b.change_frame(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                              Eigen::Vector3d::Zero()));
  EXPECT_FALSE(b.change_frame(Eigen::Matrix3d::Identity(), Eigen::Vector3d(kNan, 0.0, 0.0)));
  EXPECT_EQ(b.last_output().p_nav_m, before.p_nav_m);
  EXPECT_EQ(b.counters().refused_commands, 2u);
}

TEST(ReferenceGenerator, PathRefusals) {
  ReferenceGenerator g;
  g.reset_to(Eigen::Vector3d::Zero(), 0.0);
  ASSERT_TRUE(g.hold(Eigen::Vector3d(0.0, 0.0, 1.0), 0.0));
  std::vector<Waypoint> path(ReferenceGenerator::kMaxWaypoints + 1);
  for (std::size_t i = 0; i < path.size(); ++i)
    path[i].p_nav_m = Eigen::Vector3d(0.1 * i, 0.0, 1.0);

  EXPECT_EQ(g.set_path({}), PathRefusal::kEmpty);
  EXPECT_EQ(g.set_path(path), PathRefusal::kTooLong);
  std::vector<Waypoint> bad(path.begin(), path.begin() + 3);
  bad[1].p_nav_m.y() = kNan;
  EXPECT_EQ(g.set_path(bad), PathRefusal::kNotFinite);
  bad[1].p_nav_m.y() = 0.0;
  bad[2].yaw_rad = std::numeric_limits<double>::infinity();
  EXPECT_EQ(g.set_path(bad), PathRefusal::kNotFinite);
  bad[2].yaw_rad = 0.0;
  bad[0].mode = static_cast<FlightModeId>(7);
  EXPECT_EQ(g.set_path(bad), PathRefusal::kUnknownMode);
  // Nothing changed.
  EXPECT_EQ(g.activity(), ReferenceActivity::kHold);
  EXPECT_EQ(g.target_nav_m(), Eigen::Vector3d(0.0, 0.0, 1.0));
  EXPECT_EQ(g.counters().refused_paths, 5u);
  // Exactly the capacity is accepted.
  path.pop_back();
  EXPECT_EQ(g.set_path(path), PathRefusal::kNone);
  EXPECT_EQ(g.path_size(), ReferenceGenerator::kMaxWaypoints);
  EXPECT_EQ(g.activity(), ReferenceActivity::kPath);
  // Commands with bad numbers are refused too.
  EXPECT_FALSE(g.hold(Eigen::Vector3d(kNan, 0.0, 0.0), 0.0));
  EXPECT_FALSE(g.land_at(Eigen::Vector3d::Zero(), -1.0));
  EXPECT_FALSE(g.reset_to(Eigen::Vector3d::Zero(), kNan));
  EXPECT_EQ(g.activity(), ReferenceActivity::kPath);
}

TEST(ReferenceGenerator, BadEstimateOrPeriodKeepsThePreviousOutput) {
  ReferenceGenerator g;
  g.reset_to(Eigen::Vector3d::Zero(), 0.0);
  const Waypoint wp[] = {{Eigen::Vector3d(5.0, 0.0, 0.0), 0.0, FlightModeId::kFast}};
  g.set_path(wp);
  follow(g, 100);
  const ReferenceSample before = g.last_output();
  const Eigen::Vector3d point = g.interpolation_point_nav_m();
  ReferenceSample r = g.update(at(Eigen::Vector3d(kNan, 0.0, 0.0)), kDt);
  EXPECT_EQ(r.p_nav_m, before.p_nav_m);
  EXPECT_EQ(r.v_nav_mps, before.v_nav_mps);
  r = g.update(at(before.p_nav_m), 0.0);
  r = g.update(at(before.p_nav_m), -kDt);
  r = g.update(at(before.p_nav_m), kNan);
  EXPECT_EQ(r.p_nav_m, before.p_nav_m);
  EXPECT_EQ(g.interpolation_point_nav_m(), point);
  EXPECT_EQ(g.counters().rejected_updates, 4u);
}

TEST(ReferenceGenerator, InvalidModeTableIsRefused) {
  FlightModeTable t;
  t[FlightModeId::kAccurate].bandwidth_radps = 0.0;
  ReferenceGenerator g(t);
  EXPECT_TRUE(g.modes_refused());
  EXPECT_EQ(g.modes()[FlightModeId::kAccurate].bandwidth_radps,
            FlightModeTable{}[FlightModeId::kAccurate].bandwidth_radps);
  EXPECT_FALSE(ReferenceGenerator().modes_refused());
}

}  // namespace
}  // namespace navbox::control
