// How a mock device waits: in virtual (lock-step) time it never blocks, in
// real time it blocks on the real monotonic clock up to the caller's timeout.
#pragma once

#include <cstdint>

namespace navbox::mock {

enum class TimeMode : std::uint8_t {
  kVirtual,   ///< lock-step simulation: a wait returns kTimeout at once when nothing is there
  kRealTime,  ///< whole-system runs: a wait blocks up to its timeout on CLOCK_MONOTONIC
};

}  // namespace navbox::mock
