#include "companion/stereo/daemon/png_stereo_writer.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <system_error>

namespace navbox::stereo {

PngStereoWriter::PngStereoWriter(std::string dir, int width_px, int height_px, int disparities)
    : dir_(std::move(dir)),
      disparities_(disparities),
      disparity_8u_(height_px, width_px, CV_8UC1),
      invalid_mask_(height_px, width_px, CV_8UC1),
      colour_(height_px, width_px, CV_8UC3) {}

bool PngStereoWriter::publish(const StereoResult& r) {
  const cv::Mat left(r.left_rect.height_px, r.left_rect.width_px, CV_8UC1,
                     const_cast<std::uint8_t*>(r.left_rect.data),
                     std::size_t(r.left_rect.stride_px));
  const cv::Mat disparity(r.disparity.height_px, r.disparity.width_px, CV_16SC1, r.disparity.data,
                          std::size_t(r.disparity.stride_px) * sizeof(std::int16_t));
  // 0 .. disparities px onto 0 .. 255.
  disparity.convertTo(disparity_8u_, CV_8U,
                      255.0 / (double(kDisparityScale) * double(disparities_)));
  cv::applyColorMap(disparity_8u_, colour_, cv::COLORMAP_TURBO);
  cv::compare(disparity, cv::Scalar(kInvalidDisparityX16), invalid_mask_, cv::CMP_EQ);
  colour_.setTo(cv::Scalar(0, 0, 0), invalid_mask_);
  char name[32];
  std::snprintf(name, sizeof name, "%06llu", static_cast<unsigned long long>(r.trigger_seq));
  const std::string stem = dir_ + "/" + name;
  return cv::imwrite(stem + "_left_rect.png", left) &&
         cv::imwrite(stem + "_disparity.png", colour_);
}

std::string prepare_png_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    return "--png " + dir + ": cannot make the folder (" + ec.message() +
           "); give a folder you can write to";
  }
  if (::access(dir.c_str(), W_OK) != 0)
    return "--png " + dir + ": the folder is not writable; give another";
  return {};
}

}  // namespace navbox::stereo
