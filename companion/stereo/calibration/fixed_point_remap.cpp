// Fixed-point bilinear remap: see fixed_point_remap.hpp.
#include "companion/stereo/calibration/fixed_point_remap.hpp"

#include <opencv2/imgproc.hpp>

namespace navbox::stereo {

static_assert(cv::INTER_BITS == 5, "map fractions are 1/32 pixel");

void remap_fixed_point(const cv::Mat& raw, const cv::Mat& map_xy, const cv::Mat& map_fraction, cv::Mat& out) {
  CV_Assert(raw.type() == CV_8UC1 && map_xy.type() == CV_16SC2 && map_fraction.type() == CV_16UC1);
  CV_Assert(map_xy.size() == map_fraction.size() && out.size() == map_xy.size() && out.type() == CV_8UC1);
  constexpr int kTab = cv::INTER_TAB_SIZE;  // 32 steps per pixel
  const int w = raw.cols;
  const int h = raw.rows;
  const auto pixel = [&](int x, int y) -> int {
    return (x >= 0 && x < w && y >= 0 && y < h) ? raw.ptr<std::uint8_t>(y)[x] : 0;
  };
  for (int v = 0; v < out.rows; ++v) {
    const cv::Vec2s* xy = map_xy.ptr<cv::Vec2s>(v);
    const std::uint16_t* frac = map_fraction.ptr<std::uint16_t>(v);
    std::uint8_t* dst = out.ptr<std::uint8_t>(v);
    for (int u = 0; u < out.cols; ++u) {
      const int x = xy[u][0];
      const int y = xy[u][1];
      const int fx = frac[u] & (kTab - 1);
      const int fy = (frac[u] >> cv::INTER_BITS) & (kTab - 1);
      int p00, p01, p10, p11;
      if (x >= 0 && y >= 0 && x + 1 < w && y + 1 < h) {
        const std::uint8_t* r0 = raw.ptr<std::uint8_t>(y) + x;
        const std::uint8_t* r1 = raw.ptr<std::uint8_t>(y + 1) + x;
        p00 = r0[0], p01 = r0[1], p10 = r1[0], p11 = r1[1];
      } else {
        p00 = pixel(x, y), p01 = pixel(x + 1, y), p10 = pixel(x, y + 1), p11 = pixel(x + 1, y + 1);
      }
      const int sum = p00 * (kTab - fx) * (kTab - fy) + p01 * fx * (kTab - fy) + p10 * (kTab - fx) * fy + p11 * fx * fy;
      dst[u] = static_cast<std::uint8_t>((sum + kTab * kTab / 2) / (kTab * kTab));
    }
  }
}

}  // namespace navbox::stereo
