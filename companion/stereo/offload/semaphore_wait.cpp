#include "companion/stereo/offload/semaphore_wait.hpp"

#include <cerrno>
#include <ctime>
#include <limits>

#include "hal/linux/monotonic_deadline.hpp"

namespace navbox::stereo::offload {

std::int64_t monotonic_deadline_ns(std::int64_t timeout_ns) {
  const std::int64_t now_ns = hal::linux_port::monotonic_now_ns();
  return timeout_ns > std::numeric_limits<std::int64_t>::max() - now_ns
             ? std::numeric_limits<std::int64_t>::max()
             : now_ns + timeout_ns;
}

SemaphoreWait wait_semaphore(sem_t& semaphore, std::int64_t timeout_ns) {
  if (timeout_ns <= 0) {
    if (sem_trywait(&semaphore) == 0) return SemaphoreWait::kPosted;
    return errno == EINTR ? SemaphoreWait::kInterrupted : SemaphoreWait::kTimeout;
  }
  const std::int64_t deadline_ns = monotonic_deadline_ns(timeout_ns);
  const timespec deadline = hal::linux_port::to_timespec(deadline_ns);
  if (sem_clockwait(&semaphore, CLOCK_MONOTONIC, &deadline) == 0) return SemaphoreWait::kPosted;
  return errno == EINTR ? SemaphoreWait::kInterrupted : SemaphoreWait::kTimeout;
}

}  // namespace navbox::stereo::offload
