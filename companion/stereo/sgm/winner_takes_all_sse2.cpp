// SSE2 winner-takes-all: vector minimum, first index by compare + movemask,
// and the right view's diagonal minimum on reversed 8-disparity blocks.
#include "companion/stereo/sgm/winner_takes_all.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>

namespace navbox::stereo {
namespace {

inline __m128i horizontal_min(__m128i v) {
  v = _mm_min_epi16(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(1, 0, 3, 2)));
  v = _mm_min_epi16(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(2, 3, 0, 1)));
  v = _mm_min_epi16(v, _mm_srli_epi32(v, 16));
  return _mm_shufflelo_epi16(v, 0);  // lane 0 to the low 64 bits
}

inline int min_of(const std::int16_t* s, int disparities) {
  __m128i m = _mm_set1_epi16(kSumGuard);
  for (int d = 0; d < disparities; d += 8) {
    m = _mm_min_epi16(m, _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + d)));
  }
  return static_cast<std::int16_t>(_mm_cvtsi128_si32(horizontal_min(m)) & 0xffff);
}

inline __m128i reverse_epi16(__m128i v) {
  v = _mm_shufflelo_epi16(v, _MM_SHUFFLE(0, 1, 2, 3));
  v = _mm_shufflehi_epi16(v, _MM_SHUFFLE(0, 1, 2, 3));
  return _mm_shuffle_epi32(v, _MM_SHUFFLE(1, 0, 3, 2));
}

}  // namespace

void select_row_sse2(std::int16_t* sums, int width_px, int disparities, const WinnerRules& rules,
                     std::int16_t* disparity_x16, std::int16_t* right_cost,
                     std::int16_t* right_disparity) {
  const __m128i descending = _mm_set_epi16(0, 1, 2, 3, 4, 5, 6, 7);  // lane i: 7 - i
  for (int x = 0; x < width_px; ++x) {
    std::int16_t* s = sums + x * disparities;
    const int best = min_of(s, disparities);
    const __m128i vbest = _mm_set1_epi16(static_cast<short>(best));
    int d_best = 0;
    for (int d = 0; d < disparities; d += 8) {
      const int mask = _mm_movemask_epi8(
          _mm_cmpeq_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(s + d)), vbest));
      if (mask != 0) {
        d_best = d + __builtin_ctz(static_cast<unsigned>(mask)) / 2;
        break;
      }
    }
    const int second =
        least_cost_apart(s, disparities, d_best, [disparities](const std::int16_t* v) { return min_of(v, disparities); });
    disparity_x16[x] = winner_disparity_x16(s, x, disparities, d_best, best, second, rules);
    for (int d0 = 0; d0 < disparities; d0 += 8) {
      // Right pixels x - d0 - 7 .. x - d0 hold disparities d0 + 7 .. d0.
      auto* rc = reinterpret_cast<__m128i*>(right_cost + x - d0 - 7);
      auto* rd = reinterpret_cast<__m128i*>(right_disparity + x - d0 - 7);
      const __m128i cost = reverse_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(s + d0)));
      const __m128i old_cost = _mm_loadu_si128(rc);
      const __m128i better = _mm_cmplt_epi16(cost, old_cost);
      const __m128i d = _mm_add_epi16(_mm_set1_epi16(static_cast<short>(d0)), descending);
      _mm_storeu_si128(rc, _mm_min_epi16(cost, old_cost));
      _mm_storeu_si128(rd, _mm_or_si128(_mm_and_si128(better, d), _mm_andnot_si128(better, _mm_loadu_si128(rd))));
    }
  }
}

}  // namespace navbox::stereo

#else

namespace navbox::stereo {
void select_row_sse2(std::int16_t* sums, int width_px, int disparities, const WinnerRules& rules,
                     std::int16_t* disparity_x16, std::int16_t* right_cost,
                     std::int16_t* right_disparity) {
  select_row_scalar(sums, width_px, disparities, rules, disparity_x16, right_cost, right_disparity);
}
}  // namespace navbox::stereo

#endif
