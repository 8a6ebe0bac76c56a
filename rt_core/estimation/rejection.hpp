// Why the LR-INS refused an input. Every refusal is counted and leaves the
// filter unchanged.
#pragma once

#include <array>
#include <cstdint>

namespace navbox::estimation {

enum class Rejection : std::uint8_t {
  kNonFiniteImu,
  kImuOutOfRange,          ///< beyond what any supported IMU can report: a corrupted sample
  kNonFiniteMeasurement,
  kCovarianceNotSpd,       ///< measurement covariance not symmetric positive definite
  kUnknownTrigger,         ///< trigger id never seen on that line
  kExpiredTrigger,         ///< trigger id seen, its clone already marginalized
  kDuplicateTrigger,       ///< trigger id (or an older one) already captured
  kMeasurementTooOld,      ///< older than every clone held
  kTimeBackwards,          ///< IMU or trigger time not after the previous one
  kTriggerTooLate,         ///< trigger inside an interval already predicted
  kCloneCapacityFull,      ///< no clone slot free and none may be evicted
  kGateOutlier,            ///< Mahalanobis gate
  kQueueFull,              ///< input queue full; the input is dropped
  kUnknownSensor,          ///< odometry sensor index not configured
  kUnknownPrf,             ///< switch into a PRF the filter does not hold
  kBaroFrameUnreferenced,  ///< barometer after a switch: its height datum is lost
  kNotInitialized,
  kNumericalFailure,
  kCount
};

inline constexpr const char* rejection_name(Rejection r) {
  constexpr std::array<const char*, std::size_t(Rejection::kCount)> names = {
      "non_finite_imu",         "imu_out_of_range",       "non_finite_measurement",
      "covariance_not_spd",     "unknown_trigger",        "expired_trigger",        "duplicate_trigger",
      "measurement_too_old",    "time_backwards",         "trigger_too_late",
      "clone_capacity_full",    "gate_outlier",           "queue_full",
      "unknown_sensor",         "unknown_prf",            "baro_frame_unreferenced",
      "not_initialized",        "numerical_failure"};
  return names[std::size_t(r)];
}

struct RejectionCounters {
  std::array<std::uint64_t, std::size_t(Rejection::kCount)> count{};
  void add(Rejection r) { ++count[std::size_t(r)]; }
  [[nodiscard]] std::uint64_t operator[](Rejection r) const { return count[std::size_t(r)]; }
  [[nodiscard]] std::uint64_t total() const {
    std::uint64_t t = 0;
    for (auto c : count) t += c;
    return t;
  }
};

}  // namespace navbox::estimation
