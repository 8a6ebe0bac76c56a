#include "rt_core/app/filter_setup.hpp"

#include "drivers/adis16470/adis16470_noise.hpp"
#include "drivers/adis164xx/adis16407_noise.hpp"
#include "rt_core/estimation/imu_noise_densities.hpp"

namespace navbox::app {
namespace {

/// The board's camera extrinsics; the quaternion (unit to 1e-3, the board
/// reader's rule) is normalized.
estimation::CameraExtrinsics camera_extrinsics(const board::CameraConfig& c) {
  estimation::CameraExtrinsics e;
  e.p_body_cam = Eigen::Vector3d(c.p_body_cam_m[0], c.p_body_cam_m[1], c.p_body_cam_m[2]);
  const auto& q = c.q_body_cam_wxyz;
  e.q_body_cam = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  return e;
}

}  // namespace

drivers::ImuNoise imu_datasheet_noise(board::ImuModel model) {
  return model == board::ImuModel::kAdis16470 ? drivers::adis16470_noise() : drivers::adis16407_noise();
}

estimation::ImuNoiseDensities imu_noise(board::ImuModel model) {
  return estimation::imu_noise_densities(imu_datasheet_noise(model));
}

estimation::LrInsOptions filter_options(const board::BoardConfig& b) {
  estimation::LrInsOptions o;
  o.imu = imu_noise(b.imu->model);
  o.camera = camera_extrinsics(*b.camera);
  o.odometry[0].line = b.trigger->gpio_lines.front();
  o.odometry[0].max_delay_s = b.filter->odometry_max_delay_s;
  o.max_updates_per_cycle = b.filter->max_updates_per_cycle;
  o.gravity_enabled = true;
  return o;
}

}  // namespace navbox::app
