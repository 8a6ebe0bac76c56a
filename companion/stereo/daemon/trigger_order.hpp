// The order of the camera triggers the daemon accepts: every trigger is
// published at most once and in increasing trigger_seq. A repeated trigger
// or one older than the last accepted is refused; a jump forward is
// accepted and its gap counted (triggers the camera never delivered).
#pragma once

#include <cstdint>

namespace navbox::stereo {

enum class TriggerVerdict {
  kNext,        ///< the trigger after the last accepted (or the first)
  kAfterGap,    ///< accepted; triggers between the last and this one are missing
  kDuplicate,   ///< the last accepted trigger again: refused
  kOutOfOrder,  ///< older than the last accepted: refused
};

class TriggerOrder {
 public:
  /// Judges trigger_seq and, when it is accepted, makes it the last one.
  TriggerVerdict accept(std::uint64_t trigger_seq) {
    if (have_last_) {
      if (trigger_seq == last_) return TriggerVerdict::kDuplicate;
      if (trigger_seq < last_) return TriggerVerdict::kOutOfOrder;
    }
    const bool gap = have_last_ && trigger_seq > last_ + 1;
    if (gap) missing_ += trigger_seq - last_ - 1;
    last_ = trigger_seq;
    have_last_ = true;
    return gap ? TriggerVerdict::kAfterGap : TriggerVerdict::kNext;
  }

  /// Triggers skipped by the jumps forward so far.
  [[nodiscard]] std::uint64_t missing() const { return missing_; }

 private:
  std::uint64_t last_ = 0;
  std::uint64_t missing_ = 0;
  bool have_last_ = false;
};

}  // namespace navbox::stereo
