// The fields both calibration formats share for one camera: pinhole
// intrinsics [fu, fv, cu, cv], radial-tangential coefficients [k1, k2, p1,
// p2], resolution [w, h], and the names each format gives the models.
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace navbox::stereo {

struct CameraFileFields {
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Vec4d D{};
  cv::Size resolution{};
};

/// Builds the fields; kUnsupportedModel unless camera_model is "pinhole" and
/// distortion_model one of "radtan", "radial-tangential", "plumb_bob".
CameraFileFields camera_fields(const std::string& camera_model, const std::string& distortion_model,
                               const std::vector<double>& intrinsics, const std::vector<double>& distortion,
                               const std::vector<double>& resolution, const std::string& where,
                               const std::string& file);

/// A 4x4 transform from 16 row-major numbers.
cv::Matx44d transform_from_rows(const std::vector<double>& rows16);

}  // namespace navbox::stereo
