// V4L2 controls: see v4l2_controls.hpp.
#include "hal/linux/v4l2/v4l2_controls.hpp"

#include <linux/videodev2.h>

#include <algorithm>
#include <cerrno>

namespace navbox::hal::linux_port {

std::int32_t clamp_to_range(std::int64_t value, const V4l2ControlRange& range) {
  const std::int64_t lo = range.minimum;
  const std::int64_t hi = std::max<std::int64_t>(range.maximum, lo);
  const std::int64_t step = range.step > 0 ? range.step : 1;
  const std::int64_t v = std::clamp(value, lo, hi);
  std::int64_t snapped = lo + ((v - lo) + step / 2) / step * step;
  if (snapped > hi) snapped -= step;
  return static_cast<std::int32_t>(snapped);
}

std::int64_t exposure_ns_to_v4l2_units(std::int64_t exposure_ns) {
  constexpr std::int64_t kUnitNs = 100'000;
  return exposure_ns <= 0 ? 0 : (exposure_ns + kUnitNs / 2) / kUnitNs;
}

std::int64_t v4l2_units_to_exposure_ns(std::int64_t units) { return units * 100'000; }

Status query_control(V4l2Syscalls& sys, int fd, std::uint32_t id, V4l2ControlRange& range) {
  v4l2_queryctrl q{};
  q.id = id;
  range = {};
  const int err = sys.ioctl(fd, VIDIOC_QUERYCTRL, &q);
  if (err == EINVAL) return Status::success();
  if (err != 0) return Status::failure(Errc::kIo, "v4l2 QUERYCTRL", err);
  if ((q.flags & V4L2_CTRL_FLAG_DISABLED) != 0) return Status::success();
  range.present = true;
  range.minimum = q.minimum;
  range.maximum = q.maximum;
  range.step = q.step > 0 ? q.step : 1;
  return Status::success();
}

Status set_control(V4l2Syscalls& sys, int fd, std::uint32_t id, std::int32_t value, std::int32_t& applied) {
  v4l2_control c{};
  c.id = id;
  c.value = value;
  if (const int err = sys.ioctl(fd, VIDIOC_S_CTRL, &c); err != 0) {
    return Status::failure(err == EINVAL || err == ERANGE ? Errc::kInvalidArgument : Errc::kIo,
                           "v4l2 S_CTRL", err);
  }
  c.value = 0;
  if (const int err = sys.ioctl(fd, VIDIOC_G_CTRL, &c); err != 0) {
    return Status::failure(Errc::kIo, "v4l2 G_CTRL", err);
  }
  applied = c.value;
  return Status::success();
}

}  // namespace navbox::hal::linux_port
