// SSE2 path step: 8 disparities per vector, signed saturating int16.
#include "companion/stereo/sgm/path_aggregation.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>

namespace navbox::stereo {

int aggregate_step_sse2(const std::int16_t* prev, int prev_min, const std::uint8_t* cost, int p1,
                        int p2, int disparities, std::int16_t* cur, std::int16_t* sum) {
  const __m128i vprev_min = _mm_set1_epi16(static_cast<short>(prev_min));
  const __m128i vp1 = _mm_set1_epi16(static_cast<short>(p1));
  const __m128i jump = _mm_adds_epi16(vprev_min, _mm_set1_epi16(static_cast<short>(p2)));
  const __m128i zero = _mm_setzero_si128();
  __m128i vmin = _mm_set1_epi16(kPathCostGuard);
  for (int d = 0; d < disparities; d += 8) {
    const __m128i stay = _mm_loadu_si128(reinterpret_cast<const __m128i*>(prev + d));
    const __m128i down = _mm_adds_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(prev + d - 1)), vp1);
    const __m128i up = _mm_adds_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(prev + d + 1)), vp1);
    const __m128i best = _mm_min_epi16(_mm_min_epi16(stay, _mm_min_epi16(down, up)), jump);
    const __m128i c = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(cost + d)), zero);
    const __m128i v = _mm_add_epi16(c, _mm_sub_epi16(best, vprev_min));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(cur + d), v);
    vmin = _mm_min_epi16(vmin, v);
    auto* s = reinterpret_cast<__m128i*>(sum + d);
    _mm_storeu_si128(s, _mm_adds_epi16(_mm_loadu_si128(s), v));
  }
  vmin = _mm_min_epi16(vmin, _mm_shuffle_epi32(vmin, _MM_SHUFFLE(1, 0, 3, 2)));
  vmin = _mm_min_epi16(vmin, _mm_shuffle_epi32(vmin, _MM_SHUFFLE(2, 3, 0, 1)));
  vmin = _mm_min_epi16(vmin, _mm_srli_epi32(vmin, 16));
  return static_cast<std::int16_t>(_mm_cvtsi128_si32(vmin) & 0xffff);
}

}  // namespace navbox::stereo

#else

namespace navbox::stereo {
int aggregate_step_sse2(const std::int16_t* prev, int prev_min, const std::uint8_t* cost, int p1,
                        int p2, int disparities, std::int16_t* cur, std::int16_t* sum) {
  return aggregate_step_scalar(prev, prev_min, cost, p1, p2, disparities, cur, sum);
}
}  // namespace navbox::stereo

#endif
