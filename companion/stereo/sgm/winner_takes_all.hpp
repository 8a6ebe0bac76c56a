// Winner-takes-all over the aggregated costs S(p, d) of one row, in every
// SIMD path with the same rules:
//  * the left disparity is the smallest d with the least S among d ≤ x (the
//    caller fills S(x, d > x) with kSumGuard: mask_unreachable());
//  * uniqueness: invalid when some d further than 1 px from the winner has
//    S(d) · (100 - u) < S_min · 100;
//  * sub-pixel: the parabola through S(d-1), S(d), S(d+1), in 1/16 px with
//    integer rounding as OpenCV's SGBM does, where both neighbours exist;
//  * the right view's disparity by the diagonal of the same costs: for every
//    right pixel xr the smallest d with the least S(xr + d, d) (x ascending,
//    strict less). right_cost and right_disparity are valid from index
//    -disparities to width - 1 (entries below 0 are scratch), initialized by
//    the caller to kSumGuard and -1.
#pragma once

#include <algorithm>
#include <cstdint>

#include "companion/stereo/sgm/image_view.hpp"

namespace navbox::stereo {

/// Above any aggregated cost (8 paths of at most 255).
inline constexpr std::int16_t kSumGuard = 0x7fff;

struct WinnerRules {
  int uniqueness_percent = 10;
  bool subpixel = true;
};

using SelectRowFn = void (*)(std::int16_t* sums, int width_px, int disparities, const WinnerRules& rules,
                             std::int16_t* disparity_x16, std::int16_t* right_cost,
                             std::int16_t* right_disparity);

void select_row_scalar(std::int16_t* sums, int width_px, int disparities, const WinnerRules& rules,
                       std::int16_t* disparity_x16, std::int16_t* right_cost,
                       std::int16_t* right_disparity);
void select_row_sse2(std::int16_t* sums, int width_px, int disparities, const WinnerRules& rules,
                     std::int16_t* disparity_x16, std::int16_t* right_cost,
                     std::int16_t* right_disparity);
void select_row_avx2(std::int16_t* sums, int width_px, int disparities, const WinnerRules& rules,
                     std::int16_t* disparity_x16, std::int16_t* right_cost,
                     std::int16_t* right_disparity);

/// S(x, d) = kSumGuard for d > x (no right pixel there).
inline void mask_unreachable(std::int16_t* sums, int width_px, int disparities) {
  for (int x = 0; x < std::min(width_px, disparities - 1); ++x) {
    std::fill(sums + x * disparities + x + 1, sums + (x + 1) * disparities, kSumGuard);
  }
}

/// The pixel's disparity (×16 or invalid) from its winner d_best with cost
/// best and the least cost second of the disparities further than 1 px away.
inline std::int16_t winner_disparity_x16(const std::int16_t* s, int x, int disparities, int d_best,
                                         int best, int second, const WinnerRules& rules) {
  if (second * (100 - rules.uniqueness_percent) < best * 100) return kInvalidDisparityX16;
  const int d_max = std::min(disparities - 1, x);
  if (rules.subpixel && d_best > 0 && d_best < d_max) {
    const int below = s[d_best - 1];
    const int above = s[d_best + 1];
    const int denom = std::max(below + above - 2 * best, 1);
    return static_cast<std::int16_t>(d_best * kDisparityScale +
                                     ((below - above) * kDisparityScale + denom) / (2 * denom));
  }
  return static_cast<std::int16_t>(d_best * kDisparityScale);
}

/// Least cost of the disparities further than 1 px from d_best, by masking
/// the three around it for the duration of min_of(s).
template <typename MinOf>
int least_cost_apart(std::int16_t* s, int disparities, int d_best, MinOf min_of) {
  const int lo = std::max(d_best - 1, 0);
  const int hi = std::min(d_best + 1, disparities - 1);
  std::int16_t saved[3];
  for (int d = lo; d <= hi; ++d) {
    saved[d - lo] = s[d];
    s[d] = kSumGuard;
  }
  const int second = min_of(s);
  for (int d = lo; d <= hi; ++d) s[d] = saved[d - lo];
  return second;
}

}  // namespace navbox::stereo
