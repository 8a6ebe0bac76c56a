// The in-process backend of the FPGA-host boundary: the SGM matcher on this
// computer's cores. One pair in flight; collect() matches it on the calling
// thread (and the matcher's own worker threads).
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "companion/stereo/matcher/disparity_backend.hpp"
#include "companion/stereo/sgm/sgm_matcher.hpp"

namespace navbox::stereo {

class CpuSgmBackend final : public DisparityBackend {
 public:
  /// Throws std::invalid_argument when the matcher cannot be built.
  CpuSgmBackend(int width_px, int height_px, int disparities, const SgmOptions& options);

  BackendStatus submit(const RectifiedPair& pair) override;
  BackendStatus collect(std::int64_t timeout_ns, DisparityStamp& stamp,
                        const DisparityX16View& disparity) override;
  [[nodiscard]] int pipeline_depth() const override { return 1; }
  [[nodiscard]] int in_flight() const override { return pending_ ? 1 : 0; }
  [[nodiscard]] const char* name() const override { return "cpu"; }

  [[nodiscard]] const SgmMatcher& matcher() const { return matcher_; }

 private:
  SgmMatcher matcher_;
  std::vector<std::uint8_t> left_;
  std::vector<std::uint8_t> right_;
  DisparityStamp stamp_;
  std::chrono::steady_clock::time_point submitted_;
  bool pending_ = false;
};

}  // namespace navbox::stereo
