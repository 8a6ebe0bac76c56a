#include "companion/stereo/sgm/sgm_matcher.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace navbox::stereo {
namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

const SgmOptions& checked(int width_px, int height_px, int disparities, const SgmOptions& options) {
  if (const std::string error = check_sgm_setup(width_px, height_px, disparities, options); !error.empty()) {
    throw std::invalid_argument(error);
  }
  return options;
}

/// Rows [begin, end) of thread index of count.
std::pair<int, int> stripe(int rows, int index, int count) {
  return {rows * index / count, rows * (index + 1) / count};
}

}  // namespace

SgmMatcher::SgmMatcher(int width_px, int height_px, int disparities, const SgmOptions& options)
    : width_px_(width_px),
      height_px_(height_px),
      disparities_(disparities),
      options_(checked(width_px, height_px, disparities, options)),
      kernels_(sgm_kernels(options.simd)),
      census_left_(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px)),
      census_right_(census_left_.size()),
      cost_(census_left_.size() * static_cast<std::size_t>(disparities)),
      sums_(cost_.size()),
      sweeps_(width_px, height_px, disparities, options_, kernels_),
      segment_filter_(width_px, height_px),
      pool_(options.threads) {}

MatchStatus SgmMatcher::match(const GreyImageView& left, const GreyImageView& right,
                              const DisparityX16View& disparity) {
  const auto same_size = [this](int w, int h) { return w == width_px_ && h == height_px_; };
  if (!same_size(left.width_px, left.height_px) || !same_size(right.width_px, right.height_px) ||
      !same_size(disparity.width_px, disparity.height_px)) {
    return MatchStatus::kSizeMismatch;
  }
  const auto t0 = Clock::now();
  auto census = [&](int index, int count) {
    const auto [y0, y1] = stripe(height_px_, index, count);
    kernels_.census_rows(left, y0, y1, census_left_.data());
    kernels_.census_rows(right, y0, y1, census_right_.data());
  };
  pool_.run(census);
  const auto t1 = Clock::now();

  auto cost = [&](int index, int count) {
    const auto [y0, y1] = stripe(height_px_, index, count);
    const auto row_px = static_cast<std::ptrdiff_t>(width_px_);
    for (int y = y0; y < y1; ++y) {
      kernels_.matching_cost_row(census_left_.data() + y * row_px, census_right_.data() + y * row_px,
                                 width_px_, disparities_, cost_.data() + y * row_px * disparities_);
    }
  };
  pool_.run(cost);
  const auto t2 = Clock::now();

  sweeps_.reset_rows();
  const SweepFrame frame{left, cost_.data(), sums_.data(), disparity};
  PathSweeps::SweepTimes sweep_times[2];
  auto sweep = [&](int index, int count) {
    if (count == 1) {
      sweep_times[0] = sweeps_.run(+1, frame);
      sweep_times[1] = sweeps_.run(-1, frame);
    } else if (index < 2) {
      sweep_times[index] = sweeps_.run(index == 0 ? +1 : -1, frame);
    }
  };
  const int sweep_threads = std::min(pool_.threads(), 2);
  pool_.run(sweep);
  const auto t3 = Clock::now();

  segment_filter_.apply(disparity, options_.segment_min_size_px,
                        options_.segment_max_step_px * kDisparityScale);
  const auto t4 = Clock::now();

  const double sweep_ms = ms_between(t2, t3);
  times_.census_ms = ms_between(t0, t1);
  times_.cost_ms = ms_between(t1, t2);
  const double winner_ns = static_cast<double>(sweep_times[0].winner_ns + sweep_times[1].winner_ns);
  times_.wta_lr_ms = std::min(sweep_ms, winner_ns * 1e-6 / sweep_threads);
  times_.aggregation_ms = sweep_ms - times_.wta_lr_ms;
  times_.segment_ms = ms_between(t3, t4);
  times_.total_ms = ms_between(t0, t4);
  return MatchStatus::kOk;
}

const char* describe(MatchStatus status) {
  switch (status) {
    case MatchStatus::kOk: return "ok";
    case MatchStatus::kSizeMismatch:
      return "image size differs from the size the matcher was built for: build a matcher for this size";
  }
  return "?";
}

}  // namespace navbox::stereo
