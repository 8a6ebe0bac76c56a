// What the stereo daemon's loop hands on for each matched pair: the
// rectified left image and its disparity, with the trigger they belong to.
// Outputs (DDS topics, PNG files for a person to look at, a test's
// recorder) implement StereoOutput; the loop calls each in turn on its own
// thread, and the views are valid only during the call.
#pragma once

#include <cstdint>

#include "companion/stereo/sgm/image_view.hpp"

namespace navbox::stereo {

struct StereoResult {
  std::uint64_t trigger_seq = 0;
  std::int64_t exposure_start_ns = 0;     ///< the source's clock (hal::FrameInfo)
  std::int64_t trigger_monotonic_ns = 0;  ///< StereoFramePair::trigger_monotonic_ns
  GreyImageView left_rect;                ///< rectified cam0
  DisparityX16View disparity;             ///< 16 x px of left_rect, kInvalidDisparityX16 where none
  double density_percent = 0.0;           ///< share of pixels with a valid disparity
};

class StereoOutput {
 public:
  virtual ~StereoOutput() = default;
  /// False when the result could not be handed on (counted by the loop).
  virtual bool publish(const StereoResult& result) = 0;
  [[nodiscard]] virtual const char* name() const = 0;
};

}  // namespace navbox::stereo
