// PFM as Middlebury writes it: header, negative scale for little-endian,
// rows bottom to top; +infinity survives the round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "companion/stereo/pfm_io.hpp"

namespace navbox::stereo::test {
namespace {

TEST(Pfm, HeaderRowOrderAndRoundTrip) {
  FloatImage img{3, 2, {1.0f, 2.0f, 3.0f, 4.5f, std::numeric_limits<float>::infinity(), 6.0f}};
  const std::string path = ::testing::TempDir() + "navbox_stereo_test.pfm";
  ASSERT_EQ(write_pfm(path, img), "");
  std::ifstream in(path, std::ios::binary);
  std::stringstream all;
  all << in.rdbuf();
  const std::string bytes = all.str();
  ASSERT_EQ(bytes.substr(0, 12), "Pf\n3 2\n-1.0\n");
  ASSERT_EQ(bytes.size(), 12u + 6u * sizeof(float));
  float first;
  std::memcpy(&first, bytes.data() + 12, sizeof first);
  EXPECT_EQ(first, 4.5f);  // the bottom row comes first
  FloatImage back;
  ASSERT_EQ(read_pfm(path, back), "");
  EXPECT_EQ(back.width_px, 3);
  EXPECT_EQ(back.height_px, 2);
  EXPECT_EQ(back.pixels[1], 2.0f);
  EXPECT_TRUE(std::isinf(back.pixels[4]));
  std::remove(path.c_str());
}

TEST(Pfm, ReadRefusesOtherFiles) {
  FloatImage img;
  EXPECT_NE(read_pfm("/nonexistent/x.pfm", img), "");
}

}  // namespace
}  // namespace navbox::stereo::test
