// The 8 paths of SGM in two sweeps over the image (Hirschmüller 2008 §4.3):
// the downward sweep carries the paths from the top-left, top and top-right
// neighbours, the upward sweep those from the bottom-left, bottom and
// bottom-right. Each row's aggregated sum is written by whichever sweep
// reaches the row first; the sweep that reaches it second adds its three
// paths, then runs the row's left-to-right and right-to-left paths, the
// winner-takes-all with the right view's diagonal and the left–right check,
// while the row is still in cache. With two or more threads the sweeps run
// concurrently and meet in the middle (a per-row flag orders the two writes);
// with one thread they run one after the other.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "companion/stereo/sgm/image_view.hpp"
#include "companion/stereo/sgm/sgm_kernels.hpp"
#include "companion/stereo/sgm/sgm_options.hpp"

namespace navbox::stereo {

struct SweepFrame {
  GreyImageView left;             // intensities for the adaptive P2
  const std::uint8_t* cost;       // height × width × disparities
  std::int16_t* sums;             // height × width × disparities
  DisparityX16View disparity;     // the left view's result rows
};

class PathSweeps {
 public:
  PathSweeps(int width_px, int height_px, int disparities, const SgmOptions& options,
             const SgmKernels& kernels);

  /// Before each frame: no row has been reached by either sweep.
  void reset_rows();
  struct SweepTimes {
    std::int64_t horizontal_ns = 0;  // the rows' left-to-right and right-to-left paths
    std::int64_t winner_ns = 0;      // the rows' winner-takes-all and left–right check
  };
  /// Runs one sweep: direction +1 downward, -1 upward.
  SweepTimes run(int direction, const SweepFrame& frame);

 private:
  struct Scratch {
    std::vector<std::uint8_t> rows;   // path rows: diagonal and straight ×2 (previous, current), anti-diagonal ×1
    std::vector<std::uint8_t> mins;   // the same rows' per-pixel minima
    std::vector<std::uint8_t> horizontal;  // 2 pixels' path costs of a horizontal path
    std::vector<std::int16_t> right_cost;  // disparities + width
    std::vector<std::int16_t> right_disparity;
  };

  void finish_row(int y, const SweepFrame& frame, Scratch& s, SweepTimes& times);

  int width_px_;
  int height_px_;
  int disparities_;
  int stride_;
  SgmOptions options_;
  SgmKernels kernels_;
  WinnerRules rules_;
  PathRowParams path_params_;
  std::uint8_t p2_of_step_[256];
  std::vector<std::uint8_t> zero_path_;
  Scratch scratch_[2];
  std::unique_ptr<std::atomic<int>[]> row_state_;
};

}  // namespace navbox::stereo
