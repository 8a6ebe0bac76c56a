// Checks on samples that arrive over DDS from another process, before they
// may reach the filter's in-rings. A sample from the network is hostile until
// proven otherwise: every number finite, covariance symmetric positive
// definite, quaternion of unit norm, sequence numbers ordered, line known,
// keyframe list within its fixed capacity. Allocation-free (Eigen fixed 6x6).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "messages/link_rejection.hpp"
#include "messages/msg_conversions.hpp"

namespace navbox::link {

struct SampleValidationOptions {
  static constexpr std::size_t kMaxLines = 4;
  std::array<std::uint32_t, kMaxLines> lines{0, 0, 0, 0};  ///< trigger lines of this board
  std::size_t line_count = 1;
  double quaternion_norm_tolerance = 1e-6;  ///< | |q| - 1 | allowed (normalized on accept)
  double symmetry_tolerance = 1e-9;         ///< relative to max |C_ij|

  [[nodiscard]] bool knows_line(std::uint32_t line) const {
    for (std::size_t i = 0; i < line_count && i < kMaxLines; ++i)
      if (lines[i] == line) return true;
    return false;
  }
};

/// The reason to refuse m, or nullopt when it is acceptable.
std::optional<LinkRejection> check(const DeltaPoseMsg& m, const SampleValidationOptions& o);
std::optional<LinkRejection> check(const PrfObservationMsg& m, const SampleValidationOptions& o);

/// Covariance checks alone (row-major 6x6).
std::optional<LinkRejection> check_covariance(const double (&c)[36], double symmetry_tolerance);

}  // namespace navbox::link
