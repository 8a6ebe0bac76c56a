// SSE2 census: 16 pixels at a time. Each window offset gives a byte mask
// (neighbour > centre, unsigned compare by flipping the sign bit); eight
// offsets are OR-ed into one byte per pixel (bit j for offset 8g + j), and the
// eight bytes of a pixel are gathered into its 64-bit vector by an 8×16 byte
// transpose (unpack 8 → 16 → 32 bit).
#include "companion/stereo/sgm/census_transform.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>

namespace navbox::stereo {
namespace {

void census_16_pixels(const std::uint8_t* const rows[7], int x, std::uint64_t* out) {
  const __m128i sign = _mm_set1_epi8(static_cast<char>(0x80));
  const __m128i centre = _mm_xor_si128(
      _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[kCensusHalfHeightPx] + x)), sign);
  __m128i bytes[8];
  for (auto& b : bytes) b = _mm_setzero_si128();
  int k = 0;
  for (int r = 0; r < 7; ++r) {
    for (int dx = -kCensusHalfWidthPx; dx <= kCensusHalfWidthPx; ++dx) {
      if (r == kCensusHalfHeightPx && dx == 0) continue;
      const __m128i nb = _mm_xor_si128(
          _mm_loadu_si128(reinterpret_cast<const __m128i*>(rows[r] + x + dx)), sign);
      const __m128i bit = _mm_set1_epi8(static_cast<char>(1 << (k & 7)));
      bytes[k >> 3] = _mm_or_si128(bytes[k >> 3], _mm_and_si128(_mm_cmpgt_epi8(nb, centre), bit));
      ++k;
    }
  }
  // Transpose: pixel i's census = bytes[0][i] .. bytes[7][i].
  __m128i t[8];
  for (int g = 0; g < 4; ++g) {
    t[2 * g] = _mm_unpacklo_epi8(bytes[2 * g], bytes[2 * g + 1]);      // pixels 0..7
    t[2 * g + 1] = _mm_unpackhi_epi8(bytes[2 * g], bytes[2 * g + 1]);  // pixels 8..15
  }
  // u: bytes 0..3, w: bytes 4..7; index = group of 4 pixels.
  const __m128i u[4] = {_mm_unpacklo_epi16(t[0], t[2]), _mm_unpackhi_epi16(t[0], t[2]),
                        _mm_unpacklo_epi16(t[1], t[3]), _mm_unpackhi_epi16(t[1], t[3])};
  const __m128i w[4] = {_mm_unpacklo_epi16(t[4], t[6]), _mm_unpackhi_epi16(t[4], t[6]),
                        _mm_unpacklo_epi16(t[5], t[7]), _mm_unpackhi_epi16(t[5], t[7])};
  auto* dst = reinterpret_cast<__m128i*>(out);
  for (int q = 0; q < 4; ++q) {
    _mm_storeu_si128(dst + 2 * q, _mm_unpacklo_epi32(u[q], w[q]));
    _mm_storeu_si128(dst + 2 * q + 1, _mm_unpackhi_epi32(u[q], w[q]));
  }
}

}  // namespace

void census_rows_sse2(const GreyImageView& img, int y0, int y1, std::uint64_t* census) {
  const int w = img.width_px;
  for (int y = y0; y < y1; ++y) {
    const std::uint8_t* rows[7];
    census_window_rows(img, y, rows);
    std::uint64_t* out = census + static_cast<std::ptrdiff_t>(y) * w;
    int x = 0;
    for (; x < kCensusHalfWidthPx; ++x) out[x] = census_pixel(rows, x, w);
    for (; x + 16 + kCensusHalfWidthPx <= w; x += 16) census_16_pixels(rows, x, out + x);
    for (; x < w; ++x) out[x] = census_pixel(rows, x, w);
  }
}

}  // namespace navbox::stereo

#else

namespace navbox::stereo {
void census_rows_sse2(const GreyImageView& img, int y0, int y1, std::uint64_t* census) {
  census_rows_scalar(img, y0, y1, census);
}
}  // namespace navbox::stereo

#endif
