// NEON path kernel: 16 disparities per vector, unsigned saturating bytes —
// the same operations as the SSE2 kernel (ARMv7 and AArch64 intrinsics only).
#include "companion/stereo/sgm/path_aggregation_rows.hpp"

#if defined(__ARM_NEON)
#include <arm_neon.h>

namespace navbox::stereo {
namespace {

struct NeonKernel {
  template <int N>
  static void step(const std::uint8_t* const prev[N], const int prev_min[N], const int p2[N],
                   const std::uint8_t* cost, int p1, int disparities, std::uint8_t* const cur[N], int cur_min[N],
                   std::int16_t* sum, bool first_write) {
    const uint8x16_t vp1 = vdupq_n_u8(static_cast<std::uint8_t>(p1));
    uint8x16_t pmin[N], jump[N], vmin[N];
    for (int k = 0; k < N; ++k) {
      pmin[k] = vdupq_n_u8(static_cast<std::uint8_t>(prev_min[k]));
      jump[k] = vqaddq_u8(pmin[k], vdupq_n_u8(static_cast<std::uint8_t>(p2[k])));
      vmin[k] = vdupq_n_u8(kPathCostGuard);
    }
    auto* s = reinterpret_cast<std::uint16_t*>(sum);
    for (int d = 0; d < disparities; d += 16) {
      const uint8x16_t c = vld1q_u8(cost + d);
      uint16x8_t lo = first_write ? vdupq_n_u16(0) : vld1q_u16(s + d);
      uint16x8_t hi = first_write ? vdupq_n_u16(0) : vld1q_u16(s + d + 8);
      for (int k = 0; k < N; ++k) {
        const std::uint8_t* q = prev[k] + d;
        const uint8x16_t m = vminq_u8(vminq_u8(vld1q_u8(q), jump[k]),
                                      vminq_u8(vqaddq_u8(vld1q_u8(q - 1), vp1), vqaddq_u8(vld1q_u8(q + 1), vp1)));
        const uint8x16_t v = vaddq_u8(c, vsubq_u8(m, pmin[k]));
        vst1q_u8(cur[k] + d, v);
        vmin[k] = vminq_u8(vmin[k], v);
        lo = vaddw_u8(lo, vget_low_u8(v));
        hi = vaddw_u8(hi, vget_high_u8(v));
      }
      vst1q_u16(s + d, lo);
      vst1q_u16(s + d + 8, hi);
    }
    for (int k = 0; k < N; ++k) {
      uint8x8_t m = vmin_u8(vget_low_u8(vmin[k]), vget_high_u8(vmin[k]));
      m = vpmin_u8(m, m);
      m = vpmin_u8(m, m);
      m = vpmin_u8(m, m);
      cur_min[k] = vget_lane_u8(m, 0);
    }
  }
};

}  // namespace

void sweep_row_neon(const SweepRow& row, const PathRowParams& params) {
  path_rows::sweep_row<NeonKernel>(row, params);
}
void horizontal_paths_neon(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                           std::int16_t* sum, const PathRowParams& params) {
  path_rows::horizontal_paths<NeonKernel>(cost, image, scratch, sum, params);
}

}  // namespace navbox::stereo

#else

namespace navbox::stereo {
void sweep_row_neon(const SweepRow& row, const PathRowParams& params) { sweep_row_scalar(row, params); }
void horizontal_paths_neon(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                           std::int16_t* sum, const PathRowParams& params) {
  horizontal_paths_scalar(cost, image, scratch, sum, params);
}
}  // namespace navbox::stereo

#endif
