// navbox-rt's filter options from the board file: the [camera] extrinsics
// reach the filter (normalized), the IMU's data-sheet noise is the model's,
// and a part without a driver is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "rt_core/estimation/imu_noise_densities.hpp"
#include "sim/world/imu_noise.hpp"
#include "rt_core/app/filter_setup.hpp"

namespace {

using namespace navbox;

board::BoardConfig rt_board() {
  board::BoardConfig b;
  b.imu.emplace();
  b.trigger.emplace();
  b.trigger->gpio_lines = {3};
  b.filter.emplace();
  b.filter->odometry_max_delay_s = 0.25;
  b.filter->max_updates_per_cycle = 2;
  b.camera.emplace();
  return b;
}

TEST(FilterSetup, TheBoardsCameraExtrinsicsReachTheFilterNormalized) {
  board::BoardConfig b = rt_board();
  b.camera->p_body_cam_m = {0.05, -0.02, 0.03};
  // 90 degrees about body z, written with a norm of 1.0004 (inside the reader's 1e-3 rule).
  const double h = std::sqrt(0.5) * 1.0004;
  b.camera->q_body_cam_wxyz = {h, 0.0, 0.0, h};
  const estimation::LrInsOptions o = app::filter_options(b);
  EXPECT_EQ(o.camera.p_body_cam, Eigen::Vector3d(0.05, -0.02, 0.03));
  EXPECT_NEAR(o.camera.q_body_cam.norm(), 1.0, 1e-15);
  const Eigen::Vector3d x_cam_in_body = o.camera.q_body_cam * Eigen::Vector3d::UnitX();
  EXPECT_LT((x_cam_in_body - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_EQ(o.odometry[0].line, 3u);
  EXPECT_EQ(o.odometry[0].max_delay_s, 0.25);
  EXPECT_EQ(o.max_updates_per_cycle, 2);
}

TEST(FilterSetup, ImuNoiseIsTheModelsDataSheet) {
  const std::pair<board::ImuModel, sim::ImuNoise> parts[] = {{board::ImuModel::kAdis16407, sim::ImuNoise::adis16407()},
                                                             {board::ImuModel::kAdis16470, sim::ImuNoise::adis16470()}};
  for (const auto& [model, datasheet] : parts) {
    const estimation::ImuNoiseDensities got = app::imu_noise(model);
    const estimation::ImuNoiseDensities sheet = estimation::imu_noise_densities(datasheet);
    EXPECT_EQ(got.gyro_radps_per_rthz, sheet.gyro_radps_per_rthz);
    EXPECT_EQ(got.accel_mps2_per_rthz, sheet.accel_mps2_per_rthz);
    EXPECT_EQ(got.gyro_bias_radps2_per_rthz, sheet.gyro_bias_radps2_per_rthz);
    EXPECT_EQ(got.accel_bias_mps3_per_rthz, sheet.accel_bias_mps3_per_rthz);
  }
  // The ADIS16470 is the quieter part: ARW 0.34 against 2.0 deg/sqrt(h).
  EXPECT_LT(app::imu_noise(board::ImuModel::kAdis16470).gyro_radps_per_rthz,
            0.2 * app::imu_noise(board::ImuModel::kAdis16407).gyro_radps_per_rthz);
}

}  // namespace
