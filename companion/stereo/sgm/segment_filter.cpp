#include "companion/stereo/sgm/segment_filter.hpp"

#include <algorithm>
#include <cstdlib>

namespace navbox::stereo {

SegmentFilter::SegmentFilter(int width_px, int height_px)
    : width_px_(width_px),
      height_px_(height_px),
      visited_(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px)),
      region_(visited_.size()) {}

int SegmentFilter::apply(const DisparityX16View& disparity, int min_size_px, int max_step_x16) {
  if (min_size_px <= 0) return 0;
  const int w = width_px_;
  const auto at = [&](int index) -> std::int16_t& {
    return disparity.data[(index / w) * disparity.stride_px + index % w];
  };
  std::fill(visited_.begin(), visited_.end(), std::uint8_t{0});
  int removed = 0;
  const int n = w * height_px_;
  for (int seed = 0; seed < n; ++seed) {
    if (visited_[seed] != 0 || at(seed) == kInvalidDisparityX16) continue;
    int head = 0;
    int tail = 0;
    region_[tail++] = seed;
    visited_[seed] = 1;
    while (head < tail) {
      const int p = region_[head++];
      const int x = p % w;
      const int value = at(p);
      const int neighbours[4] = {x > 0 ? p - 1 : -1, x + 1 < w ? p + 1 : -1, p - w, p + w < n ? p + w : -1};
      for (int q : neighbours) {
        if (q < 0 || visited_[q] != 0) continue;
        const int other = at(q);
        if (other == kInvalidDisparityX16 || std::abs(other - value) > max_step_x16) continue;
        visited_[q] = 1;
        region_[tail++] = q;
      }
    }
    if (tail < min_size_px) {
      for (int i = 0; i < tail; ++i) at(region_[i]) = kInvalidDisparityX16;
      removed += tail;
    }
  }
  return removed;
}

}  // namespace navbox::stereo
