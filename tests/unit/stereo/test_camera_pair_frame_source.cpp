// A pair of hal::Camera (here hal/mock's MockCamera, as the simulator's
// rendered cameras will be) as the daemon's frame source: frames paired by
// trigger_seq across a dropped frame and a timeout, and the whole loop on
// it publishing every pair without allocating per frame.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "companion/stereo/daemon/stereo_loop.hpp"
#include "companion/stereo/matcher/cpu_sgm_backend.hpp"
#include "companion/stereo/source/camera_pair_frame_source.hpp"
#include "hal/mock/camera/mock_camera.hpp"
#include "rt_core/executive/allocation_counter.hpp"
#include "tests/unit/stereo/recording_stereo_output.hpp"
#include "tests/unit/stereo/stereo_loop_fixture.hpp"

namespace navbox::stereo::test {
namespace {

/// One camera's sensor: `image` for the trigger sequences of a script (0: a
/// timeout), then 1, 2, ... after the script's last when endless.
class ScriptedCameraSource final : public mock::CameraSource {
 public:
  ScriptedCameraSource(cv::Mat image, std::vector<std::uint64_t> seqs, bool endless = false)
      : image_(std::move(image)), seqs_(std::move(seqs)), endless_(endless) {}

  [[nodiscard]] hal::ImageFormat format() const override {
    return {std::uint32_t(image_.cols), std::uint32_t(image_.rows), hal::PixelFormat::kGrey8,
            std::uint32_t(image_.cols)};
  }
  hal::Status capture(std::int64_t /*timeout_ns*/, std::span<std::uint8_t> pixels,
                      hal::FrameInfo& info) override {
    std::uint64_t seq = 0;
    if (next_ < seqs_.size()) {
      seq = seqs_[next_++];
    } else if (endless_) {
      seq = ++last_;
    } else {
      return hal::Status::failure(hal::Errc::kTimeout, "scripted camera: no more frames");
    }
    if (seq == 0) return hal::Status::failure(hal::Errc::kTimeout, "scripted camera: silent");
    last_ = seq;
    for (int y = 0; y < image_.rows; ++y) {
      std::memcpy(pixels.data() + std::size_t(y) * std::size_t(image_.cols), image_.ptr(y),
                  std::size_t(image_.cols));
    }
    info.trigger_seq = seq;
    info.exposure_start_ns = std::int64_t(seq) * 50'000'000;
    return hal::Status::success();
  }
  hal::Status set_exposure(const hal::ExposureSettings& wanted,
                           hal::ExposureSettings& applied) override {
    applied = wanted;
    return hal::Status::success();
  }

 private:
  cv::Mat image_;
  std::vector<std::uint64_t> seqs_;
  bool endless_;
  std::size_t next_ = 0;
  std::uint64_t last_ = 0;
};

struct CameraPair {
  CameraPair(const LoopViews& views, std::vector<std::uint64_t> left_seqs,
             std::vector<std::uint64_t> right_seqs, bool endless = false)
      : left_sensor(views.left, std::move(left_seqs), endless),
        right_sensor(views.right, std::move(right_seqs), endless) {
    left.attach(&left_sensor);
    right.attach(&right_sensor);
    EXPECT_TRUE(left.open(left_sensor.format()).ok());
    EXPECT_TRUE(right.open(right_sensor.format()).ok());
    EXPECT_TRUE(left.start().ok());
    EXPECT_TRUE(right.start().ok());
  }
  ScriptedCameraSource left_sensor, right_sensor;
  mock::MockCamera left, right;
};

TEST(CameraPairFrameSource, PairsByTriggerAcrossADroppedFrameAndATimeout) {
  const LoopViews views;
  CameraPair cams(views, {1, 2, 3, 4, 5}, {1, 3, 0, 4, 5});  // right drops 2, then is silent once
  CameraPairFrameSource source(cams.left, cams.right, "camera");
  StereoFramePair pair;
  std::vector<std::uint64_t> seqs;
  for (int i = 0; i < 6; ++i) {
    const FrameSourceStatus s = source.next(1'000'000, pair);
    if (s == FrameSourceStatus::kPair) {
      EXPECT_EQ(pair.left.info.trigger_seq, pair.right.info.trigger_seq);
      EXPECT_EQ(pair.trigger_monotonic_ns, pair.left.info.exposure_start_ns);
      seqs.push_back(pair.left.info.trigger_seq);
      source.release(pair);
    } else {
      EXPECT_EQ(s, FrameSourceStatus::kTimeout);
    }
  }
  EXPECT_EQ(seqs, (std::vector<std::uint64_t>{1, 3, 4, 5}));
  EXPECT_EQ(source.unpaired_frames(), 1u);  // left 2
}

TEST(CameraPairFrameSource, TheLoopPublishesEveryPairOfMockCamerasWithoutAllocating) {
  const LoopViews views;
  CameraPair cams(views, {}, {}, /*endless=*/true);
  CameraPairFrameSource source(cams.left, cams.right, "sim");
  const StereoRectifier rectifier(ideal_pair_calibration());
  CpuSgmBackend backend(kLoopWidthPx, kLoopHeightPx, kLoopDisparities, {.threads = 1});
  RecordingStereoOutput output;
  output.trigger_seq.reserve(64);
  output.density_percent.reserve(64);
  StereoOutput* outputs[1] = {&output};
  StereoLoopOptions o;
  o.progress_period_s = 0.0;
  StereoLoop loop(source, rectifier, backend, outputs, o);
  for (int i = 0; i < 6; ++i) loop.step();
  executive::AllocationScope scope;
  for (int i = 0; i < 40; ++i) loop.step();
  EXPECT_EQ(scope.allocations(), 0u);
  loop.stop_source();
  while (loop.step()) {
  }
  ASSERT_GE(output.trigger_seq.size(), 15u);
  for (std::size_t i = 0; i < output.trigger_seq.size(); ++i)
    EXPECT_EQ(output.trigger_seq[i], i + 1);
  EXPECT_EQ(loop.counters().lost_total(), 0u);
  EXPECT_GT(output.density_percent.back(), 50.0);
}

}  // namespace
}  // namespace navbox::stereo::test
