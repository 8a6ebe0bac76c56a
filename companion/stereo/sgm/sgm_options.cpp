#include "companion/stereo/sgm/sgm_options.hpp"

namespace navbox::stereo {

std::string check_sgm_setup(int width_px, int height_px, int disparities,
                            const SgmOptions& o) {
  using std::to_string;
  if (width_px < 16 || height_px < 8) {
    return "image of " + to_string(width_px) + "x" + to_string(height_px) +
           " px is too small: SGM needs at least 16x8 px";
  }
  if (disparities < 16 || disparities > kMaxDisparities || disparities % 16 != 0) {
    return "disparities = " + to_string(disparities) + " is not supported: use a multiple of 16 from 16 to " +
           to_string(kMaxDisparities) + " (e.g. 64 or 128)";
  }
  if (disparities > width_px) {
    return "disparities = " + to_string(disparities) + " exceeds the image width of " +
           to_string(width_px) + " px: use fewer disparities";
  }
  if (o.p1 < 1 || o.p2_base <= o.p1 || o.p2_base > kMaxP2Base) {
    return "penalties P1 = " + to_string(o.p1) + ", P2 = " + to_string(o.p2_base) +
           " are not supported: use 1 <= P1 < P2 <= " + to_string(kMaxP2Base);
  }
  if (o.uniqueness_percent < 0 || o.uniqueness_percent >= 100) {
    return "uniqueness = " + to_string(o.uniqueness_percent) + " % is not supported: use 0 to 99";
  }
  if (o.segment_min_size_px < 0 || o.segment_max_step_px < 0) {
    return "segment filter size and step must be 0 or more";
  }
  if (o.threads < 1 || o.threads > 64) {
    return "threads = " + to_string(o.threads) + " is not supported: use 1 to 64";
  }
  if (!simd_path_available(o.simd)) {
    return std::string("SIMD path '") + std::string(simd_path_name(o.simd)) +
           "' is not available on this build or CPU: use auto or scalar";
  }
  return {};
}

}  // namespace navbox::stereo
