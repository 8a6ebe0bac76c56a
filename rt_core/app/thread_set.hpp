// The RT process' threads: each started with its board attributes (SCHED_FIFO
// priority, CPU, stack) through hal/linux's PosixRtThread; stop() raises the
// channels' stop flag and joins them in reverse order of their start.
#pragma once

#include <memory>
#include <vector>

#include "hal/interfaces/rt_thread.hpp"
#include "hal/interfaces/status.hpp"
#include "hal/linux/posix_rt_thread.hpp"
#include "rt_core/app/rt_channels.hpp"

namespace navbox::app {

/// Prints "navbox-rt: <what>: <status>" and the hint; returns 1 (the exit status).
int start_failure(const char* what, const hal::Status& s, const char* hint = nullptr);

class ThreadSet {
 public:
  explicit ThreadSet(RtChannels& channels) : channels_(channels) {}
  ~ThreadSet() { stop(); }
  ThreadSet(const ThreadSet&) = delete;
  ThreadSet& operator=(const ThreadSet&) = delete;

  /// Starts body(arg) with attrs; false (and a message) if it could not be.
  bool start(const hal::RtThreadAttributes& attrs, hal::RtPolicy policy, void (*body)(void*), void* arg);
  void stop();
  /// A thread asked for SCHED_FIFO or a CPU runs without it (--best-effort).
  [[nodiscard]] bool downgraded() const { return downgraded_; }

 private:
  RtChannels& channels_;
  std::vector<std::unique_ptr<hal::linux_port::PosixRtThread>> threads_;
  bool downgraded_ = false;
};

}  // namespace navbox::app
