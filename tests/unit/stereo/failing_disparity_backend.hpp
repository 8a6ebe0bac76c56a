// Test only: a DisparityBackend of any pipeline depth that matches with the
// SGM matcher when collected and fails on command: go_down() makes every
// call answer kDown and loses the pairs in flight, as an accelerator process
// that died; come_back() lets it take pairs again; go_down_after(n) goes down
// on the n-th submit from now. Calls are written to an optional log
// ("submit 3", "collect 3").
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "companion/stereo/matcher/disparity_backend.hpp"
#include "companion/stereo/sgm/sgm_matcher.hpp"

namespace navbox::stereo::test {

class FailingDisparityBackend final : public DisparityBackend {
 public:
  FailingDisparityBackend(int width_px, int height_px, int disparities, int depth)
      : matcher_(width_px, height_px, disparities, {.threads = 1}), slots_(std::size_t(depth)) {
    for (Slot& s : slots_) {
      s.left.resize(std::size_t(width_px) * std::size_t(height_px));
      s.right.resize(s.left.size());
    }
  }

  void go_down() {
    down_ = true;
    count_ = 0;
  }
  void come_back() { down_ = false; }
  void go_down_after(int submits) { submits_until_down_ = submits; }
  void log_to(std::vector<std::string>* log) { log_ = log; }

  BackendStatus submit(const RectifiedPair& pair) override {
    if (submits_until_down_ > 0 && --submits_until_down_ == 0) go_down();
    if (down_) return BackendStatus::kDown;
    if (count_ == int(slots_.size())) return BackendStatus::kBusy;
    const int w = matcher_.width_px(), h = matcher_.height_px();
    if (pair.left.width_px != w || pair.left.height_px != h) return BackendStatus::kSizeMismatch;
    Slot& s = slots_[std::size_t((head_ + count_) % int(slots_.size()))];
    for (int y = 0; y < h; ++y) {
      std::memcpy(s.left.data() + std::size_t(y) * std::size_t(w), pair.left.row(y),
                  std::size_t(w));
      std::memcpy(s.right.data() + std::size_t(y) * std::size_t(w), pair.right.row(y),
                  std::size_t(w));
    }
    s.stamp = {pair.trigger_seq, pair.exposure_start_ns, 0.0};
    ++count_;
    if (log_ != nullptr) log_->push_back("submit " + std::to_string(pair.trigger_seq));
    return BackendStatus::kOk;
  }

  BackendStatus collect(std::int64_t /*timeout_ns*/, DisparityStamp& stamp,
                        const DisparityX16View& disparity) override {
    if (down_) return BackendStatus::kDown;
    if (count_ == 0) return BackendStatus::kEmpty;
    const Slot& s = slots_[std::size_t(head_)];
    const int w = matcher_.width_px(), h = matcher_.height_px();
    if (matcher_.match({s.left.data(), w, h, w}, {s.right.data(), w, h, w}, disparity) !=
        MatchStatus::kOk) {
      return BackendStatus::kSizeMismatch;
    }
    stamp = s.stamp;
    head_ = (head_ + 1) % int(slots_.size());
    --count_;
    if (log_ != nullptr) log_->push_back("collect " + std::to_string(stamp.trigger_seq));
    return BackendStatus::kOk;
  }

  [[nodiscard]] int pipeline_depth() const override { return int(slots_.size()); }
  [[nodiscard]] int in_flight() const override { return count_; }
  [[nodiscard]] const char* name() const override { return "failing-test-backend"; }

 private:
  struct Slot {
    std::vector<std::uint8_t> left, right;
    DisparityStamp stamp;
  };
  SgmMatcher matcher_;
  std::vector<Slot> slots_;
  int head_ = 0;
  int count_ = 0;
  bool down_ = false;
  int submits_until_down_ = 0;
  std::vector<std::string>* log_ = nullptr;
};

}  // namespace navbox::stereo::test
