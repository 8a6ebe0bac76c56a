// SGM's path aggregation (Hirschmüller 2008, eq. 13) along a direction r, for
// all disparities of a pixel p:
//
//   L_r(p, d) = C(p, d) + min(L_r(p-r, d), L_r(p-r, d±1) + P1,
//                             min_k L_r(p-r, k) + P2) - min_k L_r(p-r, k)
//
// and the pixel's aggregated sum S(p, d) += L_r(p, d). As in libSGM, path
// costs are 8 bit: C ≤ 64 and P2 ≤ kMaxP2 keep L_r ≤ 255 exactly, so no value
// is ever clipped; S is int16 (8 paths ≤ 2040). Each pixel's path costs keep
// one guard element of kPathCostGuard before disparity 0 and after the last,
// so the d±1 neighbours need no branch (guard + P1 saturates at 255). A path
// that starts at p (image border) uses a zero previous row: L_r(p, d) = C(p, d).
//
// The kernels work on whole rows: the three paths of a sweep (from the pixel
// x-1, x, x+1 of the previous row, fused per pixel: the cost is read once and
// the sum written once) and the left-to-right and right-to-left paths of a row.
#pragma once

#include <cstdint>

namespace navbox::stereo {

inline constexpr std::uint8_t kPathCostGuard = 255;
inline constexpr int kMaxP2 = 191;  // 64 + 191 = 255 (sgm_options.hpp: kMaxP2Base)
/// Bytes per pixel in a path row: guards and alignment around the disparities.
inline constexpr int path_stride(int disparities) { return disparities + 32; }
inline constexpr int kPathOffset = 16;

struct PathRowParams {
  int width_px = 0;
  int disparities = 0;
  int p1 = 0;
  const std::uint8_t* p2_of_step = nullptr;  // [256]: P2 for |I(p) - I(p-r)|
  const std::uint8_t* zero_path = nullptr;   // a path row pixel of zeros (at kPathOffset)
};

/// One row of a downward or upward sweep: the paths from the previous row's
/// pixels x-1 (diagonal), x (straight) and x+1 (anti-diagonal). Rows are
/// width × path_stride bytes, pointing at pixel 0's disparity 0; mins are
/// per pixel. Previous and current rows are distinct buffers.
struct SweepRow {
  const std::uint8_t* cost = nullptr;      // width × disparities
  const std::uint8_t* image = nullptr;     // this row's intensities
  const std::uint8_t* image_prev = nullptr;  // the previous row's; nullptr: paths start here
  const std::uint8_t* prev[3] = {};
  const std::uint8_t* prev_min[3] = {};
  std::uint8_t* cur[3] = {};
  std::uint8_t* cur_min[3] = {};
  std::int16_t* sum = nullptr;             // width × disparities
  bool first_write = false;                // sum = the three paths (else +=)
};

using SweepRowFn = void (*)(const SweepRow& row, const PathRowParams& params);
/// Adds the row's left-to-right and right-to-left paths to sum; scratch holds
/// 2 × path_stride bytes with guards.
using HorizontalPathsFn = void (*)(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                                   std::int16_t* sum, const PathRowParams& params);

void sweep_row_scalar(const SweepRow& row, const PathRowParams& params);
void sweep_row_sse2(const SweepRow& row, const PathRowParams& params);
void sweep_row_avx2(const SweepRow& row, const PathRowParams& params);
void sweep_row_neon(const SweepRow& row, const PathRowParams& params);
void horizontal_paths_scalar(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                             std::int16_t* sum, const PathRowParams& params);
void horizontal_paths_sse2(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                           std::int16_t* sum, const PathRowParams& params);
void horizontal_paths_avx2(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                           std::int16_t* sum, const PathRowParams& params);
void horizontal_paths_neon(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                           std::int16_t* sum, const PathRowParams& params);

}  // namespace navbox::stereo
