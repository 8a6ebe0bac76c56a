#include "companion/stereo/source/euroc_frame_source.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>

#include "hal/linux/monotonic_deadline.hpp"

namespace navbox::stereo {
namespace {

void sleep_until_ns(std::int64_t t_ns) {
  const timespec ts = hal::linux_port::to_timespec(t_ns);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

hal::ImageFrame frame_of(const cv::Mat& image, std::uint64_t trigger_seq,
                         std::int64_t exposure_start_ns) {
  hal::ImageFrame f;
  f.info.trigger_seq = trigger_seq;
  f.info.exposure_start_ns = exposure_start_ns;
  f.format = {static_cast<std::uint32_t>(image.cols), static_cast<std::uint32_t>(image.rows),
              hal::PixelFormat::kGrey8, static_cast<std::uint32_t>(image.step[0])};
  f.pixels = {image.data, image.step[0] * std::size_t(image.rows)};
  return f;
}

}  // namespace

EurocFrameSource::EurocFrameSource(const std::string& dataset_dir, const ReplayPace& pace)
    : dataset_(dataset_dir), pace_(pace) {
  if (dataset_.pairs().empty()) {
    throw DatasetError(dataset_.mav0_dir() +
                       ": no cam0 image has a cam1 partner; nothing to replay");
  }
  if (pace_.mode == ReplayPace::Mode::kFixedRate && !(pace_.rate_hz > 0.0)) {
    throw DatasetError("the replay rate must be above 0 Hz");
  }
}

std::int64_t EurocFrameSource::due_ns(std::size_t index) const {
  switch (pace_.mode) {
    case ReplayPace::Mode::kRecorded:
      return start_ns_ + (dataset_.pairs()[index].t_ns - dataset_.pairs().front().t_ns);
    case ReplayPace::Mode::kFixedRate:
      return start_ns_ + std::llround(double(index) * 1e9 / pace_.rate_hz);
    case ReplayPace::Mode::kAsFastAsPossible:
      return start_ns_;
  }
  return start_ns_;
}

FrameSourceStatus EurocFrameSource::next(std::int64_t timeout_ns, StereoFramePair& pair) {
  error_.clear();
  const auto& pairs = dataset_.pairs();
  if (index_ >= pairs.size()) return FrameSourceStatus::kEndOfStream;
  std::int64_t now_ns = hal::linux_port::monotonic_now_ns();
  if (start_ns_ < 0) start_ns_ = now_ns;
  std::int64_t trigger_ns = now_ns;
  if (pace_.mode != ReplayPace::Mode::kAsFastAsPossible) {
    while (index_ + 1 < pairs.size() && due_ns(index_ + 1) <= now_ns) {
      ++index_;
      ++skipped_;
    }
    trigger_ns = due_ns(index_);
    if (timeout_ns >= 0 && trigger_ns > now_ns + timeout_ns) {
      sleep_until_ns(now_ns + timeout_ns);
      return FrameSourceStatus::kTimeout;
    }
    sleep_until_ns(trigger_ns);
  }
  const std::size_t index = index_++;
  if (!dataset_.load(index, left_, right_, error_)) return FrameSourceStatus::kError;
  const StereoPairRecord& record = pairs[index];
  pair.left = frame_of(left_, record.sequence, record.t_ns);
  pair.right = frame_of(right_, record.sequence, record.t_ns);
  pair.trigger_monotonic_ns = trigger_ns;
  return FrameSourceStatus::kPair;
}

}  // namespace navbox::stereo
