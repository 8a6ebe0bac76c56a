// Why the link thread refused a sample that arrived over DDS (before it could
// reach the filter's in-rings), and the link's counters. Every refusal is
// counted; a refused sample never reaches an in-ring.
#pragma once

#include <array>
#include <cstdint>

namespace navbox::link {

enum class LinkRejection : std::uint8_t {
  kNonFinite,               ///< NaN or Inf in any number
  kCovarianceNotSymmetric,  ///< |C - Cᵀ| beyond rounding
  kCovarianceNotPd,         ///< Cholesky failed: not positive definite
  kKeyframeCount,           ///< keyframe_count outside 0..8
  kKeyframeId,              ///< listed keyframe 0 or after seq_end
  kSeqOrder,                ///< seq 0, or delta pose with seq_end <= seq_start
  kUnknownLine,             ///< trigger line not configured on this board
  kQuaternionNorm,          ///< | |q| - 1 | beyond tolerance
  kCount
};

inline constexpr const char* link_rejection_name(LinkRejection r) {
  constexpr std::array<const char*, std::size_t(LinkRejection::kCount)> names = {
      "non_finite",        "covariance_not_symmetric",
      "covariance_not_pd", "keyframe_count",
      "keyframe_id",       "seq_order",
      "unknown_line",      "quaternion_norm"};
  return names[std::size_t(r)];
}

struct LinkRejectionCounters {
  std::array<std::uint64_t, std::size_t(LinkRejection::kCount)> count{};
  void add(LinkRejection r) { ++count[std::size_t(r)]; }
  [[nodiscard]] std::uint64_t operator[](LinkRejection r) const { return count[std::size_t(r)]; }
  [[nodiscard]] std::uint64_t total() const {
    std::uint64_t t = 0;
    for (auto c : count) t += c;
    return t;
  }
};

}  // namespace navbox::link
