#include "companion/stereo/calibration/calibration_error.hpp"

namespace navbox::stereo {

const char* describe(CalibrationErrorKind kind) {
  switch (kind) {
    case CalibrationErrorKind::kMissingFile: return "missing calibration file";
    case CalibrationErrorKind::kMalformedYaml: return "malformed YAML";
    case CalibrationErrorKind::kMissingKey: return "missing key";
    case CalibrationErrorKind::kUnsupportedModel: return "unsupported camera model";
    case CalibrationErrorKind::kBadValue: return "bad value";
    case CalibrationErrorKind::kNotRotation: return "not a rotation";
    case CalibrationErrorKind::kZeroBaseline: return "zero baseline";
    case CalibrationErrorKind::kResolutionMismatch: return "resolution mismatch";
    case CalibrationErrorKind::kCannotRectify: return "cannot rectify";
  }
  return "calibration error";
}

}  // namespace navbox::stereo
