// Force -> roll, pitch, thrust (force_to_attitude.hpp) against the
// autopilot's Z-Y-X convention of control_types.hpp: the round trip
// rotation_zyx(roll, pitch, yaw) e_z |f| == f is exact, the tilt limit keeps
// the lean direction, the yaw-rotation check accepts only rotations about z.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "rt_core/control/force_to_attitude.hpp"

namespace navbox::control {
namespace {

TEST(ControllerForceToAttitude, RoundTripOverRandomForcesAndYaws) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    // All directions, including downward forces and pure horizontals.
    Eigen::Vector3d f(40.0 * u(rng), 40.0 * u(rng), 40.0 * u(rng));
    if (i % 97 == 0) f.z() = 0.0;
    const double yaw = std::numbers::pi * u(rng);
    const AttitudeFromForce a = attitude_from_force(f, yaw);
    const Eigen::Vector3d back =
        a.thrust_n * (rotation_zyx({a.roll_rad, a.pitch_rad, yaw}) * Eigen::Vector3d::UnitZ());
    worst = std::max(worst, (back - f).norm() / f.norm());
    ASSERT_LE(std::abs(a.roll_rad), 0.5 * std::numbers::pi + 1e-15);
    // And the angles read back by euler_zyx from the rotation (|pitch| < pi/2 here).
    if (f.z() > 0.0) {
      const EulerZyx e = euler_zyx(rotation_zyx({a.roll_rad, a.pitch_rad, yaw}));
      ASSERT_NEAR(e.roll_rad, a.roll_rad, 1e-9);
      ASSERT_NEAR(e.pitch_rad, a.pitch_rad, 1e-9);
      ASSERT_NEAR(wrap_pi(e.yaw_rad - yaw), 0.0, 1e-9);
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(ControllerForceToAttitude, SignsFollowTheConvention) {
  // Positive pitch tilts the thrust toward +x of the yaw frame, positive roll
  // toward -y of it (control_types.hpp).
  const double yaw = 0.5 * std::numbers::pi;  // yaw frame x = N y, yaw frame y = N -x
  const AttitudeFromForce toward_north_y = attitude_from_force({0.0, 1.0, 10.0}, yaw);
  EXPECT_GT(toward_north_y.pitch_rad, 0.0);
  EXPECT_NEAR(toward_north_y.roll_rad, 0.0, 1e-15);
  const AttitudeFromForce toward_north_x = attitude_from_force({1.0, 0.0, 10.0}, yaw);
  EXPECT_GT(toward_north_x.roll_rad, 0.0);  // N +x is yaw-frame -y
  EXPECT_NEAR(toward_north_x.pitch_rad, 0.0, 1e-15);
  const AttitudeFromForce level = attitude_from_force({0.0, 0.0, 16.7}, 1.0);
  EXPECT_EQ(level.roll_rad, 0.0);
  EXPECT_EQ(level.pitch_rad, 0.0);
  EXPECT_DOUBLE_EQ(level.thrust_n, 16.7);
  const AttitudeFromForce none = attitude_from_force(Eigen::Vector3d::Zero(), 1.0);
  EXPECT_EQ(none.thrust_n, 0.0);
  EXPECT_EQ(none.roll_rad, 0.0);
}

TEST(ControllerForceToAttitude, TiltLimitKeepsTheLeanDirection) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  const double max_tilt = 0.4;
  int limited = 0;
  for (int i = 0; i < 5000; ++i) {
    double roll = u(rng), pitch = u(rng);
    const Eigen::Vector3d before = thrust_axis_yaw_frame(roll, pitch);
    const bool was_limited = limit_tilt(roll, pitch, max_tilt);
    const Eigen::Vector3d after = thrust_axis_yaw_frame(roll, pitch);
    if (was_limited) {
      ++limited;
      EXPECT_NEAR(tilt_of(roll, pitch), max_tilt, 1e-12);
      // Same horizontal direction.
      EXPECT_NEAR(before.x() * after.y() - before.y() * after.x(), 0.0, 1e-12);
      EXPECT_GT(before.x() * after.x() + before.y() * after.y(), 0.0);
    } else {
      EXPECT_LE(tilt_of(roll, pitch), max_tilt + 1e-12);
      EXPECT_EQ(before, after);
    }
  }
  EXPECT_GT(limited, 1000);
}

TEST(ControllerForceToAttitude, YawRotationCheck) {
  EXPECT_TRUE(is_yaw_rotation(Eigen::Matrix3d::Identity()));
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(-2.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(is_yaw_rotation(rz));
  EXPECT_NEAR(yaw_of_rotation(rz), -2.5, 1e-15);
  EXPECT_FALSE(
      is_yaw_rotation(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY()).toRotationMatrix()));
  EXPECT_FALSE(is_yaw_rotation(2.0 * rz));
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(0, 0) = -1.0;
  EXPECT_FALSE(is_yaw_rotation(mirror));
  Eigen::Matrix3d nan = rz;
  nan(0, 1) = std::nan("");
  EXPECT_FALSE(is_yaw_rotation(nan));
}

}  // namespace
}  // namespace navbox::control
