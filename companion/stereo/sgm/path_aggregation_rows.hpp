// The row loops of path_aggregation.hpp, shared by every SIMD path: each
// path's translation unit instantiates them with its pixel kernel
//
//   template <int N> static void step(const std::uint8_t* const prev[N], const int prev_min[N],
//                                     const int p2[N], const std::uint8_t* cost, int p1, int disparities,
//                                     std::uint8_t* const cur[N], int cur_min[N], std::int16_t* sum,
//                                     bool first_write);
//
// which computes N paths of one pixel and adds (or, first_write, stores)
// their sum. Included only by the path_aggregation_*.cpp files.
#pragma once

#include <cstdlib>
#include <initializer_list>

#include "companion/stereo/sgm/path_aggregation.hpp"

namespace navbox::stereo::path_rows {

template <typename Kernel>
void sweep_row(const SweepRow& r, const PathRowParams& p) {
  const int w = p.width_px;
  const int nd = p.disparities;
  const int stride = path_stride(nd);
  for (int x = 0; x < w; ++x) {
    const std::uint8_t* prev[3];
    int prev_min[3];
    int p2[3];
    std::uint8_t* cur[3];
    for (int k = 0; k < 3; ++k) {
      const int xp = x + k - 1;
      if (r.image_prev != nullptr && xp >= 0 && xp < w) {
        prev[k] = r.prev[k] + xp * stride;
        prev_min[k] = r.prev_min[k][xp];
        p2[k] = p.p2_of_step[std::abs(r.image[x] - r.image_prev[xp])];
      } else {
        prev[k] = p.zero_path;
        prev_min[k] = 0;
        p2[k] = p.p2_of_step[0];
      }
      cur[k] = r.cur[k] + x * stride;
    }
    int cur_min[3];
    Kernel::template step<3>(prev, prev_min, p2, r.cost + x * nd, p.p1, nd, cur, cur_min, r.sum + x * nd,
                             r.first_write);
    for (int k = 0; k < 3; ++k) r.cur_min[k][x] = static_cast<std::uint8_t>(cur_min[k]);
  }
}

template <typename Kernel>
void horizontal_paths(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                      std::int16_t* sum, const PathRowParams& p) {
  const int w = p.width_px;
  const int nd = p.disparities;
  const int stride = path_stride(nd);
  for (int direction : {+1, -1}) {
    const std::uint8_t* prev = p.zero_path;
    int prev_min = 0;
    for (int i = 0; i < w; ++i) {
      const int x = direction > 0 ? i : w - 1 - i;
      const int p2 = p.p2_of_step[i > 0 ? std::abs(image[x] - image[x - direction]) : 0];
      std::uint8_t* cur = scratch + kPathOffset + (i & 1) * stride;
      int cur_min;
      Kernel::template step<1>(&prev, &prev_min, &p2, cost + x * nd, p.p1, nd, &cur, &cur_min, sum + x * nd,
                               false);
      prev = cur;
      prev_min = cur_min;
    }
  }
}

}  // namespace navbox::stereo::path_rows
