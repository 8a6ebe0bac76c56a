// The inputs of the LR-INS: what the drivers (IMU, trigger capture; their
// samples are hal vocabulary) and the companion (visual odometry, landmark
// detector) hand to the filter. Plain
// fixed-size structs: they cross the SPSC queues of the RT process unchanged.
// All values are in SI units and double precision; the filter converts to its
// own scalar type. Times are nanoseconds of the shared monotonic time base.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "hal/interfaces/imu_sample.hpp"
#include "hal/interfaces/trigger_event.hpp"

namespace navbox::estimation {

using ImuSample = hal::ImuSample;
using TriggerEvent = hal::TriggerEvent;

/// Barometric height above the height datum of the initial navigation frame.
struct BaroSample {
  std::int64_t t_ns = 0;
  double height_m = 0.0;
  double sigma_m = 0.0;
};

/// Keyframe delta pose (Paper 3 eq. 44): pose of camera C2 (image at trigger
/// seq_end) in camera C1 (keyframe image at trigger seq_start), with its
/// 6x6 covariance (position, then rotation-vector error in C1), and the trigger
/// ids of the keyframes the odometry still holds after this measurement.
struct DeltaPose {
  static constexpr int kMaxKeyframes = 8;
  std::uint32_t sensor = 0;        ///< odometry sensor index (several may run)
  std::uint32_t line = 0;          ///< trigger line both images were taken on
  std::uint64_t seq_start = 0;
  std::uint64_t seq_end = 0;
  Eigen::Vector3d p_c1_c2 = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_c1_c2 = Eigen::Quaterniond::Identity();  ///< rotates C2 vectors into C1
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
  std::array<std::uint64_t, kMaxKeyframes> keyframes{};
  int keyframe_count = 0;
};

/// 6-D landmark (potential reference frame, PRF) observation in the camera
/// frame at the trigger of the image it was detected in (Paper 4 eqs. 16, 18).
/// Noise: position additive in C; orientation a rotation-vector error in C.
struct PrfObservation {
  std::uint32_t landmark = 0;
  std::uint32_t line = 0;
  std::uint64_t seq = 0;
  Eigen::Vector3d p_cam_prf = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_cam_prf = Eigen::Quaterniond::Identity();  ///< rotates PRF vectors into C
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
};

/// Static camera-to-IMU calibration (p_BC^B, q_B^C of Paper 3 eq. 47).
struct CameraExtrinsics {
  Eigen::Vector3d p_body_cam = Eigen::Vector3d::Zero();                 ///< camera origin in B
  Eigen::Quaterniond q_body_cam = Eigen::Quaterniond::Identity();        ///< rotates C vectors into B
};

}  // namespace navbox::estimation
