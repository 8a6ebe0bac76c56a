// NEON path step: 8 disparities per vector, signed saturating int16 — the
// same operations as the SSE2 step.
#include "companion/stereo/sgm/path_aggregation.hpp"

#if defined(__ARM_NEON)
#include <arm_neon.h>

namespace navbox::stereo {

int aggregate_step_neon(const std::int16_t* prev, int prev_min, const std::uint8_t* cost, int p1,
                        int p2, int disparities, std::int16_t* cur, std::int16_t* sum) {
  const int16x8_t vprev_min = vdupq_n_s16(static_cast<std::int16_t>(prev_min));
  const int16x8_t vp1 = vdupq_n_s16(static_cast<std::int16_t>(p1));
  const int16x8_t jump = vqaddq_s16(vprev_min, vdupq_n_s16(static_cast<std::int16_t>(p2)));
  int16x8_t vmin = vdupq_n_s16(kPathCostGuard);
  for (int d = 0; d < disparities; d += 8) {
    const int16x8_t stay = vld1q_s16(prev + d);
    const int16x8_t down = vqaddq_s16(vld1q_s16(prev + d - 1), vp1);
    const int16x8_t up = vqaddq_s16(vld1q_s16(prev + d + 1), vp1);
    const int16x8_t best = vminq_s16(vminq_s16(stay, vminq_s16(down, up)), jump);
    const int16x8_t c = vreinterpretq_s16_u16(vmovl_u8(vld1_u8(cost + d)));
    const int16x8_t v = vaddq_s16(c, vsubq_s16(best, vprev_min));
    vst1q_s16(cur + d, v);
    vmin = vminq_s16(vmin, v);
    vst1q_s16(sum + d, vqaddq_s16(vld1q_s16(sum + d), v));
  }
  const int16x4_t m4 = vmin_s16(vget_low_s16(vmin), vget_high_s16(vmin));
  const int16x4_t m2 = vpmin_s16(m4, m4);
  const int16x4_t m1 = vpmin_s16(m2, m2);
  return vget_lane_s16(m1, 0);
}

}  // namespace navbox::stereo

#else

namespace navbox::stereo {
int aggregate_step_neon(const std::int16_t* prev, int prev_min, const std::uint8_t* cost, int p1,
                        int p2, int disparities, std::int16_t* cur, std::int16_t* sum) {
  return aggregate_step_scalar(prev, prev_min, cost, p1, p2, disparities, cur, sum);
}
}  // namespace navbox::stereo

#endif
