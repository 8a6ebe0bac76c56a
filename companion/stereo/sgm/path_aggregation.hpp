// One step of SGM's path aggregation (Hirschmüller 2008, eq. 13) along a path
// direction r, for all disparities of one pixel p:
//
//   L_r(p, d) = C(p, d) + min(L_r(p-r, d), L_r(p-r, d±1) + P1,
//                             min_k L_r(p-r, k) + P2) - min_k L_r(p-r, k)
//
// and the pixel's aggregated sum S(p, d) += L_r(p, d). Path costs are int16
// and stay below kPathCostGuard (C ≤ 64 and P2 ≤ 3000, so 8 paths ≤ 24512);
// every path row keeps one guard element of kPathCostGuard before disparity 0
// and after the last, so the d±1 neighbours need no branch. A path that
// starts at p uses zero previous costs (prev_min = 0): L_r(p, d) = C(p, d).
// All additions saturate at int16's maximum, the same in every SIMD path.
#pragma once

#include <cstdint>

namespace navbox::stereo {

inline constexpr std::int16_t kPathCostGuard = 0x7fff;
/// Elements per pixel in a path row: 8 guard slots, the disparities, 8 more.
inline constexpr int path_stride(int disparities) { return disparities + 16; }
inline constexpr int kPathOffset = 8;

/// Returns min_d L_r(p, d). prev and cur point at disparity 0 of their pixel.
using AggregateStepFn = int (*)(const std::int16_t* prev, int prev_min, const std::uint8_t* cost,
                                int p1, int p2, int disparities, std::int16_t* cur, std::int16_t* sum);

int aggregate_step_scalar(const std::int16_t* prev, int prev_min, const std::uint8_t* cost, int p1,
                          int p2, int disparities, std::int16_t* cur, std::int16_t* sum);
int aggregate_step_sse2(const std::int16_t* prev, int prev_min, const std::uint8_t* cost, int p1,
                        int p2, int disparities, std::int16_t* cur, std::int16_t* sum);
int aggregate_step_avx2(const std::int16_t* prev, int prev_min, const std::uint8_t* cost, int p1,
                        int p2, int disparities, std::int16_t* cur, std::int16_t* sum);
int aggregate_step_neon(const std::int16_t* prev, int prev_min, const std::uint8_t* cost, int p1,
                        int p2, int disparities, std::int16_t* cur, std::int16_t* sum);

}  // namespace navbox::stereo
