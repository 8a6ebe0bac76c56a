// The true body state at each camera trigger, keyed by trigger sequence
// number, in a bounded ring (the newest `capacity` triggers). This is the
// "truth keyed by trigger sequence" of DESIGN.md that simulated vision
// sensors render their measurements from.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/world/truth_state.hpp"

namespace navbox::sim {

class TriggerPoseHistory {
 public:
  explicit TriggerPoseHistory(std::size_t capacity = 4096) : slots_(capacity) {}

  void record(std::uint64_t seq, const TruthState& truth) {
    Slot& s = slots_[seq % slots_.size()];
    s.seq = seq;
    s.truth = truth;
  }

  /// The true state at trigger seq, or nullptr if never recorded or evicted.
  const TruthState* find(std::uint64_t seq) const {
    const Slot& s = slots_[seq % slots_.size()];
    return (s.seq == seq && seq != 0) ? &s.truth : nullptr;
  }

  std::size_t capacity() const { return slots_.size(); }

 private:
  struct Slot {
    std::uint64_t seq = 0;  // 0: empty (sequence numbers start at 1)
    TruthState truth;
  };
  std::vector<Slot> slots_;  // sized once at construction
};

}  // namespace navbox::sim
