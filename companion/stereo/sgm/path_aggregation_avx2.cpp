// AVX2 path step: 16 disparities per vector (this translation unit alone is
// compiled with -mavx2; it runs only after the run-time check).
#include <immintrin.h>

#include "companion/stereo/sgm/path_aggregation.hpp"

namespace navbox::stereo {

int aggregate_step_avx2(const std::int16_t* prev, int prev_min, const std::uint8_t* cost, int p1,
                        int p2, int disparities, std::int16_t* cur, std::int16_t* sum) {
  const __m256i vprev_min = _mm256_set1_epi16(static_cast<short>(prev_min));
  const __m256i vp1 = _mm256_set1_epi16(static_cast<short>(p1));
  const __m256i jump = _mm256_adds_epi16(vprev_min, _mm256_set1_epi16(static_cast<short>(p2)));
  __m256i vmin = _mm256_set1_epi16(kPathCostGuard);
  for (int d = 0; d < disparities; d += 16) {
    const __m256i stay = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(prev + d));
    const __m256i down =
        _mm256_adds_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(prev + d - 1)), vp1);
    const __m256i up =
        _mm256_adds_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(prev + d + 1)), vp1);
    const __m256i best = _mm256_min_epi16(_mm256_min_epi16(stay, _mm256_min_epi16(down, up)), jump);
    const __m256i c = _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(cost + d)));
    const __m256i v = _mm256_add_epi16(c, _mm256_sub_epi16(best, vprev_min));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(cur + d), v);
    vmin = _mm256_min_epi16(vmin, v);
    auto* s = reinterpret_cast<__m256i*>(sum + d);
    _mm256_storeu_si256(s, _mm256_adds_epi16(_mm256_loadu_si256(s), v));
  }
  __m128i m = _mm_min_epi16(_mm256_castsi256_si128(vmin), _mm256_extracti128_si256(vmin, 1));
  m = _mm_min_epi16(m, _mm_shuffle_epi32(m, _MM_SHUFFLE(1, 0, 3, 2)));
  m = _mm_min_epi16(m, _mm_shuffle_epi32(m, _MM_SHUFFLE(2, 3, 0, 1)));
  m = _mm_min_epi16(m, _mm_srli_epi32(m, 16));
  return static_cast<std::int16_t>(_mm_cvtsi128_si32(m) & 0xffff);
}

}  // namespace navbox::stereo
