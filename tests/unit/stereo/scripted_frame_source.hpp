// Test only: a StereoFrameSource that plays a script — pairs with given
// trigger_seq on the left and right, pairs of a wrong size, timeouts (a
// camera that stopped), read errors — then ends, or with endless() numbers
// pairs forever. Its images are made up front, so next() never allocates.
// Every delivered pair is written to an optional call log ("next 3").
#pragma once

#include <chrono>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <thread>
#include <vector>

#include "companion/stereo/source/stereo_frame_source.hpp"

namespace navbox::stereo::test {

class ScriptedFrameSource final : public StereoFrameSource {
 public:
  ScriptedFrameSource(cv::Mat left, cv::Mat right)
      : left_(std::move(left)),
        right_(std::move(right)),
        wrong_size_(left_.rows / 2, left_.cols / 2, CV_8UC1, cv::Scalar(0)) {}

  void add_pair(std::uint64_t seq) { add_pair(seq, seq); }
  void add_pair(std::uint64_t left_seq, std::uint64_t right_seq) {
    script_.push_back({Event::kPair, left_seq, right_seq});
  }
  void add_wrong_size_pair(std::uint64_t seq) { script_.push_back({Event::kWrongSize, seq, seq}); }
  void add_grey16_pair(std::uint64_t seq) { script_.push_back({Event::kNotGrey8, seq, seq}); }
  /// n waits that time out, each after sleep_ms.
  void add_timeouts(int n, int sleep_ms = 20) {
    for (int i = 0; i < n; ++i) script_.push_back({Event::kTimeout, 0, 0, sleep_ms});
  }
  void add_error() { script_.push_back({Event::kError, 0, 0}); }
  /// After the script: pairs n, n+1, ... forever.
  void endless(std::uint64_t first_seq) {
    endless_ = true;
    endless_seq_ = first_seq;
  }
  void log_to(std::vector<std::string>* log) { log_ = log; }

  FrameSourceStatus next(std::int64_t timeout_ns, StereoFramePair& pair) override {
    if (next_ >= script_.size()) {
      if (!endless_) return FrameSourceStatus::kEndOfStream;
      const std::uint64_t seq = endless_seq_++;
      return deliver(left_, right_, seq, seq, pair);
    }
    const Event& e = script_[next_];
    switch (e.kind) {
      case Event::kTimeout:
        if (timeout_ns == 0)
          return FrameSourceStatus::kTimeout;  // a poll: the camera is still silent
        ++next_;
        std::this_thread::sleep_for(std::chrono::milliseconds(e.sleep_ms));
        return FrameSourceStatus::kTimeout;
      case Event::kError:
        ++next_;
        return FrameSourceStatus::kError;
      case Event::kWrongSize:
        ++next_;
        return deliver(wrong_size_, wrong_size_, e.left_seq, e.right_seq, pair);
      case Event::kNotGrey8: {
        ++next_;
        const FrameSourceStatus s = deliver(left_, right_, e.left_seq, e.right_seq, pair);
        pair.left.format.pixel =
            static_cast<hal::PixelFormat>(7);  // no grey format the daemon knows
        return s;
      }
      case Event::kPair:
        ++next_;
        return deliver(left_, right_, e.left_seq, e.right_seq, pair);
    }
    return FrameSourceStatus::kEndOfStream;
  }

  void release(const StereoFramePair& /*pair*/) override { ++released_; }
  [[nodiscard]] const char* error_detail() const override { return "scripted read error"; }
  [[nodiscard]] const char* name() const override { return "scripted"; }

  [[nodiscard]] int released() const { return released_; }

 private:
  struct Event {
    enum Kind { kPair, kWrongSize, kNotGrey8, kTimeout, kError } kind;
    std::uint64_t left_seq = 0, right_seq = 0;
    int sleep_ms = 0;
  };

  FrameSourceStatus deliver(const cv::Mat& l, const cv::Mat& r, std::uint64_t left_seq,
                            std::uint64_t right_seq, StereoFramePair& pair) {
    pair.left = frame(l, left_seq);
    pair.right = frame(r, right_seq);
    pair.trigger_monotonic_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                    std::chrono::steady_clock::now().time_since_epoch())
                                    .count();
    if (log_ != nullptr) log_->push_back("next " + std::to_string(left_seq));
    return FrameSourceStatus::kPair;
  }

  static hal::ImageFrame frame(const cv::Mat& m, std::uint64_t seq) {
    hal::ImageFrame f;
    f.info.trigger_seq = seq;
    f.info.exposure_start_ns = std::int64_t(seq) * 50'000'000;
    f.format = {std::uint32_t(m.cols), std::uint32_t(m.rows), hal::PixelFormat::kGrey8,
                std::uint32_t(m.step[0])};
    f.pixels = {m.data, m.step[0] * std::size_t(m.rows)};
    return f;
  }

  cv::Mat left_, right_, wrong_size_;
  std::vector<Event> script_;
  std::size_t next_ = 0;
  bool endless_ = false;
  std::uint64_t endless_seq_ = 0;
  int released_ = 0;
  std::vector<std::string>* log_ = nullptr;
};

}  // namespace navbox::stereo::test
