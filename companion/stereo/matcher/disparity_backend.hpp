// The FPGA-host boundary (thesis Paper 3 §4.2): the stereo daemon hands
// rectified pairs to a disparity backend and takes the left view's disparity
// back, oldest first. A backend keeps up to pipeline_depth() pairs in flight,
// so the daemon can rectify and submit pair n+1 while pair n is matched and
// post-filter pair n while pair n+1 is matched. Two backends: the SGM matcher
// in this process (cpu_sgm_backend.hpp) and an accelerator process fed
// through shared memory (the FPGA card's place).
#pragma once

#include <cstdint>

#include "companion/stereo/sgm/image_view.hpp"

namespace navbox::stereo {

/// A rectified pair of one camera trigger.
struct RectifiedPair {
  std::uint64_t trigger_seq = 0;
  std::int64_t exposure_start_ns = 0;
  GreyImageView left;
  GreyImageView right;
};

/// What collect() hands back beside the disparity image.
struct DisparityStamp {
  std::uint64_t trigger_seq = 0;
  std::int64_t exposure_start_ns = 0;
  /// Time from submit() to the disparity being ready, in milliseconds.
  double match_ms = 0.0;
};

enum class BackendStatus {
  kOk,
  kBusy,          ///< pipeline_depth() pairs are in flight: collect() first
  kEmpty,         ///< nothing in flight to collect
  kTimeout,       ///< the oldest pair is not matched yet
  kSizeMismatch,  ///< an image does not have the backend's size
  kDown,          ///< the backend is gone (accelerator process died); pairs in flight are lost
};

class DisparityBackend {
 public:
  virtual ~DisparityBackend() = default;

  /// Takes a copy of the pair (the caller may reuse its images at once).
  virtual BackendStatus submit(const RectifiedPair& pair) = 0;

  /// Waits up to timeout_ns for the oldest pair in flight and writes its
  /// disparity (16 × px, kInvalidDisparityX16 where none) into disparity.
  virtual BackendStatus collect(std::int64_t timeout_ns, DisparityStamp& stamp,
                                const DisparityX16View& disparity) = 0;

  /// Pairs this backend accepts before one must be collected.
  [[nodiscard]] virtual int pipeline_depth() const = 0;
  [[nodiscard]] virtual int in_flight() const = 0;
  /// "cpu" or "offload", for reports.
  [[nodiscard]] virtual const char* name() const = 0;
};

/// The message for a status other than kOk.
[[nodiscard]] const char* describe(BackendStatus status);

}  // namespace navbox::stereo
