// navbox-stereo run --png DIR: for each matched pair, the rectified left
// image (<trigger_seq>_left_rect.png) and its disparity colour-mapped for a
// person to look at (<trigger_seq>_disparity.png: OpenCV's turbo colour map
// from 0 to the largest disparity searched, black where there is none).
// PNG encoding allocates and takes milliseconds per frame: a viewing aid,
// not the flight path.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "companion/stereo/daemon/stereo_output.hpp"

namespace navbox::stereo {

class PngStereoWriter final : public StereoOutput {
 public:
  /// dir must exist and be writable; disparities: the matcher's count.
  PngStereoWriter(std::string dir, int width_px, int height_px, int disparities);

  bool publish(const StereoResult& result) override;
  [[nodiscard]] const char* name() const override { return "png"; }

 private:
  std::string dir_;
  int disparities_;
  cv::Mat disparity_8u_, invalid_mask_, colour_;
};

/// Empty when dir is (or was made) a writable folder; else what to do.
[[nodiscard]] std::string prepare_png_dir(const std::string& dir);

}  // namespace navbox::stereo
