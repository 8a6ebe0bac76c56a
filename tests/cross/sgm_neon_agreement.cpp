// The SGM matcher's NEON path against its scalar reference, end to end on a
// random texture shifted by known disparities, for an ARM build run where
// GoogleTest is not at hand (a cross build under qemu-user, see
// check_sgm_neon.sh). Exit status 0: bit-identical; 1: a difference; 77: this
// build or CPU has no NEON path.
#include <cstdio>
#include <cstdint>
#include <random>
#include <vector>

#include "companion/stereo/sgm/sgm_matcher.hpp"

int main() {
  using namespace navbox::stereo;
  if (!simd_path_available(SimdPath::kNeon)) {
    std::puts("sgm-neon-agreement: no NEON path in this build or on this CPU");
    return 77;
  }
  constexpr int kW = 160, kH = 96, kD = 64;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> texture((kW + kD) * kH);
  for (auto& v : texture) v = std::uint8_t(byte(rng));
  // Right view: the texture; left view: shifted by a disparity that steps
  // from 5 px (left half) to 23 px (right half).
  std::vector<std::uint8_t> left(kW * kH), right(kW * kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const int d = x < kW / 2 ? 5 : 23;
      right[y * kW + x] = texture[y * (kW + kD) + x + kD];
      left[y * kW + x] = texture[y * (kW + kD) + x + kD - d];
    }
  }
  const GreyImageView l{left.data(), kW, kH, kW}, r{right.data(), kW, kH, kW};
  int differences = 0;
  for (int threads : {1, 2}) {
    std::vector<std::int16_t> want(kW * kH), got(kW * kH);
    SgmMatcher scalar(kW, kH, kD, {.threads = threads, .simd = SimdPath::kScalar});
    SgmMatcher neon(kW, kH, kD, {.threads = threads, .simd = SimdPath::kNeon});
    scalar.match(l, r, {want.data(), kW, kH, kW});
    neon.match(l, r, {got.data(), kW, kH, kW});
    int valid = 0;
    for (int i = 0; i < kW * kH; ++i) {
      differences += want[i] != got[i];
      valid += want[i] != kInvalidDisparityX16;
    }
    std::printf("sgm-neon-agreement: %d thread(s): %d of %d pixels differ, %d valid\n", threads,
                differences, kW * kH, valid);
  }
  return differences == 0 ? 0 : 1;
}
