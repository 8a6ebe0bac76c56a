// Bounded waits on a process-shared POSIX semaphore, timed on
// CLOCK_MONOTONIC (sem_clockwait), so that a wall-clock step neither
// shortens nor stretches a wait.
#pragma once

#include <semaphore.h>

#include <cstdint>

namespace navbox::stereo::offload {

enum class SemaphoreWait {
  kPosted,       ///< the count was taken
  kTimeout,      ///< timeout_ns passed with a zero count
  kInterrupted,  ///< a signal handler ran (the caller checks its stop flag)
};

/// Takes one count of the semaphore, waiting up to timeout_ns (≤ 0: no wait).
[[nodiscard]] SemaphoreWait wait_semaphore(sem_t& semaphore, std::int64_t timeout_ns);

/// hal::linux_port::monotonic_now_ns() + timeout_ns, saturated (a timeout of
/// INT64_MAX waits for ever).
[[nodiscard]] std::int64_t monotonic_deadline_ns(std::int64_t timeout_ns);

}  // namespace navbox::stereo::offload
