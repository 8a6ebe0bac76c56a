// From a dequeued v4l2_buffer to the frame's FrameInfo: the buffer index and
// payload checked, the driver's error flag, the timestamp's clock and source
// (start of exposure, or end of frame from which the exposure start follows
// by the readout and exposure times), and the 32-bit v4l2_buffer.sequence
// extended to 64 bits with the gaps it shows counted as dropped frames.
// Pure state, no system call; never allocates.
#pragma once

#include <linux/videodev2.h>

#include <cstdint>

#include "hal/interfaces/image_frame.hpp"
#include "hal/interfaces/status.hpp"

namespace navbox::hal::linux_port {

struct V4l2FrameCounters {
  std::uint64_t frames = 0;          ///< frames delivered
  std::uint64_t frames_dropped = 0;  ///< sequence gaps: frames the driver lost or that were refused here
  std::uint64_t error_frames = 0;    ///< V4L2_BUF_FLAG_ERROR set by the driver
  std::uint64_t short_frames = 0;    ///< bytesused smaller than the image
};

class V4l2FrameParser {
 public:
  /// A new stream of buffer_count buffers of `format`. readout_ns: time from
  /// the end of integration to the end-of-frame timestamp (sensor readout),
  /// used when the driver stamps the end of the frame.
  void start_stream(std::uint32_t buffer_count, const ImageFormat& format, std::int64_t readout_ns);
  /// The exposure the frames that follow were taken with.
  void set_exposure(const ExposureSettings& exposure) { exposure_ = exposure; }

  /// Checks one dequeued buffer and fills info. kMalformed: index out of
  /// range, error flag, short payload (counted; the caller requeues the
  /// buffer). kUnsupported: a timestamp not on CLOCK_MONOTONIC.
  Status parse(const v4l2_buffer& buffer, FrameInfo& info);

  [[nodiscard]] const V4l2FrameCounters& counters() const { return counters_; }

 private:
  std::uint32_t buffer_count_ = 0;
  std::uint32_t image_bytes_ = 0;
  std::int64_t readout_ns_ = 0;
  ExposureSettings exposure_{};
  bool have_previous_ = false;
  std::uint64_t previous_seq_ = 0;
  V4l2FrameCounters counters_{};
};

}  // namespace navbox::hal::linux_port
