// Image files for the stereo command and its tests: any format OpenCV reads,
// colour converted to 8-bit grey, and the matcher's view of it.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "companion/stereo/sgm/image_view.hpp"

namespace navbox::stereo {

/// Empty on success, else what went wrong (missing file, not an image).
[[nodiscard]] std::string read_grey_image(const std::string& path, cv::Mat& grey);

[[nodiscard]] GreyImageView grey_view(const cv::Mat& grey);
[[nodiscard]] DisparityX16View disparity_view(cv::Mat& disparity_x16);

}  // namespace navbox::stereo
