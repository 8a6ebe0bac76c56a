// The EuRoC recording as the daemon's frame source: pairs numbered in
// timestamp order with cam0's timestamp as exposure start, the end of the
// stream, unreadable pairs as errors, and a paced replay that skips the
// pairs a slow consumer could not take (the gap shows in trigger_seq).
#include <gtest/gtest.h>

#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "companion/stereo/source/euroc_frame_source.hpp"
#include "tests/unit/stereo/fixture_files.hpp"

namespace navbox::stereo {
namespace {

/// n pairs of 8 x 6 grey images 50 ms apart; pair `colour_pair` is colour.
std::string write_recording(const testing::TempDir& dir, int n, int colour_pair = -1) {
  const cv::Mat grey(6, 8, CV_8UC1, cv::Scalar(9));
  const cv::Mat colour(6, 8, CV_8UC3, cv::Scalar(1, 2, 3));
  for (const char* cam : {"cam0", "cam1"}) {
    std::filesystem::create_directories(dir.path() / "mav0" / cam / "data");
    std::string csv = "#timestamp [ns],filename\n";
    for (int i = 0; i < n; ++i) {
      const std::string t = std::to_string(1'000'000'000LL + i * 50'000'000LL);
      cv::imwrite((dir.path() / "mav0" / cam / "data" / (t + ".png")).string(),
                  i == colour_pair ? colour : grey);
      csv += t + "," + t + ".png\n";
    }
    dir.write(std::string("mav0/") + cam + "/data.csv", csv);
  }
  return dir.path().string();
}

TEST(EurocFrameSource, DeliversEveryPairInOrderThenEnds) {
  const testing::TempDir dir;
  EurocFrameSource source(write_recording(dir, 3), {ReplayPace::Mode::kAsFastAsPossible});
  StereoFramePair pair;
  for (std::uint64_t i = 0; i < 3; ++i) {
    ASSERT_EQ(source.next(0, pair), FrameSourceStatus::kPair) << source.error_detail();
    EXPECT_EQ(pair.left.info.trigger_seq, i);
    EXPECT_EQ(pair.right.info.trigger_seq, i);
    EXPECT_EQ(pair.left.info.exposure_start_ns, 1'000'000'000LL + std::int64_t(i) * 50'000'000LL);
    EXPECT_EQ(pair.left.format.width_px, 8u);
    EXPECT_EQ(pair.left.format.height_px, 6u);
    EXPECT_EQ(pair.left.format.pixel, hal::PixelFormat::kGrey8);
    EXPECT_EQ(pair.left.pixels.size(), std::size_t(pair.left.format.stride_bytes) * 6);
    EXPECT_EQ(pair.left.pixels[0], 9);
    source.release(pair);
  }
  EXPECT_EQ(source.next(0, pair), FrameSourceStatus::kEndOfStream);
}

TEST(EurocFrameSource, AnUnreadablePairIsAnErrorAndTheNextOneComes) {
  const testing::TempDir dir;
  EurocFrameSource source(write_recording(dir, 3, 1), {ReplayPace::Mode::kAsFastAsPossible});
  StereoFramePair pair;
  EXPECT_EQ(source.next(0, pair), FrameSourceStatus::kPair);
  EXPECT_EQ(source.next(0, pair), FrameSourceStatus::kError);
  EXPECT_NE(std::string(source.error_detail()).find("not an 8-bit grey image"), std::string::npos);
  ASSERT_EQ(source.next(0, pair), FrameSourceStatus::kPair);
  EXPECT_EQ(pair.left.info.trigger_seq, 2u);
}

TEST(EurocFrameSource, APacedReplaySkipsWhatASlowConsumerMissed) {
  const testing::TempDir dir;
  EurocFrameSource source(write_recording(dir, 8), {ReplayPace::Mode::kFixedRate, 10.0});
  StereoFramePair pair;
  ASSERT_EQ(source.next(-1, pair), FrameSourceStatus::kPair);
  EXPECT_EQ(pair.left.info.trigger_seq, 0u);
  // Not due yet: a poll times out.
  EXPECT_EQ(source.next(0, pair), FrameSourceStatus::kTimeout);
  std::this_thread::sleep_for(std::chrono::milliseconds(350));  // pairs 1..3 are due by now
  ASSERT_EQ(source.next(-1, pair), FrameSourceStatus::kPair);
  EXPECT_GE(pair.left.info.trigger_seq, 3u);  // the newest due pair (later if this machine stalled)
  EXPECT_EQ(source.skipped(), pair.left.info.trigger_seq - 1);
}

TEST(EurocFrameSource, AFolderWithoutARecordingIsRefused) {
  const testing::TempDir dir;
  EXPECT_THROW(EurocFrameSource(dir.path().string(), {}), DatasetError);
}

}  // namespace
}  // namespace navbox::stereo
