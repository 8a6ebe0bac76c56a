// NEON Hamming costs: VCNT per byte, pairwise widening adds to one count per
// 64-bit lane.
#include "companion/stereo/sgm/matching_cost.hpp"

#if defined(__ARM_NEON)
#include <arm_neon.h>

namespace navbox::stereo {

void matching_cost_row_neon(const std::uint64_t* left_census, const std::uint64_t* right_census,
                            int width_px, int disparities, std::uint8_t* cost) {
  for (int x = 0; x < width_px; ++x) {
    std::uint8_t* c = cost + static_cast<std::ptrdiff_t>(x) * disparities;
    const uint64x2_t left = vdupq_n_u64(left_census[x]);
    int d = 0;
    for (; d + 1 < disparities && d + 1 <= x; d += 2) {
      // lanes: d, d + 1
      const uint64x2_t r = vcombine_u64(vld1_u64(right_census + x - d), vld1_u64(right_census + x - d - 1));
      const uint8x16_t bytes = vcntq_u8(vreinterpretq_u8_u64(veorq_u64(left, r)));
      const uint64x2_t counts = vpaddlq_u32(vpaddlq_u16(vpaddlq_u8(bytes)));
      c[d] = static_cast<std::uint8_t>(vgetq_lane_u64(counts, 0));
      c[d + 1] = static_cast<std::uint8_t>(vgetq_lane_u64(counts, 1));
    }
    for (; d < disparities; ++d) {
      c[d] = d <= x ? static_cast<std::uint8_t>(__builtin_popcountll(left_census[x] ^ right_census[x - d]))
                    : kOutsideCost;
    }
  }
}

}  // namespace navbox::stereo

#else

namespace navbox::stereo {
void matching_cost_row_neon(const std::uint64_t* left_census, const std::uint64_t* right_census,
                            int width_px, int disparities, std::uint8_t* cost) {
  matching_cost_row_scalar(left_census, right_census, width_px, disparities, cost);
}
}  // namespace navbox::stereo

#endif
