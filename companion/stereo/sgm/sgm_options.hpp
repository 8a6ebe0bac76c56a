// The matcher's parameters (Hirschmüller's SGM with Census 9×7): penalties,
// uniqueness, sub-pixel refinement, left–right check and the small-segment
// filter, each with its unit. check_sgm_setup() says what is wrong with a
// size / disparity count / options triple in words a user can act on.
#pragma once

#include <string>

#include "companion/stereo/sgm/simd_path.hpp"

namespace navbox::stereo {

struct SgmOptions {
  /// Penalty of a ±1 px disparity change between path neighbours.
  int p1 = 10;
  /// Penalty of a larger change at zero intensity step; the penalty used is
  /// max(p1 + 1, p2_base / (|I(p) - I(p - r)| + 1)) (intensity-adaptive P2).
  int p2_base = 120;
  /// Winner-takes-all uniqueness: the best aggregated cost must beat every
  /// disparity further than 1 px away by this margin in percent.
  int uniqueness_percent = 10;
  /// Parabola through the costs around the winner (1/16 px); off: integers.
  bool subpixel = true;
  /// Left–right consistency tolerance in pixels; negative: no check.
  int lr_max_diff_px = 1;
  /// Connected regions (4-neighbourhood, steps ≤ segment_max_step_px) with
  /// fewer pixels than this become invalid; 0: no segment filter.
  int segment_min_size_px = 100;
  int segment_max_step_px = 1;
  /// Threads of the fixed pool, the calling thread included (1 or more).
  int threads = 1;
  SimdPath simd = SimdPath::kAuto;
};

/// Largest p2_base: keeps every path cost inside 8 bits (64 + 191 = 255).
inline constexpr int kMaxP2Base = 191;
/// Largest disparity count of the matcher.
inline constexpr int kMaxDisparities = 256;

/// Empty if the matcher can be built for this image size, disparity count and
/// options; otherwise what is wrong and what to do.
[[nodiscard]] std::string check_sgm_setup(int width_px, int height_px, int disparities,
                                          const SgmOptions& options);

}  // namespace navbox::stereo
