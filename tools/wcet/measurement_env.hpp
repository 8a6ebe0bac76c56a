// The machine side of a WCET measurement: CPU pinning, SCHED_FIFO (held only
// around each timed section so that a long report does not starve the other
// processes of a shared machine), locked memory, the last-level cache size
// and the buffer that flushes it, and user-space instruction counting with
// perf_event_open (PERF_COUNT_HW_INSTRUCTIONS, kernel and hypervisor excluded).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace navbox::wcet {

/// What the process could get from the operating system (best effort).
struct SchedulingReport {
  int cpu = -1;       ///< CPU the process is pinned to, -1: pinning refused
  bool fifo = false;  ///< SCHED_FIFO was granted for the timed sections
  int fifo_priority = 0;
  bool memory_locked = false;  ///< mlockall(MCL_CURRENT | MCL_FUTURE) succeeded
  std::string notes;           ///< why something was refused
};

/// Pins the calling thread to `cpu` (or the last allowed CPU when cpu < 0),
/// probes SCHED_FIFO at `priority` and locks memory.
SchedulingReport prepare_scheduling(int cpu, int priority, bool want_fifo);

/// Enters SCHED_FIFO for one timed section (if it was granted) and leaves it
/// again; cheap enough (one system call each) to stay outside the timing.
class FifoSection {
 public:
  FifoSection(const SchedulingReport& s);
  ~FifoSection();
  FifoSection(const FifoSection&) = delete;
  FifoSection& operator=(const FifoSection&) = delete;

 private:
  bool active_ = false;
};

/// Size of the last-level cache and where the number came from.
struct LlcInfo {
  std::size_t bytes = 0;
  std::string source;
};

/// sysfs (/sys/devices/system/cpu/cpu0/cache/index*/{level,size}), then
/// sysconf(_SC_LEVEL3_CACHE_SIZE / _SC_LEVEL2_CACHE_SIZE), then 32 MiB assumed.
LlcInfo detect_llc();

/// A buffer of at least twice the last-level cache; flush() writes every
/// cache line of it, which evicts the filter's data and code from all levels.
class CacheFlusher {
 public:
  explicit CacheFlusher(std::size_t bytes);
  void flush();
  [[nodiscard]] std::size_t bytes() const { return bytes_; }

 private:
  std::size_t bytes_;
  std::unique_ptr<unsigned char[]> buffer_;
  unsigned char round_ = 0;
};

/// User-space retired instructions of the calling thread.
class InstructionCounter {
 public:
  InstructionCounter();
  ~InstructionCounter();
  InstructionCounter(const InstructionCounter&) = delete;
  InstructionCounter& operator=(const InstructionCounter&) = delete;

  [[nodiscard]] bool available() const { return fd_ >= 0; }
  /// Why the counter is not available (errno text of perf_event_open).
  [[nodiscard]] const std::string& why_unavailable() const { return why_; }
  void start();
  /// Instructions since start(); 0 if unavailable.
  std::uint64_t stop();

 private:
  int fd_ = -1;
  std::string why_;
};

}  // namespace navbox::wcet
