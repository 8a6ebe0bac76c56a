// Two hal::Camera of one trigger line (cam0 left, cam1 right) as the stereo
// daemon's frame source: a live MT9V034 pair, or the simulator's rendered
// cameras behind hal/mock's MockCamera. Frames are paired by trigger_seq;
// when one camera dropped a frame, the other's frame of that trigger has no
// partner: it is given back and counted, and the pair after it is formed.
// A frame already taken waits for its partner across calls, so a timeout of
// one camera loses nothing. The trigger time is the left frame's exposure
// start (CLOCK_MONOTONIC on a live camera). Never allocates.
#pragma once

#include <cstdint>
#include <string>

#include "companion/stereo/source/stereo_frame_source.hpp"
#include "hal/interfaces/camera.hpp"

namespace navbox::stereo {

class CameraPairFrameSource final : public StereoFrameSource {
 public:
  /// Both cameras open and streaming; `name` for reports ("camera", "sim").
  CameraPairFrameSource(hal::Camera& left, hal::Camera& right, const char* name);

  FrameSourceStatus next(std::int64_t timeout_ns, StereoFramePair& pair) override;
  void release(const StereoFramePair& pair) override;
  [[nodiscard]] const char* error_detail() const override { return error_; }
  [[nodiscard]] const char* name() const override { return name_; }

  /// Frames given back because the other camera had none of their trigger.
  [[nodiscard]] std::uint64_t unpaired_frames() const { return unpaired_; }

 private:
  /// kPair once `frame` holds a frame of `camera`.
  FrameSourceStatus take(hal::Camera& camera, std::int64_t timeout_ns, hal::ImageFrame& frame,
                         bool& held);

  hal::Camera& left_;
  hal::Camera& right_;
  const char* name_;
  hal::ImageFrame left_frame_{}, right_frame_{};
  bool left_held_ = false, right_held_ = false;
  std::uint64_t unpaired_ = 0;
  const char* error_ = "";
};

}  // namespace navbox::stereo
