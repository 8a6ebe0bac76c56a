#include "companion/stereo/daemon/stereo_loop.hpp"

#include <time.h>

#include <cinttypes>
#include <cstdio>

#include "companion/stereo/daemon/disparity_density.hpp"
#include "hal/linux/monotonic_deadline.hpp"

namespace navbox::stereo {
namespace {

double ms_since(std::int64_t t_ns, std::int64_t now_ns) { return double(now_ns - t_ns) * 1e-6; }

/// A header on the frame's pixels (no copy, no allocation).
cv::Mat raw_image(const hal::ImageFrame& f) {
  return cv::Mat(int(f.format.height_px), int(f.format.width_px), CV_8UC1,
                 const_cast<std::uint8_t*>(f.pixels.data()), f.format.stride_bytes);
}

GreyImageView grey_view_of(const cv::Mat& m) {
  return {m.data, m.cols, m.rows, std::ptrdiff_t(m.step[0])};
}

}  // namespace

StereoLoop::StereoLoop(StereoFrameSource& source, const StereoRectifier& rectifier,
                       DisparityBackend& backend, std::span<StereoOutput* const> outputs,
                       const StereoLoopOptions& options)
    : source_(source),
      rectifier_(rectifier),
      backend_(backend),
      outputs_(outputs.begin(), outputs.end()),
      options_(options),
      size_(rectifier.image_size()),
      series_(options.series_capacity) {
  const int slot_count = backend.pipeline_depth() + 1;
  slots_.resize(std::size_t(slot_count));
  for (Slot& s : slots_) {
    s.left_rect.create(size_, CV_8UC1);
    s.right_rect.create(size_, CV_8UC1);
  }
  free_slots_.reserve(slots_.size());
  for (int i = slot_count - 1; i >= 0; --i) free_slots_.push_back(i);
  in_flight_.assign(slots_.size(), -1);
  disparity_.assign(std::size_t(size_.area()), kInvalidDisparityX16);
  start_ns_ = last_progress_ns_ = hal::linux_port::monotonic_now_ns();
}

bool StereoLoop::usable_format(const hal::ImageFrame& f) const {
  return f.format.pixel == hal::PixelFormat::kGrey8 && int(f.format.width_px) == size_.width &&
         int(f.format.height_px) == size_.height && f.format.stride_bytes >= f.format.width_px &&
         f.pixels.data() != nullptr &&
         f.pixels.size() >= std::size_t(f.format.stride_bytes) * f.format.height_px;
}

void StereoLoop::drop(LossReason reason, const StereoFramePair& pair) {
  counters_.count(reason);
  source_.release(pair);
}

void StereoLoop::capture_and_rectify() {
  const std::int64_t timeout_ns = in_flight_count_ > 0 ? 0 : options_.source_timeout_ns;
  StereoFramePair pair;
  const std::int64_t next_ns = hal::linux_port::monotonic_now_ns();
  const FrameSourceStatus status = source_.next(timeout_ns, pair);
  switch (status) {
    case FrameSourceStatus::kTimeout:
      if (timeout_ns > 0) ++counters_.source_timeouts;
      return;
    case FrameSourceStatus::kEndOfStream:
      source_ended_ = true;
      return;
    case FrameSourceStatus::kError:
      counters_.count(LossReason::kSourceError);
      std::fprintf(stderr, "navbox-stereo: %s source: %s (pair dropped)\n", source_.name(),
                   source_.error_detail());
      return;
    case FrameSourceStatus::kPair:
      break;
  }
  ++counters_.pairs_in;
  if (options_.max_pairs > 0 && counters_.pairs_in >= options_.max_pairs) source_ended_ = true;
  const std::int64_t now_ns = hal::linux_port::monotonic_now_ns();
  series_.capture_ms.add(ms_since(next_ns, now_ns));
  if (last_pair_ns_ >= 0 && ms_since(last_pair_ns_, now_ns) > counters_.longest_source_gap_ms) {
    counters_.longest_source_gap_ms = ms_since(last_pair_ns_, now_ns);
  }
  last_pair_ns_ = now_ns;

  if (!usable_format(pair.left) || !usable_format(pair.right)) {
    if (!bad_format_logged_) {
      bad_format_logged_ = true;
      std::fprintf(
          stderr,
          "navbox-stereo: frames of %ux%u / %ux%u px (stride %u / %u) from the %s source, but the "
          "calibration is for %dx%d px 8-bit grey: such pairs are dropped; give the calibration of "
          "this camera pair\n",
          pair.left.format.width_px, pair.left.format.height_px, pair.right.format.width_px,
          pair.right.format.height_px, pair.left.format.stride_bytes,
          pair.right.format.stride_bytes, source_.name(), size_.width, size_.height);
    }
    drop(LossReason::kBadFormat, pair);
    return;
  }
  if (pair.left.info.trigger_seq != pair.right.info.trigger_seq) {
    drop(LossReason::kTriggerMismatch, pair);
    return;
  }
  switch (trigger_order_.accept(pair.left.info.trigger_seq)) {
    case TriggerVerdict::kDuplicate:
      drop(LossReason::kDuplicateTrigger, pair);
      return;
    case TriggerVerdict::kOutOfOrder:
      drop(LossReason::kOutOfOrderTrigger, pair);
      return;
    case TriggerVerdict::kNext:
    case TriggerVerdict::kAfterGap:
      counters_.missing_triggers = trigger_order_.missing();
      break;
  }

  const int index = free_slots_.back();
  free_slots_.pop_back();
  Slot& slot = slots_[std::size_t(index)];
  const std::int64_t t0_ns = hal::linux_port::monotonic_now_ns();
  rectifier_.rectify_left(raw_image(pair.left), slot.left_rect);
  rectifier_.rectify_right(raw_image(pair.right), slot.right_rect);
  series_.rectify_ms.add(ms_since(t0_ns, hal::linux_port::monotonic_now_ns()));
  slot.trigger_seq = pair.left.info.trigger_seq;
  slot.exposure_start_ns = pair.left.info.exposure_start_ns;
  slot.trigger_monotonic_ns = pair.trigger_monotonic_ns;
  source_.release(pair);
  staged_ = index;
}

bool StereoLoop::submit_staged() {
  Slot& slot = slots_[std::size_t(staged_)];
  const RectifiedPair pair{slot.trigger_seq, slot.exposure_start_ns, grey_view_of(slot.left_rect),
                           grey_view_of(slot.right_rect)};
  const BackendStatus status = backend_.submit(pair);
  if (status == BackendStatus::kBusy) return false;  // collect first
  const int index = staged_;
  staged_ = -1;
  switch (status) {
    case BackendStatus::kOk:
      in_flight_[std::size_t((in_flight_head_ + in_flight_count_) % int(in_flight_.size()))] =
          index;
      ++in_flight_count_;
      if (backend_down_) {
        backend_down_ = false;
        std::fprintf(stderr, "navbox-stereo: the %s disparity backend takes pairs again\n",
                     backend_.name());
      }
      return true;
    case BackendStatus::kDown:
      free_slots_.push_back(index);
      counters_.count(LossReason::kBackendDown);
      backend_went_down();
      return true;
    default:
      free_slots_.push_back(index);
      counters_.count(LossReason::kBackendError);
      std::fprintf(stderr, "navbox-stereo: the %s backend refused trigger %" PRIu64 ": %s\n",
                   backend_.name(), slot.trigger_seq, describe(status));
      return true;
  }
}

void StereoLoop::backend_went_down() {
  forget_in_flight(LossReason::kBackendDown);
  if (!backend_down_) {
    backend_down_ = true;
    ++counters_.backend_down_events;
    std::fprintf(
        stderr,
        "navbox-stereo: the %s disparity backend is down (%s); its pairs are counted as lost and "
        "each new pair is offered to it again\n",
        backend_.name(), describe(BackendStatus::kDown));
  }
}

void StereoLoop::forget_in_flight(LossReason reason) {
  counters_.count(reason, std::uint64_t(in_flight_count_));
  for (int i = 0; i < in_flight_count_; ++i) {
    free_slots_.push_back(in_flight_[std::size_t((in_flight_head_ + i) % int(in_flight_.size()))]);
  }
  in_flight_head_ = 0;
  in_flight_count_ = 0;
}

void StereoLoop::collect_oldest() {
  const DisparityX16View disparity{disparity_.data(), size_.width, size_.height, size_.width};
  DisparityStamp stamp;
  const BackendStatus status = backend_.collect(options_.collect_timeout_ns, stamp, disparity);
  switch (status) {
    case BackendStatus::kOk:
      break;
    case BackendStatus::kTimeout:
      ++counters_.backend_timeouts;
      return;
    case BackendStatus::kDown:
      backend_went_down();
      return;
    case BackendStatus::kEmpty:
      forget_in_flight(LossReason::kBackendError);
      return;
    default:
      break;
  }
  // The backend answers oldest first; a pair older than its answer was mislaid.
  while (in_flight_count_ > 0) {
    const int index = in_flight_[std::size_t(in_flight_head_)];
    in_flight_head_ = (in_flight_head_ + 1) % int(in_flight_.size());
    --in_flight_count_;
    free_slots_.push_back(index);
    const Slot& slot = slots_[std::size_t(index)];
    if (status != BackendStatus::kOk) {
      counters_.count(LossReason::kBackendError);
      return;
    }
    if (slot.trigger_seq == stamp.trigger_seq) {
      publish(slot, stamp.match_ms);
      return;
    }
    counters_.count(LossReason::kBackendError);
  }
}

void StereoLoop::publish(const Slot& slot, double match_ms) {
  const DisparityX16View disparity{disparity_.data(), size_.width, size_.height, size_.width};
  StereoResult result;
  result.trigger_seq = slot.trigger_seq;
  result.exposure_start_ns = slot.exposure_start_ns;
  result.trigger_monotonic_ns = slot.trigger_monotonic_ns;
  result.left_rect = grey_view_of(slot.left_rect);
  result.disparity = disparity;
  result.density_percent = valid_disparity_percent(disparity);
  const std::int64_t t0_ns = hal::linux_port::monotonic_now_ns();
  for (StereoOutput* out : outputs_) {
    if (!out->publish(result)) ++counters_.output_failures;
  }
  const std::int64_t now_ns = hal::linux_port::monotonic_now_ns();
  ++counters_.pairs_out;
  series_.match_ms.add(match_ms);
  series_.publish_ms.add(ms_since(t0_ns, now_ns));
  series_.latency_ms.add(ms_since(slot.trigger_monotonic_ns, now_ns));
  series_.density_percent.add(result.density_percent);
  series_.trigger_seq.add(double(slot.trigger_seq));
}

bool StereoLoop::step() {
  if (staged_ < 0 && !source_ended_) capture_and_rectify();
  bool submitted = false;
  if (staged_ >= 0 && in_flight_count_ < backend_.pipeline_depth()) submitted = submit_staged();
  if (!submitted && in_flight_count_ > 0) collect_oldest();
  const std::int64_t now_ns = hal::linux_port::monotonic_now_ns();
  if (options_.progress_period_s > 0.0 &&
      double(now_ns - last_progress_ns_) * 1e-9 >= options_.progress_period_s) {
    print_progress(now_ns, false);
  }
  return !(source_ended_ && staged_ < 0 && in_flight_count_ == 0);
}

void StereoLoop::run(const std::atomic<bool>& stop) {
  while (!stop.load(std::memory_order_relaxed)) {
    if (!step()) break;
  }
  if (stop.load(std::memory_order_relaxed)) {
    stop_source();
    const std::int64_t end_ns = hal::linux_port::monotonic_now_ns() + options_.stop_drain_ns;
    while (hal::linux_port::monotonic_now_ns() < end_ns && step()) {
    }
    if (staged_ >= 0) {
      free_slots_.push_back(staged_);
      staged_ = -1;
      counters_.count(LossReason::kStopped);
    }
    forget_in_flight(LossReason::kStopped);
  }
  if (options_.progress_period_s > 0.0) print_progress(hal::linux_port::monotonic_now_ns(), true);
}

void StereoLoop::print_progress(std::int64_t now_ns, bool final_line) {
  const double dt_s = double(now_ns - last_progress_ns_) * 1e-9;
  const double rate_hz =
      dt_s > 0.0 ? double(counters_.pairs_out - pairs_out_at_last_progress_) / dt_s : 0.0;
  std::fprintf(stderr,
               "navbox-stereo%s: t=%.1fs pairs in=%" PRIu64 " out=%" PRIu64 " lost=%" PRIu64
               " missing=%" PRIu64 " %.1f Hz latency %.1f ms density %.1f %%%s\n",
               final_line ? " (end)" : "", double(now_ns - start_ns_) * 1e-9, counters_.pairs_in,
               counters_.pairs_out, counters_.lost_total(), counters_.missing_triggers, rate_hz,
               series_.latency_ms.last(), series_.density_percent.last(),
               backend_down_ ? " backend DOWN" : "");
  last_progress_ns_ = now_ns;
  pairs_out_at_last_progress_ = counters_.pairs_out;
}

}  // namespace navbox::stereo
