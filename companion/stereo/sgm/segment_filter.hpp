// Small-segment filter (the speckle filter of the thesis' stereo pipeline):
// connected regions of valid disparities — 4-neighbours whose disparities
// differ by at most max_step_x16 — with fewer than min_size_px pixels become
// invalid. The region search is a breadth-first flood fill over buffers sized
// at construction, so filtering a frame allocates nothing.
#pragma once

#include <cstdint>
#include <vector>

#include "companion/stereo/sgm/image_view.hpp"

namespace navbox::stereo {

class SegmentFilter {
 public:
  SegmentFilter(int width_px, int height_px);

  /// Returns the number of pixels made invalid.
  int apply(const DisparityX16View& disparity, int min_size_px, int max_step_x16);

 private:
  int width_px_;
  int height_px_;
  std::vector<std::uint8_t> visited_;
  std::vector<std::int32_t> region_;  // pixel indices of the region being grown
};

}  // namespace navbox::stereo
