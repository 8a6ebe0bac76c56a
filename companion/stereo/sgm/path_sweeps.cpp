#include "companion/stereo/sgm/path_sweeps.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <thread>

#include "companion/stereo/sgm/consistency_check.hpp"

namespace navbox::stereo {
namespace {
constexpr int kRowUntouched = 0;
constexpr int kRowFirstBusy = 1;
constexpr int kRowFirstDone = 2;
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
    p2_of_step_[step] = static_cast<std::int16_t>(std::max(options.p1 + 1, options.p2_base / (step + 1)));
  }
  std::fill_n(zero_path_.begin() + kPathOffset, disparities, std::int16_t{0});
  const auto w = static_cast<std::size_t>(width_px);
  for (Scratch& s : scratch_) {
    s.rows.assign(6 * w * static_cast<std::size_t>(stride_), kPathCostGuard);
    s.mins.assign(6 * w, 0);
    s.horizontal.assign(2 * static_cast<std::size_t>(stride_), kPathCostGuard);
    s.right_cost.assign(w + static_cast<std::size_t>(disparities), kPathCostGuard);
    s.right_disparity.assign(w + static_cast<std::size_t>(disparities), -1);
  }
  reset_rows();
}

void PathSweeps::reset_rows() {
  for (int y = 0; y < height_px_; ++y) row_state_[y].store(kRowUntouched, std::memory_order_relaxed);
}

std::int64_t PathSweeps::run(int direction, const SweepFrame& frame) {
  Scratch& s = scratch_[direction > 0 ? 0 : 1];
  const int w = width_px_;
  const int nd = disparities_;
  const std::ptrdiff_t row_elems = static_cast<std::ptrdiff_t>(w) * stride_;
  std::int16_t* prev_rows = s.rows.data();
  std::int16_t* cur_rows = s.rows.data() + 3 * row_elems;
  int* prev_mins = s.mins.data();
  int* cur_mins = s.mins.data() + 3 * w;
  const std::int16_t* zero = zero_path_.data() + kPathOffset;
  std::int64_t finish_ns = 0;

  for (int i = 0; i < height_px_; ++i) {
    const int y = direction > 0 ? i : height_px_ - 1 - i;
    int expected = kRowUntouched;
    const bool first = row_state_[y].compare_exchange_strong(expected, kRowFirstBusy, std::memory_order_acq_rel);
    if (!first) {
      while (row_state_[y].load(std::memory_order_acquire) != kRowFirstDone) std::this_thread::yield();
    }
    std::int16_t* sum_row = frame.sums + static_cast<std::ptrdiff_t>(y) * w * nd;
    if (first) std::fill(sum_row, sum_row + static_cast<std::ptrdiff_t>(w) * nd, std::int16_t{0});
    const std::uint8_t* cost_row = frame.cost + static_cast<std::ptrdiff_t>(y) * w * nd;
    const std::uint8_t* img = frame.left.row(y);
    const std::uint8_t* img_prev = i > 0 ? frame.left.row(y - direction) : nullptr;

    for (int x = 0; x < w; ++x) {
      for (int r = 0; r < 3; ++r) {
        const int xp = x + r - 1;  // the path's previous pixel: row y - direction, column xp
        const std::int16_t* prev = zero;
        int prev_min = 0;
        int p2 = p2_of_step_[0];
        if (img_prev != nullptr && xp >= 0 && xp < w) {
          prev = prev_rows + r * row_elems + static_cast<std::ptrdiff_t>(xp) * stride_ + kPathOffset;
          prev_min = prev_mins[r * w + xp];
          p2 = p2_of_step_[std::abs(img[x] - img_prev[xp])];
        }
        cur_mins[r * w + x] = kernels_.aggregate_step(
            prev, prev_min, cost_row + static_cast<std::ptrdiff_t>(x) * nd, options_.p1, p2, nd,
            cur_rows + r * row_elems + static_cast<std::ptrdiff_t>(x) * stride_ + kPathOffset,
            sum_row + static_cast<std::ptrdiff_t>(x) * nd);
      }
    }
    std::swap(prev_rows, cur_rows);
    std::swap(prev_mins, cur_mins);

    if (first) {
      row_state_[y].store(kRowFirstDone, std::memory_order_release);
    } else {
      const auto t0 = std::chrono::steady_clock::now();
      finish_row(y, frame, s);
      finish_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
    }
  }
  return finish_ns;
}

int PathSweeps::horizontal_path(int y, int direction, const SweepFrame& frame, Scratch& s) {
  const int w = width_px_;
  const int nd = disparities_;
  std::int16_t* sum_row = frame.sums + static_cast<std::ptrdiff_t>(y) * w * nd;
  const std::uint8_t* cost_row = frame.cost + static_cast<std::ptrdiff_t>(y) * w * nd;
  const std::uint8_t* img = frame.left.row(y);
  const std::int16_t* prev = zero_path_.data() + kPathOffset;
  int prev_min = 0;
  for (int i = 0; i < w; ++i) {
    const int x = direction > 0 ? i : w - 1 - i;
    const int p2 = i > 0 ? p2_of_step_[std::abs(img[x] - img[x - direction])] : p2_of_step_[0];
    std::int16_t* cur = s.horizontal.data() + (i & 1) * stride_ + kPathOffset;
    prev_min = kernels_.aggregate_step(prev, prev_min, cost_row + static_cast<std::ptrdiff_t>(x) * nd,
                                       options_.p1, p2, nd, cur, sum_row + static_cast<std::ptrdiff_t>(x) * nd);
    prev = cur;
  }
  return prev_min;
}

void PathSweeps::finish_row(int y, const SweepFrame& frame, Scratch& s) {
  const int w = width_px_;
  const int nd = disparities_;
  horizontal_path(y, +1, frame, s);
  horizontal_path(y, -1, frame, s);
  std::int16_t* sum_row = frame.sums + static_cast<std::ptrdiff_t>(y) * w * nd;
  mask_unreachable(sum_row, w, nd);
  std::fill(s.right_cost.begin(), s.right_cost.end(), kPathCostGuard);
  std::fill(s.right_disparity.begin(), s.right_disparity.end(), std::int16_t{-1});
  std::int16_t* disparity = frame.disparity.row(y);
  kernels_.select_row(sum_row, w, nd, rules_, disparity, s.right_cost.data() + nd,
                      s.right_disparity.data() + nd);
  if (options_.lr_max_diff_px >= 0) {
    check_left_right_row(disparity, w, s.right_disparity.data() + nd, options_.lr_max_diff_px);
  }
}

}  // namespace navbox::stereo
