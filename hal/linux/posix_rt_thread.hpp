// POSIX real-time threads and process memory locking for the RT core
// (DESIGN.md "Threads"): SCHED_FIFO with an explicit priority (never
// inherited), CPU affinity, and a stack that start() maps and prefaults
// before the body runs, so the body never takes a page fault on its stack.
#pragma once

#include <pthread.h>

#include <atomic>
#include <cstddef>

#include "hal/interfaces/rt_thread.hpp"
#include "hal/interfaces/status.hpp"

namespace navbox::hal::linux_port {

struct RtStartReport {
  bool fifo_granted = false;
  bool affinity_granted = false;
  bool stack_prefaulted = false;
  char message[160] = {};
};

struct RtStartGrant;  ///< what start() asks of the kernel (posix_rt_thread.cpp)

class PosixRtThread {
 public:
  PosixRtThread() = default;
  PosixRtThread(const PosixRtThread&) = delete;
  PosixRtThread& operator=(const PosixRtThread&) = delete;
  ~PosixRtThread();  // joins if still running

  /// Starts body(arg) on a new pthread with attrs (SCHED_FIFO priority, CPU,
  /// stack size; the stack is allocated and prefaulted by start(), before
  /// body runs). kStrict: any refusal → failure Status, no thread started.
  /// kBestEffort: falls back to SCHED_OTHER / no affinity and reports it.
  Status start(const RtThreadAttributes& attrs, RtPolicy policy, void (*body)(void*), void* arg,
               RtStartReport& report);
  /// Waits for the body to return and frees the stack. kClosed if no thread.
  Status join();
  /// True from a successful start() until the body returns.
  [[nodiscard]] bool running() const { return running_.load(std::memory_order_acquire); }

 private:
  static void* entry(void* self);
  /// Maps the guard page and the stack (size rounded up to pages, at least
  /// PTHREAD_STACK_MIN) and prefaults the stack if asked.
  Status map_stack(const RtThreadAttributes& attrs, RtStartReport& report,
                   unsigned char*& stack_base, std::size_t& stack);
  /// pthread_create on the mapped stack; best effort retries without
  /// SCHED_FIFO when it is refused (EPERM). Releases the stack on failure.
  Status create_thread(const RtThreadAttributes& attrs, bool strict, unsigned char* stack_base,
                       std::size_t stack, RtStartReport& report, RtStartGrant& grant);
  void release_stack();

  pthread_t thread_{};
  bool joinable_ = false;
  std::atomic<bool> running_{false};
  void (*body_)(void*) = nullptr;
  void* arg_ = nullptr;
  char name_[16] = {};       ///< kernel thread name (15 characters + NUL)
  void* mapping_ = nullptr;  ///< guard page + stack
  std::size_t mapping_bytes_ = 0;
};

struct MemoryLockReport {
  bool locked = false;
  char message[160] = {};
};

/// mlockall(MCL_CURRENT | MCL_FUTURE). kStrict: a refusal is a failure;
/// kBestEffort: success with report.locked = false and the reason.
Status lock_process_memory(RtPolicy policy, MemoryLockReport& report);

/// CPUs online now (sysconf(_SC_NPROCESSORS_ONLN)); at least 1.
int online_cpu_count();

}  // namespace navbox::hal::linux_port
