#include "companion/stereo/source/camera_pair_frame_source.hpp"

namespace navbox::stereo {

CameraPairFrameSource::CameraPairFrameSource(hal::Camera& left, hal::Camera& right,
                                             const char* name)
    : left_(left), right_(right), name_(name) {}

FrameSourceStatus CameraPairFrameSource::take(hal::Camera& camera, std::int64_t timeout_ns,
                                              hal::ImageFrame& frame, bool& held) {
  if (held) return FrameSourceStatus::kPair;
  const hal::Status s = camera.dequeue(timeout_ns, frame);
  switch (s.code) {
    case hal::Errc::kOk:
      held = true;
      return FrameSourceStatus::kPair;
    case hal::Errc::kTimeout:
      return FrameSourceStatus::kTimeout;
    case hal::Errc::kClosed:
      return FrameSourceStatus::kEndOfStream;
    default:
      error_ = s.what;
      return FrameSourceStatus::kError;
  }
}

FrameSourceStatus CameraPairFrameSource::next(std::int64_t timeout_ns, StereoFramePair& pair) {
  error_ = "";
  for (;;) {
    if (const FrameSourceStatus s = take(left_, timeout_ns, left_frame_, left_held_);
        s != FrameSourceStatus::kPair) {
      return s;
    }
    if (const FrameSourceStatus s = take(right_, timeout_ns, right_frame_, right_held_);
        s != FrameSourceStatus::kPair) {
      return s;
    }
    const std::uint64_t l = left_frame_.info.trigger_seq, r = right_frame_.info.trigger_seq;
    if (l == r) break;
    // The older frame's partner was dropped by the other camera.
    if (l < r) {
      (void)left_.release(left_frame_);
      left_held_ = false;
    } else {
      (void)right_.release(right_frame_);
      right_held_ = false;
    }
    ++unpaired_;
  }
  pair.left = left_frame_;
  pair.right = right_frame_;
  pair.trigger_monotonic_ns = left_frame_.info.exposure_start_ns;
  left_held_ = right_held_ = false;
  return FrameSourceStatus::kPair;
}

void CameraPairFrameSource::release(const StereoFramePair& pair) {
  (void)left_.release(pair.left);
  (void)right_.release(pair.right);
}

}  // namespace navbox::stereo
