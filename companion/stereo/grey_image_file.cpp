#include "companion/stereo/grey_image_file.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace navbox::stereo {

std::string read_grey_image(const std::string& path, cv::Mat& grey) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "no image file " + path;
  cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) return path + " is not an image OpenCV can read (PNG, PGM, JPEG, ...)";
  if (image.depth() != CV_8U) {
    cv::Mat scaled;
    image.convertTo(scaled, CV_8U, image.depth() == CV_16U ? 1.0 / 256.0 : 1.0);
    image = scaled;
  }
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  } else {
    grey = image;
  }
  return {};
}

GreyImageView grey_view(const cv::Mat& grey) {
  return {grey.ptr<std::uint8_t>(0), grey.cols, grey.rows, static_cast<std::ptrdiff_t>(grey.step1())};
}

DisparityX16View disparity_view(cv::Mat& disparity_x16) {
  return {disparity_x16.ptr<std::int16_t>(0), disparity_x16.cols, disparity_x16.rows,
          static_cast<std::ptrdiff_t>(disparity_x16.step1())};
}

}  // namespace navbox::stereo
