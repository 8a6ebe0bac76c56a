// Why a calibration file cannot be used: a kind to branch on and a message
// that names the file, the key and what to fix.
#pragma once

#include <stdexcept>
#include <string>

namespace navbox::stereo {

enum class CalibrationErrorKind {
  kMissingFile,         ///< the file cannot be opened
  kMalformedYaml,       ///< not YAML
  kMissingKey,          ///< a key the format requires is absent or of the wrong shape
  kUnsupportedModel,    ///< a camera or distortion model other than pinhole + radial-tangential
  kBadValue,            ///< NaN, infinity, a non-positive focal length, a principal point outside the image
  kNotRotation,         ///< the rotation of an extrinsic transform is not orthonormal with det +1
  kZeroBaseline,        ///< the cameras are (nearly) at the same place
  kResolutionMismatch,  ///< the two cameras, or a camera and its images, differ in size
  kCannotRectify,       ///< a pair that cannot be rectified for horizontal disparity
};

[[nodiscard]] const char* describe(CalibrationErrorKind kind);

class CalibrationError : public std::runtime_error {
 public:
  CalibrationError(CalibrationErrorKind kind, const std::string& message)
      : std::runtime_error(std::string(describe(kind)) + ": " + message), kind_(kind) {}
  [[nodiscard]] CalibrationErrorKind kind() const { return kind_; }

 private:
  CalibrationErrorKind kind_;
};

}  // namespace navbox::stereo
