// AVX2 Hamming costs, 16 disparities per step: nibble-table population count
// (PSHUFB) of four right census vectors at a time, summed per 64-bit lane by
// PSADBW, the 16 counts gathered into disparity order by one more PSHUFB.
// Columns with disparities left of the right image use POPCNT per cost (this
// translation unit alone is compiled with -mavx2 -mpopcnt and only called
// after the run-time check of simd_path.cpp).
#include <immintrin.h>

#include <bit>

#include "companion/stereo/sgm/matching_cost.hpp"

namespace navbox::stereo {
namespace {

/// Byte k of lane j: the count of the k-th load's lane j (d = d0 + 4k + 3 - j).
inline __m256i four_loads(__m256i left, const std::uint64_t* right_at_x, int d0) {
  const __m256i nibbles = _mm256_setr_epi8(0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4, 0, 1, 1, 2, 1, 2, 2, 3,
                                           1, 2, 2, 3, 2, 3, 3, 4);
  const __m256i low4 = _mm256_set1_epi8(0x0f);
  __m256i combined = _mm256_setzero_si256();
  for (int k = 0; k < 4; ++k) {
    const __m256i r = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(right_at_x - d0 - 4 * k - 3));
    const __m256i t = _mm256_xor_si256(r, left);
    const __m256i counts =
        _mm256_add_epi8(_mm256_shuffle_epi8(nibbles, _mm256_and_si256(t, low4)),
                        _mm256_shuffle_epi8(nibbles, _mm256_and_si256(_mm256_srli_epi16(t, 4), low4)));
    combined = _mm256_or_si256(combined, _mm256_slli_epi64(_mm256_sad_epu8(counts, _mm256_setzero_si256()), 8 * k));
  }
  return combined;
}

}  // namespace

void matching_cost_row_avx2(const std::uint64_t* left_census, const std::uint64_t* right_census,
                            int width_px, int disparities, std::uint8_t* cost) {
  // Output byte o = d - d0 = 4k + 3 - j: lane 0 holds j = 0, 1 (o % 4 = 3, 2),
  // lane 1 holds j = 2, 3 (o % 4 = 1, 0); byte k of lane j sits at 8 (j % 2) + k.
  const __m256i gather = _mm256_setr_epi8(
      -1, -1, 8, 0, -1, -1, 9, 1, -1, -1, 10, 2, -1, -1, 11, 3,   // lane 0
      8, 0, -1, -1, 9, 1, -1, -1, 10, 2, -1, -1, 11, 3, -1, -1);  // lane 1
  for (int x = 0; x < width_px; ++x) {
    std::uint8_t* c = cost + static_cast<std::ptrdiff_t>(x) * disparities;
    const std::uint64_t left = left_census[x];
    if (x + 1 < disparities) {
      for (int d = 0; d < disparities; ++d) {
        c[d] = d <= x ? static_cast<std::uint8_t>(std::popcount(left ^ right_census[x - d])) : kOutsideCost;
      }
      continue;
    }
    const __m256i l = _mm256_set1_epi64x(static_cast<long long>(left));
    for (int d0 = 0; d0 < disparities; d0 += 16) {
      const __m256i r = _mm256_shuffle_epi8(four_loads(l, right_census + x, d0), gather);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(c + d0),
                       _mm_or_si128(_mm256_castsi256_si128(r), _mm256_extracti128_si256(r, 1)));
    }
  }
}

}  // namespace navbox::stereo
