// Semi-Global Matching of a rectified 8-bit grey pair (thesis Paper 3 §4.2;
// Hirschmüller 2008): Census 9×7 and Hamming cost, 8 paths with P1 and an
// intensity-adaptive P2, winner-takes-all with uniqueness and sub-pixel
// parabola, left–right check, small-segment filter.
//
// Two calls: construct for an image size, a disparity count and options —
// every buffer and the worker threads are made there — then match() any
// number of pairs of that size; match() allocates nothing.
//
//   navbox::stereo::SgmMatcher sgm(752, 480, 128, {.threads = 2});
//   sgm.match(left, right, disparity);   // disparity: 16 × px, or invalid
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "companion/stereo/sgm/image_view.hpp"
#include "companion/stereo/sgm/path_sweeps.hpp"
#include "companion/stereo/sgm/segment_filter.hpp"
#include "companion/stereo/sgm/sgm_kernels.hpp"
#include "companion/stereo/sgm/sgm_options.hpp"
#include "companion/stereo/sgm/worker_pool.hpp"

namespace navbox::stereo {

/// Wall-clock times of the last match(), in milliseconds. The aggregation
/// and the winner-takes-all run fused row by row (path_sweeps.hpp):
/// wta_lr_ms is the sweeps' time in winner-takes-all and left–right check
/// (per sweep thread), aggregation_ms the rest of the sweeps' wall time.
struct SgmStageTimes {
  double census_ms = 0.0;
  double cost_ms = 0.0;
  double aggregation_ms = 0.0;
  double wta_lr_ms = 0.0;
  double segment_ms = 0.0;
  double total_ms = 0.0;
};

enum class MatchStatus { kOk, kSizeMismatch };

class SgmMatcher {
 public:
  /// Throws std::invalid_argument with check_sgm_setup()'s message.
  SgmMatcher(int width_px, int height_px, int disparities, const SgmOptions& options = {});

  /// Writes the left view's disparities (16 × px, kInvalidDisparityX16 where
  /// none). All three images must have the constructed size.
  MatchStatus match(const GreyImageView& left, const GreyImageView& right,
                    const DisparityX16View& disparity);

  [[nodiscard]] const SgmStageTimes& last_stage_times() const { return times_; }
  [[nodiscard]] SimdPath simd_path() const { return kernels_.path; }
  [[nodiscard]] int threads() const { return pool_.threads(); }
  [[nodiscard]] int width_px() const { return width_px_; }
  [[nodiscard]] int height_px() const { return height_px_; }
  [[nodiscard]] int disparities() const { return disparities_; }

 private:
  int width_px_;
  int height_px_;
  int disparities_;
  SgmOptions options_;
  SgmKernels kernels_;
  std::vector<std::uint64_t> census_left_;
  std::vector<std::uint64_t> census_right_;
  std::vector<std::uint8_t> cost_;
  std::vector<std::int16_t> sums_;
  PathSweeps sweeps_;
  SegmentFilter segment_filter_;
  WorkerPool pool_;
  SgmStageTimes times_;
};

/// The message for a status other than kOk.
[[nodiscard]] const char* describe(MatchStatus status);

}  // namespace navbox::stereo
