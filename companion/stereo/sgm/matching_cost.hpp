// Pixel-wise matching cost of SGM with Census: the Hamming distance between
// the left pixel's census vector at x and the right one's at x - d, for every
// disparity d of one row, stored x-major (cost[x * disparities + d]).
// Disparities that would look left of the right image get kOutsideCost, above any
// Hamming distance of the 62 census bits.
#pragma once

#include <cstdint>

namespace navbox::stereo {

inline constexpr std::uint8_t kOutsideCost = 64;

using MatchingCostRowFn = void (*)(const std::uint64_t* left_census, const std::uint64_t* right_census,
                                   int width_px, int disparities, std::uint8_t* cost);

void matching_cost_row_scalar(const std::uint64_t* left_census, const std::uint64_t* right_census,
                              int width_px, int disparities, std::uint8_t* cost);
void matching_cost_row_sse2(const std::uint64_t* left_census, const std::uint64_t* right_census,
                            int width_px, int disparities, std::uint8_t* cost);
void matching_cost_row_avx2(const std::uint64_t* left_census, const std::uint64_t* right_census,
                            int width_px, int disparities, std::uint8_t* cost);
void matching_cost_row_neon(const std::uint64_t* left_census, const std::uint64_t* right_census,
                            int width_px, int disparities, std::uint8_t* cost);

}  // namespace navbox::stereo
