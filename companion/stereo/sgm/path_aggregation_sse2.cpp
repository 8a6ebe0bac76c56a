// SSE2 path kernel: 16 disparities per vector, unsigned saturating bytes.
#include "companion/stereo/sgm/path_aggregation_rows.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>

namespace navbox::stereo {
namespace {

struct Sse2Kernel {
  template <int N>
  static void step(const std::uint8_t* const prev[N], const int prev_min[N], const int p2[N],
                   const std::uint8_t* cost, int p1, int disparities, std::uint8_t* const cur[N], int cur_min[N],
                   std::int16_t* sum, bool first_write) {
    const __m128i vp1 = _mm_set1_epi8(static_cast<char>(p1));
    const __m128i zero = _mm_setzero_si128();
    __m128i pmin[N], jump[N], vmin[N];
    for (int k = 0; k < N; ++k) {
      pmin[k] = _mm_set1_epi8(static_cast<char>(prev_min[k]));
      jump[k] = _mm_adds_epu8(pmin[k], _mm_set1_epi8(static_cast<char>(p2[k])));
      vmin[k] = _mm_set1_epi8(static_cast<char>(kPathCostGuard));
    }
    for (int d = 0; d < disparities; d += 16) {
      const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(cost + d));
      __m128i lo = zero, hi = zero;
      if (!first_write) {
        lo = _mm_loadu_si128(reinterpret_cast<const __m128i*>(sum + d));
        hi = _mm_loadu_si128(reinterpret_cast<const __m128i*>(sum + d + 8));
      }
      for (int k = 0; k < N; ++k) {
        const std::uint8_t* q = prev[k] + d;
        const __m128i stay = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
        const __m128i down = _mm_adds_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q - 1)), vp1);
        const __m128i up = _mm_adds_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q + 1)), vp1);
        const __m128i m = _mm_min_epu8(_mm_min_epu8(stay, jump[k]), _mm_min_epu8(down, up));
        const __m128i v = _mm_add_epi8(c, _mm_sub_epi8(m, pmin[k]));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(cur[k] + d), v);
        vmin[k] = _mm_min_epu8(vmin[k], v);
        lo = _mm_add_epi16(lo, _mm_unpacklo_epi8(v, zero));
        hi = _mm_add_epi16(hi, _mm_unpackhi_epi8(v, zero));
      }
      _mm_storeu_si128(reinterpret_cast<__m128i*>(sum + d), lo);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(sum + d + 8), hi);
    }
    for (int k = 0; k < N; ++k) {
      __m128i m = vmin[k];
      m = _mm_min_epu8(m, _mm_srli_si128(m, 8));
      m = _mm_min_epu8(m, _mm_srli_si128(m, 4));
      m = _mm_min_epu8(m, _mm_srli_si128(m, 2));
      m = _mm_min_epu8(m, _mm_srli_si128(m, 1));
      cur_min[k] = _mm_cvtsi128_si32(m) & 0xff;
    }
  }
};

}  // namespace

void sweep_row_sse2(const SweepRow& row, const PathRowParams& params) {
  path_rows::sweep_row<Sse2Kernel>(row, params);
}
void horizontal_paths_sse2(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                           std::int16_t* sum, const PathRowParams& params) {
  path_rows::horizontal_paths<Sse2Kernel>(cost, image, scratch, sum, params);
}

}  // namespace navbox::stereo

#else

namespace navbox::stereo {
void sweep_row_sse2(const SweepRow& row, const PathRowParams& params) { sweep_row_scalar(row, params); }
void horizontal_paths_sse2(const std::uint8_t* cost, const std::uint8_t* image, std::uint8_t* scratch,
                           std::int16_t* sum, const PathRowParams& params) {
  horizontal_paths_scalar(cost, image, scratch, sum, params);
}
}  // namespace navbox::stereo

#endif
