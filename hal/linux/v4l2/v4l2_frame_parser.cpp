// V4l2FrameParser: see v4l2_frame_parser.hpp.
#include "hal/linux/v4l2/v4l2_frame_parser.hpp"

namespace navbox::hal::linux_port {

void V4l2FrameParser::start_stream(std::uint32_t buffer_count, const ImageFormat& format,
                                   std::int64_t readout_ns) {
  buffer_count_ = buffer_count;
  image_bytes_ = format.image_bytes();
  readout_ns_ = readout_ns;
  have_previous_ = false;
  previous_seq_ = 0;
}

Status V4l2FrameParser::parse(const v4l2_buffer& buffer, FrameInfo& info) {
  if (buffer.index >= buffer_count_) {
    return Status::failure(Errc::kMalformed, "v4l2 DQBUF: buffer index out of range");
  }
  if ((buffer.flags & V4L2_BUF_FLAG_ERROR) != 0) {
    ++counters_.error_frames;
    return Status::failure(Errc::kMalformed, "v4l2 DQBUF: the driver flagged the frame as corrupt");
  }
  if (buffer.bytesused < image_bytes_) {
    ++counters_.short_frames;
    return Status::failure(Errc::kMalformed, "v4l2 DQBUF: frame shorter than the negotiated image");
  }
  if ((buffer.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) != V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC) {
    return Status::failure(Errc::kUnsupported, "v4l2 DQBUF: timestamp not on CLOCK_MONOTONIC");
  }

  // Extend the 32-bit sequence: the distance from the previous value modulo
  // 2^32 is the step, 1 for consecutive frames.
  std::uint64_t seq = buffer.sequence;
  std::uint32_t gap = 0;
  if (have_previous_) {
    const std::uint32_t step = buffer.sequence - static_cast<std::uint32_t>(previous_seq_);
    if (step == 0) return Status::failure(Errc::kMalformed, "v4l2 DQBUF: sequence number repeated");
    seq = previous_seq_ + step;
    gap = step - 1;
  }
  have_previous_ = true;
  previous_seq_ = seq;

  const std::int64_t stamp_ns =
      std::int64_t{buffer.timestamp.tv_sec} * 1'000'000'000 + std::int64_t{buffer.timestamp.tv_usec} * 1'000;
  const bool start_of_exposure = (buffer.flags & V4L2_BUF_FLAG_TSTAMP_SRC_MASK) == V4L2_BUF_FLAG_TSTAMP_SRC_SOE;

  info.trigger_seq = seq;
  info.exposure = exposure_;
  info.exposure_start_ns = start_of_exposure ? stamp_ns : stamp_ns - readout_ns_ - exposure_.exposure_ns;
  info.frames_dropped_before = gap;
  counters_.frames_dropped += gap;
  ++counters_.frames;
  return Status::success();
}

}  // namespace navbox::hal::linux_port
