// AVX2 winner-takes-all: 16 disparities per vector (this translation unit
// alone is compiled with -mavx2).
#include <immintrin.h>

#include "companion/stereo/sgm/winner_takes_all.hpp"

namespace navbox::stereo {
namespace {

inline int min_of(const std::int16_t* s, int disparities) {
  __m256i m = _mm256_set1_epi16(kSumGuard);
  for (int d = 0; d < disparities; d += 16) {
    m = _mm256_min_epi16(m, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(s + d)));
  }
  // SSE4.1 PHMINPOSUW (part of AVX2) on non-negative int16.
  const __m128i h = _mm_min_epi16(_mm256_castsi256_si128(m), _mm256_extracti128_si256(m, 1));
  return _mm_cvtsi128_si32(_mm_minpos_epu16(h)) & 0xffff;
}

inline __m256i reverse_epi16(__m256i v) {
  const __m256i in_lane = _mm256_setr_epi8(14, 15, 12, 13, 10, 11, 8, 9, 6, 7, 4, 5, 2, 3, 0, 1, 14, 15,
                                           12, 13, 10, 11, 8, 9, 6, 7, 4, 5, 2, 3, 0, 1);
  return _mm256_permute2x128_si256(_mm256_shuffle_epi8(v, in_lane), _mm256_shuffle_epi8(v, in_lane), 1);
}

}  // namespace

void select_row_avx2(std::int16_t* sums, int width_px, int disparities, const WinnerRules& rules,
                     std::int16_t* disparity_x16, std::int16_t* right_cost,
                     std::int16_t* right_disparity) {
  const __m256i descending =
      _mm256_setr_epi16(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
  for (int x = 0; x < width_px; ++x) {
    std::int16_t* s = sums + x * disparities;
    const int best = min_of(s, disparities);
    const __m256i vbest = _mm256_set1_epi16(static_cast<short>(best));
    int d_best = 0;
    for (int d = 0; d < disparities; d += 16) {
      const unsigned mask = static_cast<unsigned>(_mm256_movemask_epi8(
          _mm256_cmpeq_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(s + d)), vbest)));
      if (mask != 0) {
        d_best = d + __builtin_ctz(mask) / 2;
        break;
      }
    }
    const int second =
        least_cost_apart(s, disparities, d_best, [disparities](const std::int16_t* v) { return min_of(v, disparities); });
    disparity_x16[x] = winner_disparity_x16(s, x, disparities, d_best, best, second, rules);
    for (int d0 = 0; d0 < disparities; d0 += 16) {
      auto* rc = reinterpret_cast<__m256i*>(right_cost + x - d0 - 15);
      auto* rd = reinterpret_cast<__m256i*>(right_disparity + x - d0 - 15);
      const __m256i cost = reverse_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(s + d0)));
      const __m256i old_cost = _mm256_loadu_si256(rc);
      const __m256i better = _mm256_cmpgt_epi16(old_cost, cost);
      const __m256i d = _mm256_add_epi16(_mm256_set1_epi16(static_cast<short>(d0)), descending);
      _mm256_storeu_si256(rc, _mm256_min_epi16(cost, old_cost));
      _mm256_storeu_si256(rd, _mm256_blendv_epi8(_mm256_loadu_si256(rd), d, better));
    }
  }
}

}  // namespace navbox::stereo
