// What the RT threads of navbox-rt hand to the link thread for publication:
// plain fixed-size structs carried by SpscRings (the trigger thread hands
// estimation::TriggerEvent unchanged). No DDS types here, so RT code that
// fills them does not depend on Cyclone DDS.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "rt_core/estimation/rejection.hpp"

namespace navbox::link {

/// LR-INS state at t_ns with the diagonal of its error covariance.
struct StateEstimate {
  std::int64_t t_ns = 0;
  std::uint32_t reference_id = 0;  ///< navigation frame the state is expressed in (0: initial)
  Eigen::Vector3d p_nav_body_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_nav_body_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_nav_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_variance_m2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_variance_m2ps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_variance_rad2 = Eigen::Vector3d::Zero();
  std::uint32_t filter_size = 0;  ///< active error-state size
};

/// Simulation only: the true camera pose at the exposure of trigger (line, seq).
struct SimCameraPose {
  std::uint32_t line = 0;
  std::uint64_t seq = 0;
  std::int64_t t_ns = 0;
  Eigen::Vector3d p_nav_cam_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_nav_cam = Eigen::Quaterniond::Identity();  ///< rotates C vectors into N
};

inline constexpr std::size_t kHealthNameLength = 16;  ///< including the terminating NUL
inline constexpr std::size_t kMaxHealthThreads = 8;
inline constexpr std::size_t kMaxHealthQueues = 16;

struct ThreadHealth {
  std::array<char, kHealthNameLength> name{};
  double rate_hz = 0.0;
  std::uint64_t deadline_misses = 0;
  double exec_max_us = 0.0;
  double exec_p99_us = 0.0;
};

struct QueueHealth {
  std::array<char, kHealthNameLength> name{};
  std::uint32_t depth = 0;
  std::uint32_t capacity = 0;
  std::uint64_t drops = 0;
};

/// Health of the RT process at t_ns. The link thread appends its own
/// rejection counters when it publishes.
struct Health {
  std::int64_t t_ns = 0;
  std::array<ThreadHealth, kMaxHealthThreads> threads{};
  std::uint32_t thread_count = 0;
  std::array<QueueHealth, kMaxHealthQueues> queues{};
  std::uint32_t queue_count = 0;
  estimation::RejectionCounters filter_rejections{};
};

/// Copy a name into a fixed NUL-terminated field (truncated if too long).
inline void set_health_name(std::array<char, kHealthNameLength>& field, const char* name) {
  field.fill('\0');
  for (std::size_t i = 0; i + 1 < field.size() && name != nullptr && name[i] != '\0'; ++i) {
    field[i] = name[i];
  }
}

}  // namespace navbox::link
