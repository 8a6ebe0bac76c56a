// Pairs each camera trigger (rt/navbox/trigger) with the true camera pose at
// that exposure (rt/navbox/sim_camera_pose) by sequence number, whichever of
// the two arrives first. A pair is released once, in increasing seq order: a
// pair completing after a newer one was released is stale and counted. A
// slot overwritten by a newer seq before its pair completed is counted
// unpaired. Fixed capacity, no allocation.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "rt_core/estimation/inputs.hpp"
#include "messages/out_samples.hpp"

namespace navbox::vo {

struct TriggerPosePair {
  estimation::TriggerEvent trigger;
  link::SimCameraPose pose;
};

class TriggerPosePairing {
 public:
  static constexpr std::size_t kSlots = 64;

  struct Counters {
    std::uint64_t paired = 0;
    std::uint64_t unpaired = 0;       ///< a half evicted before its partner came
    std::uint64_t stale = 0;          ///< completed after a newer pair was released
    std::uint64_t time_mismatch = 0;  ///< trigger and pose of one seq with different t_ns
    std::uint64_t duplicate = 0;      ///< the same half twice
  };

  std::optional<TriggerPosePair> add_trigger(const estimation::TriggerEvent& t) {
    Slot& s = slot_for(t.seq);
    if (s.has_trigger) {
      ++counters_.duplicate;
      return std::nullopt;
    }
    s.has_trigger = true;
    s.pair.trigger = t;
    return complete(s);
  }

  std::optional<TriggerPosePair> add_pose(const link::SimCameraPose& p) {
    Slot& s = slot_for(p.seq);
    if (s.has_pose) {
      ++counters_.duplicate;
      return std::nullopt;
    }
    s.has_pose = true;
    s.pair.pose = p;
    return complete(s);
  }

  [[nodiscard]] const Counters& counters() const { return counters_; }
  [[nodiscard]] std::uint64_t last_released_seq() const { return last_released_; }

 private:
  struct Slot {
    std::uint64_t seq = 0;  // 0: empty
    bool has_trigger = false, has_pose = false;
    TriggerPosePair pair{};
  };

  Slot& slot_for(std::uint64_t seq) {
    Slot& s = slots_[seq % kSlots];
    if (s.seq != seq) {
      if (s.seq != 0 && (s.has_trigger != s.has_pose)) ++counters_.unpaired;
      s = Slot{};
      s.seq = seq;
    }
    return s;
  }

  std::optional<TriggerPosePair> complete(Slot& s) {
    if (!(s.has_trigger && s.has_pose)) return std::nullopt;
    const TriggerPosePair pair = s.pair;
    const std::uint64_t seq = s.seq;
    s = Slot{};
    if (pair.trigger.t_ns != pair.pose.t_ns) {
      ++counters_.time_mismatch;
      return std::nullopt;
    }
    if (seq <= last_released_) {
      ++counters_.stale;
      return std::nullopt;
    }
    last_released_ = seq;
    ++counters_.paired;
    return pair;
  }

  std::array<Slot, kSlots> slots_{};
  std::uint64_t last_released_ = 0;
  Counters counters_{};
};

}  // namespace navbox::vo
