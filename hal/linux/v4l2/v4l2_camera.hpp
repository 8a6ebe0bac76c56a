// hal::Camera on a V4L2 capture device node (/dev/videoN): format
// negotiation (GREY 752x480 for the MT9V034, or a clear refusal naming what
// the device offers), mmap streaming with a fixed set of buffers requested
// and mapped at open() (VIDIOC_REQBUFS/QUERYBUF, QBUF/DQBUF, STREAMON/OFF),
// exposure and gain through V4L2 controls, the optional external-trigger
// control, and each frame's trigger sequence and exposure start from
// v4l2_buffer.sequence and timestamp (V4l2FrameParser).
//
// Start-up only: open(), close(), start(), stop(), set_exposure(). The
// capture thread may call dequeue() and release(): they never allocate and
// block only in poll() on the device.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/interfaces/camera.hpp"
#include "hal/linux/v4l2/v4l2_controls.hpp"
#include "hal/linux/v4l2/v4l2_format.hpp"
#include "hal/linux/v4l2/v4l2_frame_parser.hpp"
#include "hal/linux/v4l2/v4l2_syscalls.hpp"

namespace navbox::hal::linux_port {

struct V4l2CameraOptions {
  const char* device_path = "/dev/video0";
  ImageFormat format = kMt9v034Grey;
  std::uint32_t buffer_count = 4;  ///< 2..V4l2Camera::kMaxBuffers; the driver may grant more
  /// Time from the end of integration to an end-of-frame timestamp (sensor
  /// readout); unused when the driver stamps the start of exposure.
  std::int64_t readout_ns = 0;
  /// The driver's private external-trigger control (0: none; the sensor runs
  /// as its driver configures it) and the value that selects the trigger.
  std::uint32_t trigger_control_id = 0;
  std::int32_t trigger_control_value = 1;
};

class V4l2Camera final : public Camera {
 public:
  static constexpr std::size_t kMaxBuffers = 8;

  explicit V4l2Camera(V4l2Syscalls& sys = kernel_v4l2_syscalls()) : sys_(sys) {}
  V4l2Camera(const V4l2Camera&) = delete;
  V4l2Camera& operator=(const V4l2Camera&) = delete;
  ~V4l2Camera() override { close(); }

  /// Opens the node, negotiates the format, sets the trigger control and
  /// manual exposure where present, requests and maps the buffers.
  /// kNotFound: no such node. kPermission. kUnsupported: not a streaming
  /// capture device, a format it does not stream (format_offer() says what
  /// it offers), too many buffers granted, or the trigger control named but
  /// absent. kIo: the device refused a step (errno in the Status).
  Status open(const V4l2CameraOptions& options);
  /// Stops streaming, unmaps and frees the buffers, closes the node.
  void close();

  [[nodiscard]] const ImageFormat& format() const override { return format_; }
  Status start() override;
  Status stop() override;
  Status dequeue(std::int64_t timeout_ns, ImageFrame& frame) override;
  Status release(const ImageFrame& frame) override;
  Status set_exposure(const ExposureSettings& wanted, ExposureSettings& applied) override;

  [[nodiscard]] const V4l2FormatOffer& format_offer() const { return offer_; }
  [[nodiscard]] const V4l2FrameCounters& counters() const { return parser_.counters(); }
  [[nodiscard]] std::uint32_t buffer_count() const { return buffer_count_; }
  [[nodiscard]] bool external_trigger() const { return external_trigger_; }
  [[nodiscard]] bool is_open() const { return fd_ >= 0; }
  [[nodiscard]] bool streaming() const { return streaming_; }

 private:
  struct Buffer {
    std::uint8_t* data = nullptr;
    std::size_t length = 0;
    bool on_loan = false;
  };

  Status check_capabilities();
  Status negotiate_format(const ImageFormat& wanted);
  Status configure_controls(const V4l2CameraOptions& options);
  Status map_buffers(std::uint32_t count);
  Status queue(std::uint32_t index);

  V4l2Syscalls& sys_;
  int fd_ = -1;
  ImageFormat format_{};
  V4l2FormatOffer offer_{};
  V4l2ControlRange exposure_range_{};
  V4l2ControlRange gain_range_{};
  ExposureSettings exposure_{};
  std::array<Buffer, kMaxBuffers> buffers_{};
  std::uint32_t buffer_count_ = 0;
  std::int64_t readout_ns_ = 0;
  bool streaming_ = false;
  bool external_trigger_ = false;
  V4l2FrameParser parser_;
};

}  // namespace navbox::hal::linux_port
