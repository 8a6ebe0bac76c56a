// The one call the imu thread makes on its IMU, whichever part the board
// names (drivers/adis164xx: ADIS16400/16405/16407; drivers/adis16470).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/interfaces/imu_sample.hpp"

namespace navbox::drivers {

/// One rejection reason of a driver and how often it happened.
struct ImuRejectionCount {
  const char* reason;  ///< e.g. "stale"
  std::uint64_t count;
};
inline constexpr std::size_t kMaxImuRejectionReasons = 16;

class ImuDriver {
 public:
  virtual ~ImuDriver() = default;
  /// One sample, read and validated by the driver's rules (each rejection
  /// counted by the driver). true: `out` holds it (out.t_ns = t_ns, the
  /// data-ready edge or the imu thread's wake time) and `pressure_mbar` the
  /// part's barometer (0 for a part without one). RT-safe: no allocation, no
  /// lock, no exception.
  virtual bool read_imu(std::int64_t t_ns, hal::ImuSample& out, double& pressure_mbar) = 0;
  /// The part, e.g. "ADIS16470"; "IMU" before a successful probe.
  [[nodiscard]] virtual const char* part_name() const = 0;
  /// The rejections so far, one entry per reason the driver has (at most
  /// kMaxImuRejectionReasons, into out); returns how many it wrote. Not RT:
  /// read them after the imu thread has stopped.
  virtual std::size_t rejection_counts(std::span<ImuRejectionCount> out) const = 0;
};

}  // namespace navbox::drivers
