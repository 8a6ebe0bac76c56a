// What the stereo daemon's loop counted: pairs in and out, the pairs it lost
// by reason, the gaps of the source.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace navbox::stereo {

enum class LossReason : std::uint8_t {
  kSourceError,        ///< the source could not read a pair
  kBadFormat,          ///< a frame of another size or pixel format than the calibration's
  kTriggerMismatch,    ///< left and right frame of different triggers
  kDuplicateTrigger,   ///< a trigger already accepted
  kOutOfOrderTrigger,  ///< a trigger older than the last accepted
  kBackendDown,        ///< submitted to, or in flight in, a backend that went down
  kBackendError,       ///< refused or mislaid by the backend
  kStopped,            ///< still in flight when a stop could not wait any longer
  kCount,
};

[[nodiscard]] constexpr const char* loss_reason_name(LossReason r) {
  switch (r) {
    case LossReason::kSourceError:
      return "source_error";
    case LossReason::kBadFormat:
      return "bad_format";
    case LossReason::kTriggerMismatch:
      return "trigger_mismatch";
    case LossReason::kDuplicateTrigger:
      return "duplicate_trigger";
    case LossReason::kOutOfOrderTrigger:
      return "out_of_order_trigger";
    case LossReason::kBackendDown:
      return "backend_down";
    case LossReason::kBackendError:
      return "backend_error";
    case LossReason::kStopped:
      return "stopped";
    case LossReason::kCount:
      break;
  }
  return "unknown";
}

inline constexpr std::size_t kLossReasonCount = static_cast<std::size_t>(LossReason::kCount);

struct StereoLoopCounters {
  std::uint64_t pairs_in = 0;   ///< pairs the source delivered
  std::uint64_t pairs_out = 0;  ///< pairs matched and handed to the outputs
  std::array<std::uint64_t, kLossReasonCount> lost{};
  std::uint64_t output_failures = 0;      ///< StereoOutput::publish() calls that failed
  std::uint64_t missing_triggers = 0;     ///< trigger_seq gaps: pairs the source never delivered
  std::uint64_t source_timeouts = 0;      ///< waits for a pair that timed out
  double longest_source_gap_ms = 0.0;     ///< longest time between two delivered pairs
  std::uint64_t backend_down_events = 0;  ///< times the backend went from up to down
  std::uint64_t backend_timeouts = 0;     ///< collects that timed out (the pair stays in flight)

  [[nodiscard]] std::uint64_t lost_total() const {
    std::uint64_t n = 0;
    for (const std::uint64_t v : lost) n += v;
    return n;
  }
  void count(LossReason r, std::uint64_t n = 1) { lost[static_cast<std::size_t>(r)] += n; }
  [[nodiscard]] std::uint64_t lost_by(LossReason r) const {
    return lost[static_cast<std::size_t>(r)];
  }
};

}  // namespace navbox::stereo
