// VirtualClock: lock-step virtual time (see virtual_clock.hpp).
#include "hal/mock/clock/virtual_clock.hpp"

namespace navbox::mock {

void VirtualClock::raise_to(std::int64_t t_ns) {
  std::int64_t now = now_ns_.load(std::memory_order_acquire);
  while (now < t_ns && !now_ns_.compare_exchange_weak(now, t_ns, std::memory_order_acq_rel,
                                                      std::memory_order_acquire)) {
  }
}

hal::Status VirtualClock::sleep_until_ns(std::int64_t t_ns) {
  raise_to(t_ns);
  return hal::Status::success();
}

hal::Status VirtualClock::set_ns(std::int64_t t_ns) {
  if (t_ns < now_ns()) {
    return hal::Status::failure(hal::Errc::kInvalidArgument,
                                "VirtualClock::set_ns: time would go backwards");
  }
  raise_to(t_ns);
  return hal::Status::success();
}

hal::Status VirtualClock::advance_ns(std::int64_t dt_ns) {
  if (dt_ns < 0) {
    return hal::Status::failure(hal::Errc::kInvalidArgument,
                                "VirtualClock::advance_ns: negative step");
  }
  now_ns_.fetch_add(dt_ns, std::memory_order_acq_rel);
  return hal::Status::success();
}

}  // namespace navbox::mock
