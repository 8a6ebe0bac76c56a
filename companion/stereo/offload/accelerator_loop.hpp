// The card's side of the offload region: one SgmMatcher built for the used
// size with the segment filter off (census, cost, 8-path aggregation,
// winner-takes-all, left–right check — the stages the FPGA ran), matching
// the slots in turn as the host submits them.
#pragma once

#include <sys/types.h>

#include <csignal>
#include <cstdint>

#include "companion/stereo/offload/offload_region.hpp"
#include "companion/stereo/sgm/sgm_matcher.hpp"

namespace navbox::stereo::offload {

enum class LoopEnd {
  kStopRequested,  ///< SIGTERM or SIGINT
  kHostClosing,    ///< the host set host_closing
  kHostGone,       ///< the host process is no longer there
};

class AcceleratorLoop {
 public:
  /// The region must have passed check_region(). Throws std::invalid_argument
  /// when the matcher cannot be built for the region's size and options.
  AcceleratorLoop(OffloadRegion& region, const volatile std::sig_atomic_t& stop_requested);

  /// Matches pairs until a stop, the host closing or the host going away.
  /// Between pairs it looks for those every host_check_ms.
  LoopEnd run(std::int64_t host_check_ms);

  [[nodiscard]] std::uint64_t pairs_matched() const { return pairs_matched_; }
  [[nodiscard]] const SgmMatcher& matcher() const { return matcher_; }

 private:
  void match_slot(Slot& slot);
  [[nodiscard]] bool host_present() const;

  OffloadRegion& region_;
  const volatile std::sig_atomic_t& stop_requested_;
  pid_t host_pid_;
  pid_t parent_at_start_;
  SgmMatcher matcher_;
  std::uint64_t pairs_matched_ = 0;
};

}  // namespace navbox::stereo::offload
