// A camera hardware trigger captured on a GPIO line: the start of an
// exposure, as the trigger-capture driver delivers it.
#pragma once

#include <cstdint>

namespace navbox::hal {

struct TriggerEvent {
  std::uint32_t line = 0;   ///< trigger line (one per camera or camera pair)
  std::uint64_t seq = 0;    ///< sequence number on that line, strictly increasing
  std::int64_t t_ns = 0;    ///< kernel timestamp of the edge
};

}  // namespace navbox::hal
