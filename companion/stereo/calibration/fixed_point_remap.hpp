// Applies a fixed-point rectification map (initUndistortRectifyMap with
// CV_16SC2: whole-pixel source coordinates, and CV_16UC1 indices of the
// 1/32-pixel fraction) to an 8-bit grey image with bilinear weights,
// neighbours outside the raw image reading 0 (BORDER_CONSTANT). The result
// is cv::remap's to within one grey level; unlike cv::remap, which allocates
// two block buffers on every call, it never allocates.
#pragma once

#include <opencv2/core.hpp>

namespace navbox::stereo {

/// raw: CV_8UC1; map_xy: CV_16SC2 and map_fraction: CV_16UC1 of the output's
/// size; out: preallocated CV_8UC1 of the maps' size.
void remap_fixed_point(const cv::Mat& raw, const cv::Mat& map_xy, const cv::Mat& map_fraction, cv::Mat& out);

}  // namespace navbox::stereo
