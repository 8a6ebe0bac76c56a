// A recorded EuRoC / ASL sequence (euroc_stereo_dataset.hpp) as the stereo
// daemon's frame source, replayed at the recording's own rate, at a fixed
// rate, or as fast as the daemon takes the pairs. Pair i carries trigger_seq
// i and the recording's cam0 timestamp as its exposure start.
//
// A paced replay behaves like a camera with a consumer that falls behind:
// when the next pair is already due, the one due before it is skipped, and
// the daemon sees a gap in trigger_seq. Reading a PNG allocates; the
// recording is a test and replay source, not the flight path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "companion/stereo/source/euroc_stereo_dataset.hpp"
#include "companion/stereo/source/stereo_frame_source.hpp"

namespace navbox::stereo {

struct ReplayPace {
  enum class Mode { kRecorded, kFixedRate, kAsFastAsPossible };
  Mode mode = Mode::kRecorded;
  double rate_hz = 20.0;  ///< kFixedRate only
};

class EurocFrameSource final : public StereoFrameSource {
 public:
  /// dataset_dir: mav0 or the folder holding it. DatasetError when it has no
  /// cam0/cam1 data.csv or no pair at all.
  EurocFrameSource(const std::string& dataset_dir, const ReplayPace& pace);

  FrameSourceStatus next(std::int64_t timeout_ns, StereoFramePair& pair) override;
  void release(const StereoFramePair& /*pair*/) override {}
  [[nodiscard]] const char* error_detail() const override { return error_.c_str(); }
  [[nodiscard]] const char* name() const override { return "euroc"; }

  [[nodiscard]] const EurocStereoDataset& dataset() const { return dataset_; }
  /// Pairs a paced replay skipped because the daemon was behind.
  [[nodiscard]] std::size_t skipped() const { return skipped_; }

 private:
  [[nodiscard]] std::int64_t due_ns(std::size_t index) const;

  EurocStereoDataset dataset_;
  ReplayPace pace_;
  cv::Mat left_, right_;
  std::size_t index_ = 0;
  std::size_t skipped_ = 0;
  std::int64_t start_ns_ = -1;
  std::string error_;
};

}  // namespace navbox::stereo
