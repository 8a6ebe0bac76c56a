// V4l2Camera against a fake capture device behind its system-call boundary
// (this kernel has no vivid module and no /dev/video*): format negotiation
// and its refusals, mmap streaming and buffer loans, sequence and timestamp
// handling, exposure, gain and trigger controls; and the kernel boundary's
// own refusals on nodes that exist here.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "hal/linux/v4l2/v4l2_camera.hpp"
#include "rt_core/executive/allocation_counter.hpp"
#include "tests/unit/hal_linux/fake_video_device.hpp"

namespace navbox::hal::linux_port {
namespace {

using testing::FakeVideoDevice;

V4l2CameraOptions options_for(const FakeVideoDevice& dev) {
  V4l2CameraOptions o;
  o.device_path = dev.node.c_str();
  return o;
}

TEST(HalLinuxV4l2, MissingNodeIsNotFound) {
  FakeVideoDevice dev;
  V4l2Camera cam(dev);
  V4l2CameraOptions o;
  o.device_path = "/dev/video0";
  const Status s = cam.open(o);
  EXPECT_EQ(s.code, Errc::kNotFound);
  EXPECT_FALSE(cam.is_open());
}

TEST(HalLinuxV4l2, DeviceWithoutStreamingIsUnsupported) {
  FakeVideoDevice dev;
  dev.capabilities = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_READWRITE;
  V4l2Camera cam(dev);
  EXPECT_EQ(cam.open(options_for(dev)).code, Errc::kUnsupported);
  EXPECT_FALSE(dev.is_open);
}

TEST(HalLinuxV4l2, WrongPixelFormatSaysWhatTheDeviceOffers) {
  FakeVideoDevice dev;
  dev.fourccs = {V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_MJPEG};
  dev.width_px = 640;
  V4l2Camera cam(dev);
  const Status s = cam.open(options_for(dev));
  EXPECT_EQ(s.code, Errc::kUnsupported);
  EXPECT_NE(std::string(s.what).find("pixel format"), std::string::npos);
  char text[128];
  describe_offer(cam.format_offer(), text);
  EXPECT_STREQ(text, "device offers YUYV, MJPG; answered YUYV 640x480");
  EXPECT_FALSE(dev.is_open);
}

TEST(HalLinuxV4l2, WrongSizeIsUnsupported) {
  FakeVideoDevice dev;
  dev.width_px = 640;
  V4l2Camera cam(dev);
  const Status s = cam.open(options_for(dev));
  EXPECT_EQ(s.code, Errc::kUnsupported);
  EXPECT_NE(std::string(s.what).find("image size"), std::string::npos);
}

TEST(HalLinuxV4l2, PaddedRowsGiveTheDriversStride) {
  FakeVideoDevice dev;
  dev.row_padding_bytes = 16;
  V4l2Camera cam(dev);
  ASSERT_TRUE(cam.open(options_for(dev)));
  EXPECT_EQ(cam.format().stride_bytes, 768u);
  EXPECT_EQ(cam.format().width_px, 752u);
}

TEST(HalLinuxV4l2, StreamsFramesWithSequenceAndExposureStart) {
  FakeVideoDevice dev;
  V4l2Camera cam(dev);
  ASSERT_TRUE(cam.open(options_for(dev)));
  EXPECT_EQ(cam.buffer_count(), 4u);
  EXPECT_EQ(dev.maps, 4);
  EXPECT_EQ(dev.controls[V4L2_CID_EXPOSURE_AUTO].value, V4L2_EXPOSURE_MANUAL);
  ASSERT_TRUE(cam.start());
  EXPECT_EQ(dev.queued(), 4u);

  ASSERT_TRUE(dev.capture(0, 5'000'000'000, 0x11));
  ASSERT_TRUE(dev.capture(1, 5'050'000'000, 0x22));
  ImageFrame a, b;
  ASSERT_TRUE(cam.dequeue(0, a));
  ASSERT_TRUE(cam.dequeue(0, b));
  EXPECT_EQ(a.info.trigger_seq, 0u);
  EXPECT_EQ(b.info.trigger_seq, 1u);
  EXPECT_EQ(a.info.exposure_start_ns, 5'000'000'000);
  EXPECT_EQ(a.info.exposure.exposure_ns, 10'000'000);  // 100 units of 100 us
  EXPECT_EQ(a.info.exposure.gain_steps, 16);
  EXPECT_EQ(a.pixels.size(), 752u * 480u);
  EXPECT_EQ(a.row(479)[751], 0x11);
  EXPECT_EQ(b.pixels[0], 0x22);
  EXPECT_EQ(dev.queued(), 2u);
  ASSERT_TRUE(cam.release(a));
  EXPECT_EQ(dev.queued(), 3u);
  EXPECT_EQ(cam.release(a).code, Errc::kInvalidArgument);  // not on loan any more
  ASSERT_TRUE(cam.release(b));
  EXPECT_EQ(cam.counters().frames, 2u);
}

TEST(HalLinuxV4l2, SequenceGapsAndWrapAreCounted) {
  FakeVideoDevice dev;
  V4l2Camera cam(dev);
  ASSERT_TRUE(cam.open(options_for(dev)));
  ASSERT_TRUE(cam.start());
  ImageFrame f;
  const std::uint32_t seqs[] = {0xFFFFFFFDu, 0xFFFFFFFEu, 1u};
  std::uint64_t got[3] = {};
  std::uint32_t gaps[3] = {};
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(dev.capture(seqs[i], 1'000'000'000 + i, 0));
    ASSERT_TRUE(cam.dequeue(0, f));
    got[i] = f.info.trigger_seq;
    gaps[i] = f.info.frames_dropped_before;
    ASSERT_TRUE(cam.release(f));
  }
  EXPECT_EQ(got[1], 0xFFFFFFFEull);
  EXPECT_EQ(got[2], 0x100000001ull);  // extended past 2^32
  EXPECT_EQ(gaps[1], 0u);
  EXPECT_EQ(gaps[2], 2u);  // 0xFFFFFFFF and 0 were lost
  EXPECT_EQ(cam.counters().frames_dropped, 2u);
}

TEST(HalLinuxV4l2, EndOfFrameTimestampGivesExposureStartByReadoutAndExposure) {
  FakeVideoDevice dev;
  dev.timestamp_flags = V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC | V4L2_BUF_FLAG_TSTAMP_SRC_EOF;
  V4l2Camera cam(dev);
  V4l2CameraOptions o = options_for(dev);
  o.readout_ns = 20'000'000;
  ASSERT_TRUE(cam.open(o));
  ASSERT_TRUE(cam.start());
  ASSERT_TRUE(dev.capture(7, 2'000'000'000, 0));
  ImageFrame f;
  ASSERT_TRUE(cam.dequeue(0, f));
  EXPECT_EQ(f.info.exposure_start_ns, 2'000'000'000 - 20'000'000 - 10'000'000);
}

TEST(HalLinuxV4l2, BadFramesAreRefusedAndRequeued) {
  FakeVideoDevice dev;
  V4l2Camera cam(dev);
  ASSERT_TRUE(cam.open(options_for(dev)));
  ASSERT_TRUE(cam.start());
  ImageFrame f;
  ASSERT_TRUE(dev.capture(0, 1, 0, V4L2_BUF_FLAG_ERROR));
  EXPECT_EQ(cam.dequeue(0, f).code, Errc::kMalformed);
  ASSERT_TRUE(dev.capture(1, 2, 0, 0, /*short_by=*/100));
  EXPECT_EQ(cam.dequeue(0, f).code, Errc::kMalformed);
  EXPECT_EQ(dev.queued(), 4u);  // both buffers went back to the driver
  EXPECT_EQ(cam.counters().error_frames, 1u);
  EXPECT_EQ(cam.counters().short_frames, 1u);
  ASSERT_TRUE(dev.capture(2, 3, 0));
  EXPECT_TRUE(cam.dequeue(0, f));
}

TEST(HalLinuxV4l2, TimestampOnAnotherClockIsUnsupported) {
  FakeVideoDevice dev;
  dev.timestamp_flags = V4L2_BUF_FLAG_TIMESTAMP_COPY;
  V4l2Camera cam(dev);
  ASSERT_TRUE(cam.open(options_for(dev)));
  ASSERT_TRUE(cam.start());
  ASSERT_TRUE(dev.capture(0, 1, 0));
  ImageFrame f;
  EXPECT_EQ(cam.dequeue(0, f).code, Errc::kUnsupported);
}

TEST(HalLinuxV4l2, NoFrameTimesOutAndAllBuffersOnLoanIsRefused) {
  FakeVideoDevice dev;
  V4l2Camera cam(dev);
  V4l2CameraOptions o = options_for(dev);
  o.buffer_count = 2;
  ASSERT_TRUE(cam.open(o));
  ImageFrame f;
  EXPECT_EQ(cam.dequeue(0, f).code, Errc::kClosed);  // not streaming yet
  ASSERT_TRUE(cam.start());
  EXPECT_EQ(cam.dequeue(1'000'000, f).code, Errc::kTimeout);
  ImageFrame g;
  ASSERT_TRUE(dev.capture(0, 1, 0));
  ASSERT_TRUE(dev.capture(1, 2, 0));
  ASSERT_TRUE(cam.dequeue(0, f));
  ASSERT_TRUE(cam.dequeue(0, g));
  EXPECT_EQ(cam.dequeue(0, f).code, Errc::kInvalidArgument);
}

TEST(HalLinuxV4l2, ExposureAndGainAreClampedToTheDevicesRange) {
  FakeVideoDevice dev;
  V4l2Camera cam(dev);
  ASSERT_TRUE(cam.open(options_for(dev)));
  ExposureSettings applied;
  ASSERT_TRUE(cam.set_exposure({2'540'000, 200}, applied));
  EXPECT_EQ(applied.exposure_ns, 2'500'000);  // 25 units of 100 us
  EXPECT_EQ(applied.gain_steps, 64);          // the gain's maximum
  EXPECT_EQ(dev.controls[V4L2_CID_EXPOSURE_ABSOLUTE].value, 25);
  ASSERT_TRUE(cam.start());
  ASSERT_TRUE(dev.capture(0, 1, 0));
  ImageFrame f;
  ASSERT_TRUE(cam.dequeue(0, f));
  EXPECT_EQ(f.info.exposure, applied);

  FakeVideoDevice no_gain;
  no_gain.controls.erase(V4L2_CID_GAIN);
  V4l2Camera cam2(no_gain);
  ASSERT_TRUE(cam2.open(options_for(no_gain)));
  EXPECT_EQ(cam2.set_exposure({1'000'000, 16}, applied).code, Errc::kUnsupported);
}

TEST(HalLinuxV4l2, ExternalTriggerControlIsOptionalButMustExistWhenNamed) {
  constexpr std::uint32_t kTriggerId = V4L2_CID_USER_BASE + 0x1001;
  FakeVideoDevice dev;
  V4l2CameraOptions o = options_for(dev);
  o.trigger_control_id = kTriggerId;
  V4l2Camera cam(dev);
  EXPECT_EQ(cam.open(o).code, Errc::kUnsupported);
  dev.controls[kTriggerId] = {0, 1, 1, 0};
  ASSERT_TRUE(cam.open(o));
  EXPECT_TRUE(cam.external_trigger());
  EXPECT_EQ(dev.controls[kTriggerId].value, 1);
  V4l2Camera free_running(dev);
  ASSERT_TRUE(free_running.open(options_for(dev)));
  EXPECT_FALSE(free_running.external_trigger());
}

TEST(HalLinuxV4l2, TooFewBuffersGrantedFailsAndCloseFreesEverything) {
  FakeVideoDevice dev;
  dev.max_buffers_granted = 1;
  V4l2Camera cam(dev);
  EXPECT_EQ(cam.open(options_for(dev)).code, Errc::kIo);
  EXPECT_FALSE(dev.is_open);
  dev.max_buffers_granted = 32;
  ASSERT_TRUE(cam.open(options_for(dev)));
  ASSERT_TRUE(cam.start());
  cam.close();
  EXPECT_FALSE(dev.is_open);
  EXPECT_FALSE(dev.streaming);
  EXPECT_EQ(dev.unmaps, dev.maps);
  EXPECT_TRUE(dev.memory.empty());  // REQBUFS 0
}

TEST(HalLinuxV4l2, DequeueAndReleaseNeverAllocate) {
  FakeVideoDevice dev;
  V4l2Camera cam(dev);
  ASSERT_TRUE(cam.open(options_for(dev)));
  ASSERT_TRUE(cam.start());
  ImageFrame f;
  bool ok = true;
  std::size_t allocations = 0;
  for (std::uint32_t i = 0; i < 20; ++i) {
    ASSERT_TRUE(dev.capture(i, 1'000 + i, 0));  // the fake's deque may allocate: outside the scope
    executive::AllocationScope scope;
    ok = cam.dequeue(0, f).ok() && ok;
    ok = cam.release(f).ok() && ok;
    allocations += scope.allocations();
  }
  EXPECT_TRUE(ok);
  EXPECT_EQ(allocations, 0u);
}

TEST(HalLinuxV4l2, ControlRangeAndExposureUnits) {
  const V4l2ControlRange r{true, 16, 64, 4};
  EXPECT_EQ(clamp_to_range(3, r), 16);
  EXPECT_EQ(clamp_to_range(100, r), 64);
  EXPECT_EQ(clamp_to_range(25, r), 24);
  EXPECT_EQ(clamp_to_range(26, r), 28);
  EXPECT_EQ(clamp_to_range(63, {true, 0, 63, 4}), 60);  // the last step inside the range
  EXPECT_EQ(exposure_ns_to_v4l2_units(149'999), 1);
  EXPECT_EQ(exposure_ns_to_v4l2_units(150'000), 2);
  EXPECT_EQ(exposure_ns_to_v4l2_units(-5), 0);
  EXPECT_EQ(v4l2_units_to_exposure_ns(3), 300'000);
}

TEST(HalLinuxV4l2, KernelBoundaryRefusesWhatIsNotAVideoDevice) {
  V4l2Camera missing;  // the kernel's calls
  V4l2CameraOptions o;
  o.device_path = "/dev/navbox-no-such-video";
  EXPECT_EQ(missing.open(o).code, Errc::kNotFound);
  V4l2Camera not_video;
  o.device_path = "/dev/null";
  EXPECT_EQ(not_video.open(o).code, Errc::kUnsupported);
  EXPECT_FALSE(not_video.is_open());
}

}  // namespace
}  // namespace navbox::hal::linux_port
