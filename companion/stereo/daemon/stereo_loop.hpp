// The stereo daemon's loop: capture -> rectification -> matcher -> outputs,
// on one thread, for any StereoFrameSource and any DisparityBackend.
//
// The backend's pipeline is kept full: pair n+1 is captured, rectified and
// submitted before pair n is collected (with the in-process backend, whose
// pipeline holds one pair, n+1 is rectified while n waits to be matched;
// with an accelerator of depth 2, two pairs are matched while the next is
// rectified). When no new pair is there yet, the oldest in flight is
// collected at once rather than waiting for one.
//
// What cannot be used is counted and dropped (StereoLoopCounters): frames of
// the wrong size or format, left and right of different triggers, repeated or
// out-of-order triggers (never published twice), pairs the source could not
// read. A backend that goes down (BackendStatus::kDown) loses its pairs in
// flight, is logged once and tried again with each new pair; the loop runs on.
//
// After construction the loop allocates nothing per frame: the rectified
// images of every pipeline slot, the disparity image and the timing series
// are made here (the outputs make their own buffers when they are opened).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "companion/stereo/calibration/stereo_rectifier.hpp"
#include "companion/stereo/daemon/sample_series.hpp"
#include "companion/stereo/daemon/stereo_loop_counters.hpp"
#include "companion/stereo/daemon/stereo_output.hpp"
#include "companion/stereo/daemon/trigger_order.hpp"
#include "companion/stereo/matcher/disparity_backend.hpp"
#include "companion/stereo/source/stereo_frame_source.hpp"

namespace navbox::stereo {

struct StereoLoopOptions {
  std::int64_t source_timeout_ns = 100'000'000;     ///< wait for a pair when nothing is in flight
  std::int64_t collect_timeout_ns = 1'000'000'000;  ///< wait for the oldest disparity
  std::int64_t stop_drain_ns = 2'000'000'000;       ///< how long a stop waits for pairs in flight
  double progress_period_s = 1.0;                   ///< progress line on stderr; <= 0: none
  std::size_t series_capacity = 65536;              ///< frames kept for the report's percentiles
  std::uint64_t max_pairs = 0;  ///< stop capturing after this many pairs (0: never)
};

/// Per-frame measurements, the most recent series_capacity of each.
struct StereoLoopSeries {
  explicit StereoLoopSeries(std::size_t capacity)
      : capture_ms(capacity),
        rectify_ms(capacity),
        match_ms(capacity),
        publish_ms(capacity),
        latency_ms(capacity),
        density_percent(capacity),
        trigger_seq(capacity) {}
  SampleSeries capture_ms;  ///< the source's next() that delivered a pair: waiting for it and, for
                            ///< a recording, reading its files
  SampleSeries rectify_ms;  ///< both views
  SampleSeries match_ms;    ///< submit to disparity ready (DisparityStamp::match_ms; with the
                            ///< in-process backend it includes capturing the next pair)
  SampleSeries publish_ms;  ///< every output
  SampleSeries latency_ms;  ///< trigger to disparity handed on
  SampleSeries density_percent;  ///< valid disparities of each published frame
  SampleSeries trigger_seq;      ///< of each published frame, beside density_percent
};

class StereoLoop {
 public:
  StereoLoop(StereoFrameSource& source, const StereoRectifier& rectifier, DisparityBackend& backend,
             std::span<StereoOutput* const> outputs, const StereoLoopOptions& options = {});

  /// One round: capture and rectify a pair, submit one, or collect one.
  /// False once the source has ended (or stop_source() was called) and the
  /// pipeline is empty.
  bool step();
  /// No more capture; step() drains the pipeline.
  void stop_source() { source_ended_ = true; }
  /// step() until the stream ends or `stop`; a stop drains the pairs in
  /// flight (up to stop_drain_ns) and counts what is left as kStopped.
  void run(const std::atomic<bool>& stop);

  [[nodiscard]] const StereoLoopCounters& counters() const { return counters_; }
  [[nodiscard]] const StereoLoopSeries& series() const { return series_; }
  [[nodiscard]] int in_flight() const { return in_flight_count_; }

 private:
  struct Slot {
    cv::Mat left_rect, right_rect;
    std::uint64_t trigger_seq = 0;
    std::int64_t exposure_start_ns = 0;
    std::int64_t trigger_monotonic_ns = 0;
  };

  void capture_and_rectify();
  [[nodiscard]] bool usable_format(const hal::ImageFrame& frame) const;
  void drop(LossReason reason, const StereoFramePair& pair);
  bool submit_staged();
  void collect_oldest();
  void publish(const Slot& slot, double match_ms);
  void backend_went_down();
  void forget_in_flight(LossReason reason);
  void print_progress(std::int64_t now_ns, bool final_line);

  StereoFrameSource& source_;
  const StereoRectifier& rectifier_;
  DisparityBackend& backend_;
  std::vector<StereoOutput*> outputs_;
  StereoLoopOptions options_;
  cv::Size size_;

  std::vector<Slot> slots_;      // pipeline_depth() + 1
  std::vector<int> free_slots_;  // a stack, capacity slots_.size()
  std::vector<int> in_flight_;   // FIFO ring of slot indices, oldest first
  int in_flight_head_ = 0;
  int in_flight_count_ = 0;
  int staged_ = -1;  // rectified, not submitted yet
  std::vector<std::int16_t> disparity_;

  TriggerOrder trigger_order_;
  StereoLoopCounters counters_;
  StereoLoopSeries series_;
  bool source_ended_ = false;
  bool backend_down_ = false;
  bool bad_format_logged_ = false;
  std::int64_t last_pair_ns_ = -1;
  std::int64_t start_ns_ = 0;
  std::int64_t last_progress_ns_ = 0;
  std::uint64_t pairs_out_at_last_progress_ = 0;
};

}  // namespace navbox::stereo
