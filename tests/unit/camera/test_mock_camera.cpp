// The mock camera port with a tiny test source: frames rendered into the
// port's fixed buffers, loans, sequence gaps, exposure forwarded to the
// source, and the errors for a missing source and a wrong format.
#include <gtest/gtest.h>

#include <cstring>

#include "hal/mock/camera/mock_camera.hpp"
#include "rt_core/executive/allocation_counter.hpp"

namespace navbox::mock {
namespace {

/// Renders a frame whose every pixel is the low byte of its trigger sequence.
class CountingSource final : public CameraSource {
 public:
  hal::ImageFormat rendered = hal::kMt9v034Grey;
  std::uint64_t next_seq = 0;
  std::uint64_t seq_step = 1;
  int frames_left = 1000;
  hal::ExposureSettings exposure{5'000'000, 16};

  [[nodiscard]] hal::ImageFormat format() const override { return rendered; }
  hal::Status capture(std::int64_t, std::span<std::uint8_t> pixels, hal::FrameInfo& info) override {
    if (frames_left-- <= 0) return hal::Status::failure(hal::Errc::kTimeout, "test source: no exposure");
    std::memset(pixels.data(), static_cast<int>(next_seq & 0xFF), pixels.size());
    info.trigger_seq = next_seq;
    info.exposure_start_ns = static_cast<std::int64_t>(next_seq) * 50'000'000;
    info.exposure = exposure;
    next_seq += seq_step;
    return hal::Status::success();
  }
  hal::Status set_exposure(const hal::ExposureSettings& wanted, hal::ExposureSettings& applied) override {
    exposure = {std::min<std::int64_t>(wanted.exposure_ns, 20'000'000), wanted.gain_steps};
    applied = exposure;
    return hal::Status::success();
  }
};

TEST(MockCamera, NoSourceIsNotFound) {
  MockCamera cam;
  EXPECT_EQ(cam.open(hal::kMt9v034Grey).code, hal::Errc::kNotFound);
  hal::ImageFrame f;
  EXPECT_EQ(cam.dequeue(0, f).code, hal::Errc::kClosed);
}

TEST(MockCamera, SourceOfAnotherFormatIsUnsupported) {
  CountingSource src;
  src.rendered = {640, 480, hal::PixelFormat::kGrey8, 640};
  MockCamera cam(src);
  EXPECT_EQ(cam.open(hal::kMt9v034Grey).code, hal::Errc::kUnsupported);
  EXPECT_EQ(cam.start().code, hal::Errc::kClosed);
}

TEST(MockCamera, DeliversTheSourcesFramesInItsOwnBuffers) {
  CountingSource src;
  MockCamera cam(src);
  ASSERT_TRUE(cam.open(hal::kMt9v034Grey, 2));
  ASSERT_TRUE(cam.start());
  hal::ImageFrame a, b, c;
  ASSERT_TRUE(cam.dequeue(0, a));
  ASSERT_TRUE(cam.dequeue(0, b));
  EXPECT_EQ(a.info.trigger_seq, 0u);
  EXPECT_EQ(b.info.trigger_seq, 1u);
  EXPECT_EQ(b.row(479)[751], 1);
  EXPECT_EQ(b.info.exposure_start_ns, 50'000'000);
  EXPECT_NE(a.buffer_index, b.buffer_index);
  EXPECT_EQ(cam.dequeue(0, c).code, hal::Errc::kInvalidArgument);  // both buffers on loan
  ASSERT_TRUE(cam.release(a));
  EXPECT_EQ(cam.release(a).code, hal::Errc::kInvalidArgument);
  ASSERT_TRUE(cam.dequeue(0, c));
  EXPECT_EQ(c.buffer_index, a.buffer_index);
  EXPECT_EQ(c.pixels[0], 2);
}

TEST(MockCamera, GapsInTheTriggerSequenceAreDroppedFrames) {
  CountingSource src;
  src.seq_step = 3;
  MockCamera cam(src);
  ASSERT_TRUE(cam.open(hal::kMt9v034Grey));
  ASSERT_TRUE(cam.start());
  hal::ImageFrame f;
  ASSERT_TRUE(cam.dequeue(0, f));
  ASSERT_TRUE(cam.release(f));
  ASSERT_TRUE(cam.dequeue(0, f));
  EXPECT_EQ(f.info.frames_dropped_before, 2u);
  EXPECT_EQ(cam.counters().frames_dropped, 2u);
}

TEST(MockCamera, SourceTimeoutAndExposureReachTheCaller) {
  CountingSource src;
  src.frames_left = 0;
  MockCamera cam(src);
  ASSERT_TRUE(cam.open(hal::kMt9v034Grey));
  ASSERT_TRUE(cam.start());
  hal::ImageFrame f;
  EXPECT_EQ(cam.dequeue(0, f).code, hal::Errc::kTimeout);
  hal::ExposureSettings applied;
  ASSERT_TRUE(cam.set_exposure({30'000'000, 32}, applied));
  EXPECT_EQ(applied.exposure_ns, 20'000'000);
  src.frames_left = 1;
  ASSERT_TRUE(cam.dequeue(0, f));
  EXPECT_EQ(f.info.exposure, applied);
}

TEST(MockCamera, DequeueAndReleaseNeverAllocate) {
  CountingSource src;
  MockCamera cam(src);
  ASSERT_TRUE(cam.open(hal::kMt9v034Grey));
  ASSERT_TRUE(cam.start());
  hal::ImageFrame f;
  bool ok = true;
  executive::AllocationScope scope;
  for (int i = 0; i < 50; ++i) ok = cam.dequeue(0, f).ok() && cam.release(f).ok() && ok;
  const std::size_t allocations = scope.allocations();
  EXPECT_TRUE(ok);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace navbox::mock
