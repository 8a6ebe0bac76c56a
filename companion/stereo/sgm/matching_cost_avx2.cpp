// Hamming costs with the POPCNT instruction that every AVX2 CPU has (this
// translation unit is compiled with -mavx2 -mpopcnt and only called after the
// run-time check of simd_path.cpp).
#include <bit>

#include "companion/stereo/sgm/matching_cost.hpp"

namespace navbox::stereo {

void matching_cost_row_avx2(const std::uint64_t* left_census, const std::uint64_t* right_census,
                            int width_px, int disparities, std::uint8_t* cost) {
  for (int x = 0; x < width_px; ++x) {
    std::uint8_t* c = cost + static_cast<std::ptrdiff_t>(x) * disparities;
    const std::uint64_t left = left_census[x];
    const std::uint64_t* right = right_census + x;  // right[-d]
    const int inside = x + 1 < disparities ? x + 1 : disparities;
    for (int d = 0; d < inside; ++d) c[d] = static_cast<std::uint8_t>(std::popcount(left ^ right[-d]));
    for (int d = inside; d < disparities; ++d) c[d] = kOutsideCost;
  }
}

}  // namespace navbox::stereo
