// MockCamera: see mock_camera.hpp.
#include "hal/mock/camera/mock_camera.hpp"

namespace navbox::mock {

using hal::Errc;
using hal::Status;

Status MockCamera::open(const hal::ImageFormat& format, std::uint32_t buffer_count) {
  open_ = streaming_ = false;
  if (source_ == nullptr) return Status::failure(Errc::kNotFound, "mock camera open: no camera source attached");
  if (buffer_count < 2 || buffer_count > kMaxBuffers) {
    return Status::failure(Errc::kInvalidArgument, "mock camera open: buffer_count must be 2..8");
  }
  if (format.stride_bytes < format.width_px * hal::bytes_per_pixel(format.pixel) || format.height_px == 0) {
    return Status::failure(Errc::kInvalidArgument, "mock camera open: stride shorter than a row or empty image");
  }
  if (!(source_->format() == format)) {
    return Status::failure(Errc::kUnsupported, "mock camera open: the source renders another format");
  }
  format_ = format;
  buffer_count_ = buffer_count;
  storage_.assign(std::size_t{buffer_count} * format.image_bytes(), 0);
  on_loan_mask_ = 0;
  open_ = true;
  return Status::success();
}

Status MockCamera::start() {
  if (!open_) return Status::failure(Errc::kClosed, "mock camera start: not open");
  streaming_ = true;
  have_previous_ = false;
  return Status::success();
}

Status MockCamera::stop() {
  if (!open_) return Status::failure(Errc::kClosed, "mock camera stop: not open");
  streaming_ = false;
  return Status::success();
}

Status MockCamera::dequeue(std::int64_t timeout_ns, hal::ImageFrame& frame) {
  if (!streaming_) return Status::failure(Errc::kClosed, "mock camera dequeue: not streaming");
  if (source_ == nullptr) return Status::failure(Errc::kNotFound, "mock camera dequeue: camera source detached");
  std::uint32_t index = 0;
  while (index < buffer_count_ && (on_loan_mask_ & (1u << index)) != 0) ++index;
  if (index == buffer_count_) {
    return Status::failure(Errc::kInvalidArgument, "mock camera dequeue: every buffer is on loan");
  }
  const std::span<std::uint8_t> pixels(storage_.data() + std::size_t{index} * format_.image_bytes(),
                                       format_.image_bytes());
  hal::FrameInfo info{};
  if (Status s = source_->capture(timeout_ns, pixels, info); !s) return s;
  if (have_previous_ && info.trigger_seq <= previous_seq_) {
    return Status::failure(Errc::kMalformed, "mock camera dequeue: the source repeated a trigger sequence");
  }
  info.frames_dropped_before =
      have_previous_ ? static_cast<std::uint32_t>(info.trigger_seq - previous_seq_ - 1) : 0;
  counters_.frames_dropped += info.frames_dropped_before;
  ++counters_.frames;
  have_previous_ = true;
  previous_seq_ = info.trigger_seq;
  on_loan_mask_ |= 1u << index;
  frame.info = info;
  frame.format = format_;
  frame.pixels = pixels;
  frame.buffer_index = index;
  return Status::success();
}

Status MockCamera::release(const hal::ImageFrame& frame) {
  if (!open_) return Status::failure(Errc::kClosed, "mock camera release: not open");
  const std::uint32_t bit = frame.buffer_index < buffer_count_ ? 1u << frame.buffer_index : 0;
  if (bit == 0 || (on_loan_mask_ & bit) == 0 ||
      frame.pixels.data() != storage_.data() + std::size_t{frame.buffer_index} * format_.image_bytes()) {
    return Status::failure(Errc::kInvalidArgument, "mock camera release: not a frame on loan from this camera");
  }
  on_loan_mask_ &= ~bit;
  return Status::success();
}

Status MockCamera::set_exposure(const hal::ExposureSettings& wanted, hal::ExposureSettings& applied) {
  if (!open_) return Status::failure(Errc::kClosed, "mock camera set_exposure: not open");
  return source_->set_exposure(wanted, applied);
}

}  // namespace navbox::mock
