// The EuRoC / ASL dataset port: pairing by timestamp, counting what cannot
// be paired; on the shared V1_01 excerpt (cam1/data.csv lists 4 images that
// are absent) and on a small untidy folder.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "companion/stereo/source/euroc_stereo_dataset.hpp"
#include "tests/unit/stereo/fixture_files.hpp"

namespace navbox::stereo {
namespace {

TEST(EurocStereoDataset, RealExcerptPairsAllLeftFramesAndCountsTheMissingRight) {
  const auto mav0 = testing::euroc_mav0();
  if (mav0.empty()) {
    GTEST_SKIP() << "no EuRoC excerpt at " << NAVBOX_SHARED_DATA_DIR << "/euroc/V1_01_micro";
  }
  const EurocStereoDataset d(mav0.parent_path().string());
  const EurocDatasetReport& r = d.report();
  EXPECT_EQ(r.pairs, 95u);
  EXPECT_EQ(r.cam0.rows, 95u);
  EXPECT_EQ(r.cam1.rows, 99u);
  EXPECT_EQ(r.cam0.missing_files, 0u);
  EXPECT_EQ(r.cam1.missing_files, 4u);
  EXPECT_EQ(r.cam0.unpaired + r.cam1.unpaired, 0u);
  ASSERT_EQ(d.pairs().size(), 95u);
  for (std::size_t i = 0; i < d.pairs().size(); ++i) {
    EXPECT_EQ(d.pairs()[i].sequence, i);
    if (i > 0) {
      EXPECT_GT(d.pairs()[i].t_ns, d.pairs()[i - 1].t_ns);
    }
  }
  EXPECT_EQ(d.pairs().front().t_ns, 1403715273262142976);
  cv::Mat left, right;
  std::string why;
  ASSERT_TRUE(d.load(94, left, right, why)) << why;
  EXPECT_EQ(left.size(), cv::Size(752, 480));
  EXPECT_EQ(right.type(), CV_8UC1);
  EXPECT_FALSE(d.load(95, left, right, why));
}

TEST(EurocStereoDataset, UntidyFolderIsPairedAndCounted) {
  testing::TempDir dir;
  const cv::Mat grey(4, 6, CV_8UC1, cv::Scalar(7));
  const cv::Mat colour(4, 6, CV_8UC3, cv::Scalar(1, 2, 3));
  const auto put = [&](const std::string& cam, const std::string& name, const cv::Mat& image) {
    cv::imwrite((dir.path() / "mav0" / cam / "data" / name).string(), image);
  };
  std::filesystem::create_directories(dir.path() / "mav0/cam0/data");
  std::filesystem::create_directories(dir.path() / "mav0/cam1/data");
  for (const char* n : {"100.png", "200.png", "300.png", "400.png"}) put("cam0", n, grey);
  for (const char* n : {"100.png", "300.png", "450.png"}) put("cam1", n, grey);
  put("cam1", "201.png", colour);
  // Out of order, CRLF, a malformed row, a row without its image.
  dir.write("mav0/cam0/data.csv", "#timestamp [ns],filename\r\n300,300.png\r\n100,100.png\r\n200,200.png\r\n"
                                  "oops\r\n400,400.png\r\n");
  dir.write("mav0/cam1/data.csv", "#timestamp [ns],filename\n100,100.png\n201,201.png\n300,300.png\n"
                                  "350,350.png\n450,450.png\n");
  const EurocStereoDataset d(dir.path().string(), /*pairing_tolerance_ns=*/5);
  const EurocDatasetReport& r = d.report();
  EXPECT_EQ(r.cam0.rows, 5u);
  EXPECT_EQ(r.cam0.malformed_rows, 1u);
  EXPECT_EQ(r.cam1.missing_files, 1u);  // 350.png
  EXPECT_EQ(r.pairs, 3u);               // 100, 200~201, 300
  EXPECT_EQ(r.cam0.unpaired, 1u);       // 400
  EXPECT_EQ(r.cam1.unpaired, 1u);       // 450
  ASSERT_EQ(d.pairs().size(), 3u);
  EXPECT_EQ(d.pairs()[1].t_ns, 200);
  EXPECT_EQ(d.pairs()[2].sequence, 2u);
  cv::Mat left, right;
  std::string why;
  EXPECT_TRUE(d.load(0, left, right, why)) << why;
  EXPECT_FALSE(d.load(1, left, right, why));  // 201.png is colour
  EXPECT_NE(why.find("not an 8-bit grey image"), std::string::npos) << why;
}

TEST(EurocStereoDataset, FolderWithoutDataCsvIsRefused) {
  testing::TempDir dir;
  EXPECT_THROW(EurocStereoDataset(dir.path().string()), DatasetError);
}

}  // namespace
}  // namespace navbox::stereo
