// The V4L2 controls of a camera: exposure (V4L2_CID_EXPOSURE_ABSOLUTE, in
// units of 100 us, with V4L2_CID_EXPOSURE_AUTO set to manual where the
// device has it), gain (V4L2_CID_GAIN, device steps) and an optional
// external-trigger control. The trigger control is private to a driver
// (mainline mt9v032 has none; vendor MT9V034 drivers add one), so its id and
// value come from the board file; without one the sensor runs as its driver
// sets it up. Range handling is pure; the ioctls go through V4l2Syscalls.
#pragma once

#include <cstdint>

#include "hal/interfaces/status.hpp"
#include "hal/linux/v4l2/v4l2_syscalls.hpp"

namespace navbox::hal::linux_port {

struct V4l2ControlRange {
  bool present = false;  ///< the device has the control and it is enabled
  std::int32_t minimum = 0;
  std::int32_t maximum = 0;
  std::int32_t step = 1;
};

/// value moved into [minimum, maximum] onto the nearest step from minimum.
[[nodiscard]] std::int32_t clamp_to_range(std::int64_t value, const V4l2ControlRange& range);

/// V4L2_CID_EXPOSURE_ABSOLUTE counts 100 us; rounded to the nearest unit.
[[nodiscard]] std::int64_t exposure_ns_to_v4l2_units(std::int64_t exposure_ns);
[[nodiscard]] std::int64_t v4l2_units_to_exposure_ns(std::int64_t units);

/// VIDIOC_QUERYCTRL: range.present false (and success) when the device lacks
/// the control or has it disabled.
Status query_control(V4l2Syscalls& sys, int fd, std::uint32_t id, V4l2ControlRange& range);

/// VIDIOC_S_CTRL then VIDIOC_G_CTRL: `applied` is what the device holds.
Status set_control(V4l2Syscalls& sys, int fd, std::uint32_t id, std::int32_t value, std::int32_t& applied);

}  // namespace navbox::hal::linux_port
