// V4l2Camera: see v4l2_camera.hpp.
#include "hal/linux/v4l2/v4l2_camera.hpp"

#include <linux/videodev2.h>

#include <cerrno>

#include "hal/linux/monotonic_deadline.hpp"

namespace navbox::hal::linux_port {
namespace {

Status open_failure(int err) {
  if (err == ENOENT || err == ENODEV || err == ENXIO) {
    return Status::failure(Errc::kNotFound, "v4l2 open: no such video device", err);
  }
  if (err == EACCES || err == EPERM) return Status::failure(Errc::kPermission, "v4l2 open", err);
  if (err == EBUSY) return Status::failure(Errc::kIo, "v4l2 open: device busy", err);
  return Status::failure(Errc::kIo, "v4l2 open", err);
}

}  // namespace

Status V4l2Camera::open(const V4l2CameraOptions& options) {
  close();
  if (options.buffer_count < 2 || options.buffer_count > kMaxBuffers) {
    return Status::failure(Errc::kInvalidArgument, "v4l2 open: buffer_count must be 2..8");
  }
  if (options.format.width_px == 0 || options.format.height_px == 0) {
    return Status::failure(Errc::kInvalidArgument, "v4l2 open: empty image format");
  }
  const int fd = sys_.open(options.device_path);
  if (fd < 0) return open_failure(-fd);
  fd_ = fd;
  readout_ns_ = options.readout_ns;
  Status s = check_capabilities();
  if (s) s = negotiate_format(options.format);
  if (s) s = configure_controls(options);
  if (s) s = map_buffers(options.buffer_count);
  if (!s) close();
  return s;
}

Status V4l2Camera::check_capabilities() {
  v4l2_capability cap{};
  if (const int err = sys_.ioctl(fd_, VIDIOC_QUERYCAP, &cap); err != 0) {
    return Status::failure(err == ENOTTY ? Errc::kUnsupported : Errc::kIo,
                           "v4l2 QUERYCAP: not a V4L2 device", err);
  }
  const std::uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
  if ((caps & V4L2_CAP_VIDEO_CAPTURE) == 0) {
    return Status::failure(Errc::kUnsupported, "v4l2 QUERYCAP: not a single-planar video capture device");
  }
  if ((caps & V4L2_CAP_STREAMING) == 0) {
    return Status::failure(Errc::kUnsupported, "v4l2 QUERYCAP: the device has no streaming I/O");
  }
  return Status::success();
}

Status V4l2Camera::negotiate_format(const ImageFormat& wanted) {
  offer_ = {};
  for (std::uint32_t i = 0; i < 64; ++i) {
    v4l2_fmtdesc d{};
    d.index = i;
    d.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (sys_.ioctl(fd_, VIDIOC_ENUM_FMT, &d) != 0) break;  // EINVAL ends the list
    offer_.add_fourcc(d.pixelformat);
  }
  v4l2_format f = capture_format_request(wanted);
  if (const int err = sys_.ioctl(fd_, VIDIOC_S_FMT, &f); err != 0) {
    return Status::failure(err == EBUSY ? Errc::kIo : Errc::kUnsupported, "v4l2 S_FMT refused", err);
  }
  offer_.answered = true;
  offer_.answer_fourcc = f.fmt.pix.pixelformat;
  offer_.answer_width_px = f.fmt.pix.width;
  offer_.answer_height_px = f.fmt.pix.height;
  return check_format_answer(wanted, f, format_);
}

Status V4l2Camera::configure_controls(const V4l2CameraOptions& options) {
  external_trigger_ = false;
  if (options.trigger_control_id != 0) {
    V4l2ControlRange trigger{};
    if (Status s = query_control(sys_, fd_, options.trigger_control_id, trigger); !s) return s;
    if (!trigger.present) {
      return Status::failure(Errc::kUnsupported, "v4l2 open: the device has no external-trigger control of the id given");
    }
    std::int32_t applied = 0;
    if (Status s = set_control(sys_, fd_, options.trigger_control_id, options.trigger_control_value, applied); !s) {
      return s;
    }
    if (applied != options.trigger_control_value) {
      return Status::failure(Errc::kUnsupported, "v4l2 open: the device did not take the external-trigger value");
    }
    external_trigger_ = true;
  }
  V4l2ControlRange automatic{};
  if (Status s = query_control(sys_, fd_, V4L2_CID_EXPOSURE_AUTO, automatic); !s) return s;
  if (automatic.present) {
    std::int32_t applied = 0;
    if (Status s = set_control(sys_, fd_, V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL, applied); !s) return s;
  }
  if (Status s = query_control(sys_, fd_, V4L2_CID_EXPOSURE_ABSOLUTE, exposure_range_); !s) return s;
  if (Status s = query_control(sys_, fd_, V4L2_CID_GAIN, gain_range_); !s) return s;
  exposure_ = {};
  v4l2_control c{};
  if (exposure_range_.present) {
    c.id = V4L2_CID_EXPOSURE_ABSOLUTE;
    if (sys_.ioctl(fd_, VIDIOC_G_CTRL, &c) == 0) exposure_.exposure_ns = v4l2_units_to_exposure_ns(c.value);
  }
  if (gain_range_.present) {
    c = {};
    c.id = V4L2_CID_GAIN;
    if (sys_.ioctl(fd_, VIDIOC_G_CTRL, &c) == 0) exposure_.gain_steps = c.value;
  }
  parser_.set_exposure(exposure_);
  return Status::success();
}

Status V4l2Camera::map_buffers(std::uint32_t count) {
  v4l2_requestbuffers req{};
  req.count = count;
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  if (const int err = sys_.ioctl(fd_, VIDIOC_REQBUFS, &req); err != 0) {
    return Status::failure(err == EINVAL ? Errc::kUnsupported : Errc::kIo, "v4l2 REQBUFS: no mmap streaming", err);
  }
  if (req.count < 2) return Status::failure(Errc::kIo, "v4l2 REQBUFS: fewer than two buffers granted");
  if (req.count > kMaxBuffers) {
    buffer_count_ = req.count;  // freed by close()
    return Status::failure(Errc::kUnsupported, "v4l2 REQBUFS: the driver granted more than 8 buffers");
  }
  buffer_count_ = req.count;
  for (std::uint32_t i = 0; i < buffer_count_; ++i) {
    v4l2_buffer b{};
    b.index = i;
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    if (const int err = sys_.ioctl(fd_, VIDIOC_QUERYBUF, &b); err != 0) {
      return Status::failure(Errc::kIo, "v4l2 QUERYBUF", err);
    }
    if (b.length < format_.image_bytes()) {
      return Status::failure(Errc::kMalformed, "v4l2 QUERYBUF: buffer smaller than the image");
    }
    int err = 0;
    void* p = sys_.mmap(fd_, b.length, b.m.offset, err);
    if (p == nullptr) return Status::failure(Errc::kIo, "v4l2 mmap of a capture buffer", err);
    buffers_[i] = {static_cast<std::uint8_t*>(p), b.length, false};
  }
  return Status::success();
}

void V4l2Camera::close() {
  if (fd_ < 0) return;
  if (streaming_) (void)stop();
  for (Buffer& b : buffers_) {
    if (b.data != nullptr) sys_.munmap(b.data, b.length);
    b = {};
  }
  if (buffer_count_ > 0) {
    v4l2_requestbuffers req{};
    req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    req.memory = V4L2_MEMORY_MMAP;
    (void)sys_.ioctl(fd_, VIDIOC_REQBUFS, &req);  // count 0 frees them
  }
  buffer_count_ = 0;
  sys_.close(fd_);
  fd_ = -1;
  external_trigger_ = false;
}

Status V4l2Camera::queue(std::uint32_t index) {
  v4l2_buffer b{};
  b.index = index;
  b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  b.memory = V4L2_MEMORY_MMAP;
  if (const int err = sys_.ioctl(fd_, VIDIOC_QBUF, &b); err != 0) return Status::failure(Errc::kIo, "v4l2 QBUF", err);
  return Status::success();
}

Status V4l2Camera::start() {
  if (fd_ < 0) return Status::failure(Errc::kClosed, "v4l2 start: camera not open");
  if (streaming_) return Status::success();
  for (std::uint32_t i = 0; i < buffer_count_; ++i) {
    if (buffers_[i].on_loan) continue;
    if (Status s = queue(i); !s) return s;
  }
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (const int err = sys_.ioctl(fd_, VIDIOC_STREAMON, &type); err != 0) {
    return Status::failure(Errc::kIo, "v4l2 STREAMON", err);
  }
  parser_.start_stream(buffer_count_, format_, readout_ns_);
  streaming_ = true;
  return Status::success();
}

Status V4l2Camera::stop() {
  if (fd_ < 0) return Status::failure(Errc::kClosed, "v4l2 stop: camera not open");
  if (!streaming_) return Status::success();
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  streaming_ = false;  // STREAMOFF dequeues every buffer, whatever it answers
  if (const int err = sys_.ioctl(fd_, VIDIOC_STREAMOFF, &type); err != 0) {
    return Status::failure(Errc::kIo, "v4l2 STREAMOFF", err);
  }
  return Status::success();
}

Status V4l2Camera::dequeue(std::int64_t timeout_ns, ImageFrame& frame) {
  if (!streaming_) return Status::failure(Errc::kClosed, "v4l2 dequeue: not streaming");
  std::uint32_t loaned = 0;
  for (std::uint32_t i = 0; i < buffer_count_; ++i) loaned += buffers_[i].on_loan ? 1u : 0u;
  if (loaned == buffer_count_) {
    return Status::failure(Errc::kInvalidArgument, "v4l2 dequeue: every buffer is on loan");
  }
  MonotonicDeadline deadline(timeout_ns);
  v4l2_buffer b{};
  for (;;) {
    b = {};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    const int err = sys_.ioctl(fd_, VIDIOC_DQBUF, &b);
    if (err == 0) break;
    if (err != EAGAIN) return Status::failure(err == ENODEV ? Errc::kNotFound : Errc::kIo, "v4l2 DQBUF", err);
    if (timeout_ns >= 0 && deadline.expired()) return Status::failure(Errc::kTimeout, "v4l2 dequeue: no frame in time");
    const timespec* left = deadline.remaining();
    const std::int64_t left_ns = left == nullptr ? -1 : std::int64_t{left->tv_sec} * 1'000'000'000 + left->tv_nsec;
    const int rc = sys_.wait_readable(fd_, left_ns);
    if (rc < 0) return Status::failure(Errc::kIo, "v4l2 poll", -rc);
    if (rc == 0) return Status::failure(Errc::kTimeout, "v4l2 dequeue: no frame in time");
  }
  FrameInfo info{};
  if (Status s = parser_.parse(b, info); !s) {
    if (b.index < buffer_count_) (void)queue(b.index);
    return s;
  }
  buffers_[b.index].on_loan = true;
  frame.info = info;
  frame.format = format_;
  frame.pixels = {buffers_[b.index].data, format_.image_bytes()};
  frame.buffer_index = b.index;
  return Status::success();
}

Status V4l2Camera::release(const ImageFrame& frame) {
  if (fd_ < 0) return Status::failure(Errc::kClosed, "v4l2 release: camera not open");
  if (frame.buffer_index >= buffer_count_ || !buffers_[frame.buffer_index].on_loan ||
      frame.pixels.data() != buffers_[frame.buffer_index].data) {
    return Status::failure(Errc::kInvalidArgument, "v4l2 release: not a frame on loan from this camera");
  }
  buffers_[frame.buffer_index].on_loan = false;
  return streaming_ ? queue(frame.buffer_index) : Status::success();
}

Status V4l2Camera::set_exposure(const ExposureSettings& wanted, ExposureSettings& applied) {
  if (fd_ < 0) return Status::failure(Errc::kClosed, "v4l2 set_exposure: camera not open");
  if (!exposure_range_.present) {
    return Status::failure(Errc::kUnsupported, "v4l2 set_exposure: no V4L2_CID_EXPOSURE_ABSOLUTE control");
  }
  if (!gain_range_.present) return Status::failure(Errc::kUnsupported, "v4l2 set_exposure: no V4L2_CID_GAIN control");
  std::int32_t units = 0;
  std::int32_t gain = 0;
  const std::int32_t want_units = clamp_to_range(exposure_ns_to_v4l2_units(wanted.exposure_ns), exposure_range_);
  if (Status s = set_control(sys_, fd_, V4L2_CID_EXPOSURE_ABSOLUTE, want_units, units); !s) return s;
  if (Status s = set_control(sys_, fd_, V4L2_CID_GAIN, clamp_to_range(wanted.gain_steps, gain_range_), gain); !s) {
    return s;
  }
  exposure_ = {v4l2_units_to_exposure_ns(units), gain};
  parser_.set_exposure(exposure_);
  applied = exposure_;
  return Status::success();
}

}  // namespace navbox::hal::linux_port
