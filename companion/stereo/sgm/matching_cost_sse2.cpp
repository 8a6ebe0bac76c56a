// SSE2 Hamming costs, two disparities per vector: bit-parallel population
// count (Hacker's Delight 5-1) on 64-bit lanes, summed per lane by PSADBW,
// then packed 16 disparities to 16 bytes.
#include "companion/stereo/sgm/matching_cost.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>

namespace navbox::stereo {
namespace {

/// Popcount of each 64-bit lane, in the low 16 bits of that lane.
inline __m128i popcount_epi64(__m128i v) {
  const __m128i m1 = _mm_set1_epi8(0x55);
  const __m128i m2 = _mm_set1_epi8(0x33);
  const __m128i m4 = _mm_set1_epi8(0x0f);
  v = _mm_sub_epi8(v, _mm_and_si128(_mm_srli_epi64(v, 1), m1));
  v = _mm_add_epi8(_mm_and_si128(v, m2), _mm_and_si128(_mm_srli_epi64(v, 2), m2));
  v = _mm_and_si128(_mm_add_epi8(v, _mm_srli_epi64(v, 4)), m4);
  return _mm_sad_epu8(v, _mm_setzero_si128());
}

/// Costs of disparities d0, d0 + 1 as the 32-bit lanes 0 and 2.
inline __m128i two_costs(__m128i left, const std::uint64_t* right_at_x, int d0) {
  // Lanes of the load: right[x - d0 - 1], right[x - d0]; swapped to d0, d0 + 1.
  const __m128i r = _mm_loadu_si128(reinterpret_cast<const __m128i*>(right_at_x - d0 - 1));
  return popcount_epi64(_mm_xor_si128(left, _mm_shuffle_epi32(r, _MM_SHUFFLE(1, 0, 3, 2))));
}

inline __m128i eight_costs_epi16(__m128i left, const std::uint64_t* right_at_x, int d0) {
  const __m128i a = _mm_packs_epi32(two_costs(left, right_at_x, d0), two_costs(left, right_at_x, d0 + 2));
  const __m128i b =
      _mm_packs_epi32(two_costs(left, right_at_x, d0 + 4), two_costs(left, right_at_x, d0 + 6));
  return _mm_packs_epi32(a, b);
}

}  // namespace

void matching_cost_row_sse2(const std::uint64_t* left_census, const std::uint64_t* right_census,
                            int width_px, int disparities, std::uint8_t* cost) {
  for (int x = 0; x < width_px; ++x) {
    std::uint8_t* c = cost + static_cast<std::ptrdiff_t>(x) * disparities;
    if (x + 1 < disparities) {  // some disparities look left of the right image
      for (int d = 0; d < disparities; ++d) {
        c[d] = d <= x ? static_cast<std::uint8_t>(__builtin_popcountll(left_census[x] ^ right_census[x - d]))
                      : kOutsideCost;
      }
      continue;
    }
    const __m128i left = _mm_set1_epi64x(static_cast<long long>(left_census[x]));
    const std::uint64_t* right = right_census + x;
    for (int d = 0; d < disparities; d += 16) {
      const __m128i lo = eight_costs_epi16(left, right, d);
      const __m128i hi = eight_costs_epi16(left, right, d + 8);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(c + d), _mm_packus_epi16(lo, hi));
    }
  }
}

}  // namespace navbox::stereo

#else

namespace navbox::stereo {
void matching_cost_row_sse2(const std::uint64_t* left_census, const std::uint64_t* right_census,
                            int width_px, int disparities, std::uint8_t* cost) {
  matching_cost_row_scalar(left_census, right_census, width_px, disparities, cost);
}
}  // namespace navbox::stereo

#endif
