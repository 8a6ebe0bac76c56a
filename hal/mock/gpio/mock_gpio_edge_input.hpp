// Simulated GPIO character-device line request (uAPI v2) with edge
// detection: the simulation injects edges (camera exposures, glitches), the
// trigger thread reads them through hal::GpioEdgeInput, as it would read a
// real line request.
//
// Kernel-like behaviour:
//  * Only requested lines with their configured edge detection produce
//    events (an edge of the other polarity raises no interrupt).
//  * seqno counts events over the whole request, line_seqno per line, both
//    from 1, assigned when the edge happens (the "interrupt"), before the
//    event FIFO. A dropped event therefore leaves a gap in both.
//  * One bounded event FIFO for the request, by default 16 events per
//    requested line (the kernel's default event_buffer_size). When it is
//    full the newest event is dropped (the behaviour of kfifo_in in the
//    kernels this port targets; newer kernels drop the oldest instead: the
//    consumer sees a seqno gap either way, which is all a driver may rely on).
//
// Threads: one producer thread (the world) calls inject_*; one consumer
// thread (the trigger thread) calls wait_edge. The FIFO is a lock-free SPSC
// ring of fixed capacity, so the producer never blocks and never allocates.
//
// Time modes:
//  * kVirtual (lock-step): wait_edge never blocks; it returns an event if
//    one is queued, kTimeout otherwise.
//  * kRealTime: wait_edge blocks up to timeout_ns on CLOCK_MONOTONIC, on a
//    futex that the producer bumps after each event. This is where the real
//    driver would block in poll()/read() on the line fd, so it is "blocking
//    on its device"; the futex is not a lock (the producer never waits on it,
//    no thread can hold it), so there is no priority inversion. It exists
//    only in the mock: the Linux port blocks in the kernel.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/interfaces/gpio_edge_input.hpp"
#include "hal/mock/clock/time_mode.hpp"
#include "hal/interfaces/trigger_event.hpp"

namespace navbox::mock {

enum class EdgeDetection : std::uint8_t { kRising, kFalling, kBoth };

struct GpioLineConfig {
  std::uint32_t line = 0;  ///< line offset on the chip
  EdgeDetection detection = EdgeDetection::kRising;
};

/// One FIFO slot: an event, or a corrupt record the consumer reads as kMalformed.
struct GpioFifoRecord {
  hal::EdgeEvent event{};
  bool malformed = false;
};

struct MockGpioCounters {
  std::uint64_t events_queued = 0;       ///< events placed in the FIFO
  std::uint64_t events_dropped = 0;      ///< FIFO full: event lost (seqno gap)
  std::uint64_t edges_not_detected = 0;  ///< edge of a polarity the line does not detect
  std::uint64_t unrequested_lines = 0;   ///< inject on a line not in the request (refused)
};

class MockGpioEdgeInput final : public hal::GpioEdgeInput {
 public:
  static constexpr std::size_t kMaxLines = 16;
  static constexpr std::size_t kMaxEventBuffer = 256;
  static constexpr std::size_t kDefaultEventsPerLine = 16;

  /// lines: the request (1..kMaxLines distinct offsets). event_buffer_size:
  /// FIFO depth, 0 for the kernel default (16 per line), at most
  /// kMaxEventBuffer. Check valid() after construction (no exceptions).
  MockGpioEdgeInput(std::span<const GpioLineConfig> lines, TimeMode mode,
                    std::size_t event_buffer_size = 0);
  MockGpioEdgeInput(const MockGpioEdgeInput&) = delete;
  MockGpioEdgeInput& operator=(const MockGpioEdgeInput&) = delete;

  /// Why the request is unusable (nullptr: valid). wait_edge returns kClosed
  /// on an invalid request.
  [[nodiscard]] const char* configuration_error() const { return config_error_; }
  [[nodiscard]] bool valid() const { return config_error_ == nullptr; }
  [[nodiscard]] std::size_t event_buffer_size() const { return buffer_size_; }

  // --- producer side (the world thread) ---
  /// An edge on `line` at t_ns. False when no event was queued: line not
  /// requested, edge not detected, or FIFO full (dropped, seqno consumed).
  bool inject_edge(std::int64_t t_ns, std::uint32_t line, hal::Edge edge);
  /// A camera exposure from the simulated world: the trigger's active edge.
  bool inject_exposure(const hal::TriggerEvent& exposure,
                       hal::Edge active_edge = hal::Edge::kRising);
  /// A spurious pulse of width_ns starting at t_ns: the active edge then the
  /// opposite one (each queued only if the line detects it).
  void inject_glitch(std::int64_t t_ns, std::uint32_t line, std::int64_t width_ns,
                     hal::Edge first_edge = hal::Edge::kRising);
  /// A corrupt record (as if read() returned a short read): the consumer gets
  /// kMalformed at this point of the stream. False if the FIFO is full.
  bool inject_malformed_record();

  // --- consumer side (the trigger thread) ---
  hal::Status wait_edge(std::int64_t timeout_ns, hal::EdgeEvent& event) override;

  /// Producer-side counters (read them from the producer thread or when idle).
  [[nodiscard]] const MockGpioCounters& counters() const { return counters_; }

 private:
  using Record = GpioFifoRecord;
  struct LineState {
    GpioLineConfig config;
    std::uint32_t line_seqno = 0;
  };

  LineState* find_line(std::uint32_t line);
  bool push(const Record& record);
  bool try_pop(hal::EdgeEvent& event, hal::Status& status);
  void wake_consumer();

  const char* config_error_ = nullptr;
  TimeMode mode_;
  std::size_t buffer_size_ = 0;
  std::array<LineState, kMaxLines> lines_{};
  std::size_t line_count_ = 0;
  std::uint32_t seqno_ = 0;
  MockGpioCounters counters_{};
  // Lock-free SPSC FIFO: head_ written by the producer only, tail_ by the
  // consumer only; a slot is published by the release store of head_.
  std::array<Record, kMaxEventBuffer> slots_{};
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
  std::atomic<std::uint32_t> futex_word_{0};  ///< bumped after every push
  std::atomic<std::uint32_t> waiters_{0};     ///< consumer sleeping in futex_wait
};

}  // namespace navbox::mock
