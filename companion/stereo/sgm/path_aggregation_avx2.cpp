// AVX2 path kernel: 32 disparities per vector, unsigned saturating bytes
// (this translation unit alone is compiled with -mavx2; it runs only after
// the run-time check). Disparity counts that are a multiple of 16 but not
// of 32 finish with one SSE2-width block.
#include <immintrin.h>

#include "companion/stereo/sgm/path_aggregation_rows.hpp"

namespace navbox::stereo {
namespace {

struct Avx2Kernel {
  template <int N>
  static void step(const std::uint8_t* const prev[N], const int prev_min[N], const int p2[N],
                   const std::uint8_t* cost, int p1, int disparities, std::uint8_t* const cur[N], int cur_min[N],
                   std::int16_t* sum, bool first_write) {
    const __m256i vp1 = _mm256_set1_epi8(static_cast<char>(p1));
    __m256i pmin[N], jump[N], vmin[N];
    for (int k = 0; k < N; ++k) {
      pmin[k] = _mm256_set1_epi8(static_cast<char>(prev_min[k]));
      jump[k] = _mm256_adds_epu8(pmin[k], _mm256_set1_epi8(static_cast<char>(p2[k])));
      vmin[k] = _mm256_set1_epi8(static_cast<char>(kPathCostGuard));
    }
    int d = 0;
    for (; d + 32 <= disparities; d += 32) {
      const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cost + d));
      __m256i lo = _mm256_setzero_si256(), hi = _mm256_setzero_si256();
      if (!first_write) {
        lo = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(sum + d));
        hi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(sum + d + 16));
      }
      for (int k = 0; k < N; ++k) {
        const std::uint8_t* q = prev[k] + d;
        const __m256i stay = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(q));
        const __m256i down = _mm256_adds_epu8(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(q - 1)), vp1);
        const __m256i up = _mm256_adds_epu8(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(q + 1)), vp1);
        const __m256i m = _mm256_min_epu8(_mm256_min_epu8(stay, jump[k]), _mm256_min_epu8(down, up));
        const __m256i v = _mm256_add_epi8(c, _mm256_sub_epi8(m, pmin[k]));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(cur[k] + d), v);
        vmin[k] = _mm256_min_epu8(vmin[k], v);
        lo = _mm256_add_epi16(lo, _mm256_cvtepu8_epi16(_mm256_castsi256_si128(v)));
        hi = _mm256_add_epi16(hi, _mm256_cvtepu8_epi16(_mm256_extracti128_si256(v, 1)));
      }
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(sum + d), lo);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(sum + d + 16), hi);
    }
    for (; d < disparities; d += 16) {  // a last block of 16
      const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(cost + d));
      __m256i acc = first_write ? _mm256_setzero_si256() : _mm256_loadu_si256(reinterpret_cast<const __m256i*>(sum + d));
      for (int k = 0; k < N; ++k) {
        const std::uint8_t* q = prev[k] + d;
        const __m128i p1x = _mm256_castsi256_si128(vp1);
        const __m128i stay = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
        const __m128i down = _mm_adds_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q - 1)), p1x);
        const __m128i up = _mm_adds_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q + 1)), p1x);
        const __m128i m =
            _mm_min_epu8(_mm_min_epu8(stay, _mm256_castsi256_si128(jump[k])), _mm_min_epu8(down, up));
        const __m128i v = _mm_add_epi8(c, _mm_sub_epi8(m, _mm256_castsi256_si128(pmin[k])));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(cur[k] + d), v);
        vmin[k] = _mm256_min_epu8(vmin[k], _mm256_set_m128i(v, v));
        acc = _mm256_add_epi16(acc, _mm256_cvtepu8_epi16(v));
      }
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(sum + d), acc);
    }
    for (int k = 0; k < N; ++k) {
      __m128i m = _mm_min_epu8(_mm256_castsi256_si128(vmin[k]), _mm256_extracti128_si256(vmin[k], 1));
      m = _mm_min_epu8(m, _mm_srli_epi16(m, 8));                 // bytes → 16-bit lanes
      m = _mm_minpos_epu16(_mm_and_si128(m, _mm_set1_epi16(0xff)));
      cur_min[k] = _mm_cvtsi128_si32(m) & 0xffff;
    }
  }
};

}  // namespace

void sweep_row_avx2(const SweepRow& row, const PathRowParams& params) {
  path_rows::sweep_row<Avx2Kernel>(row, params);
}
void horizontal_paths_avx2(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                           std::int16_t* sum, const PathRowParams& params) {
  path_rows::horizontal_paths<Avx2Kernel>(cost, image, scratch, sum, params);
}

}  // namespace navbox::stereo
