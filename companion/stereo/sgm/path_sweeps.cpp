#include "companion/stereo/sgm/path_sweeps.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "companion/stereo/sgm/consistency_check.hpp"

namespace navbox::stereo {
namespace {
constexpr int kRowUntouched = 0;
constexpr int kRowFirstBusy = 1;
constexpr int kRowFirstDone = 2;

using Clock = std::chrono::steady_clock;
std::int64_t ns_since(Clock::time_point t0) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count();
}
}  // namespace

PathSweeps::PathSweeps(int width_px, int height_px, int disparities, const SgmOptions& options,
                       const SgmKernels& kernels)
    : width_px_(width_px),
      height_px_(height_px),
      disparities_(disparities),
      stride_(path_stride(disparities)),
      options_(options),
      kernels_(kernels),
      rules_{options.uniqueness_percent, options.subpixel},
      zero_path_(static_cast<std::size_t>(stride_), kPathCostGuard),
      row_state_(std::make_unique<std::atomic<int>[]>(static_cast<std::size_t>(height_px))) {
  for (int step = 0; step < 256; ++step) {
    p2_of_step_[step] = static_cast<std::uint8_t>(std::max(options.p1 + 1, options.p2_base / (step + 1)));
  }
  std::fill_n(zero_path_.begin() + kPathOffset, disparities, std::uint8_t{0});
  path_params_ = {width_px, disparities, options.p1, p2_of_step_, zero_path_.data() + kPathOffset};
  const auto w = static_cast<std::size_t>(width_px);
  for (Scratch& s : scratch_) {
    s.rows.assign(5 * w * static_cast<std::size_t>(stride_), kPathCostGuard);
    s.mins.assign(5 * w, 0);
    s.horizontal.assign(2 * static_cast<std::size_t>(stride_), kPathCostGuard);
    s.right_cost.assign(w + static_cast<std::size_t>(disparities), kSumGuard);
    s.right_disparity.assign(w + static_cast<std::size_t>(disparities), -1);
  }
  reset_rows();
}

void PathSweeps::reset_rows() {
  for (int y = 0; y < height_px_; ++y) row_state_[y].store(kRowUntouched, std::memory_order_relaxed);
}

PathSweeps::SweepTimes PathSweeps::run(int direction, const SweepFrame& frame) {
  Scratch& s = scratch_[direction > 0 ? 0 : 1];
  const int w = width_px_;
  const std::ptrdiff_t plane = static_cast<std::ptrdiff_t>(w) * disparities_;
  const std::ptrdiff_t row_bytes = static_cast<std::ptrdiff_t>(w) * stride_;
  // Path rows: 0/1 the diagonal path (from x-1) previous/current, 2/3 the straight one, 4 the
  // anti-diagonal one (from x+1) in place: pixel x reads slot x+1, which is written only after.
  std::uint8_t* rows = s.rows.data() + kPathOffset;
  std::uint8_t* mins = s.mins.data();
  int diag = 0;
  int straight = 2;
  SweepTimes times;

  for (int i = 0; i < height_px_; ++i) {
    const int y = direction > 0 ? i : height_px_ - 1 - i;
    int expected = kRowUntouched;
    const bool first = row_state_[y].compare_exchange_strong(expected, kRowFirstBusy, std::memory_order_acq_rel);
    if (!first) {
      while (row_state_[y].load(std::memory_order_acquire) != kRowFirstDone) std::this_thread::yield();
    }
    SweepRow row;
    row.cost = frame.cost + y * plane;
    row.image = frame.left.row(y);
    row.image_prev = i > 0 ? frame.left.row(y - direction) : nullptr;
    const int prev_index[3] = {diag, straight, 4};
    const int cur_index[3] = {diag ^ 1, straight ^ 1, 4};
    for (int k = 0; k < 3; ++k) {
      row.prev[k] = rows + prev_index[k] * row_bytes;
      row.prev_min[k] = mins + prev_index[k] * w;
      row.cur[k] = rows + cur_index[k] * row_bytes;
      row.cur_min[k] = mins + cur_index[k] * w;
    }
    row.sum = frame.sums + y * plane;
    row.first_write = first;
    kernels_.sweep_row(row, path_params_);
    diag ^= 1;
    straight ^= 1;

    if (first) {
      row_state_[y].store(kRowFirstDone, std::memory_order_release);
    } else {
      finish_row(y, frame, s, times);
    }
  }
  return times;
}

void PathSweeps::finish_row(int y, const SweepFrame& frame, Scratch& s, SweepTimes& times) {
  const int w = width_px_;
  const int nd = disparities_;
  const std::ptrdiff_t plane = static_cast<std::ptrdiff_t>(w) * nd;
  std::int16_t* sum_row = frame.sums + y * plane;
  const auto t0 = Clock::now();
  kernels_.horizontal_paths(frame.cost + y * plane, frame.left.row(y), s.horizontal.data(), sum_row, path_params_);
  const auto t1 = Clock::now();
  times.horizontal_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();

  mask_unreachable(sum_row, w, nd);
  std::fill(s.right_cost.begin(), s.right_cost.end(), kSumGuard);
  std::fill(s.right_disparity.begin(), s.right_disparity.end(), std::int16_t{-1});
  std::int16_t* disparity = frame.disparity.row(y);
  kernels_.select_row(sum_row, w, nd, rules_, disparity, s.right_cost.data() + nd, s.right_disparity.data() + nd);
  if (options_.lr_max_diff_px >= 0) {
    check_left_right_row(disparity, w, s.right_disparity.data() + nd, options_.lr_max_diff_px);
  }
  times.winner_ns += ns_since(t1);
}

}  // namespace navbox::stereo
