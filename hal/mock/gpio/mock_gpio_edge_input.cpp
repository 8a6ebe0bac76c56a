// MockGpioEdgeInput: simulated GPIO line request (see mock_gpio_edge_input.hpp).
#include "hal/mock/gpio/mock_gpio_edge_input.hpp"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>

namespace navbox::mock {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

bool detects(EdgeDetection detection, hal::Edge edge) {
  switch (detection) {
    case EdgeDetection::kRising:
      return edge == hal::Edge::kRising;
    case EdgeDetection::kFalling:
      return edge == hal::Edge::kFalling;
    case EdgeDetection::kBoth:
      return true;
  }
  return false;
}

hal::Edge opposite(hal::Edge edge) {
  return edge == hal::Edge::kRising ? hal::Edge::kFalling : hal::Edge::kRising;
}

std::int64_t monotonic_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t{ts.tv_sec} * kNsPerS + ts.tv_nsec;
}

/// Waits while *word == expected, until the absolute CLOCK_MONOTONIC deadline
/// (deadline_ns < 0: forever). Returns at spurious wake-ups too.
void futex_wait_until(std::atomic<std::uint32_t>& word, std::uint32_t expected,
                      std::int64_t deadline_ns) {
  static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t));
  timespec abs{};
  timespec* timeout = nullptr;
  if (deadline_ns >= 0) {
    abs.tv_sec = static_cast<time_t>(deadline_ns / kNsPerS);
    abs.tv_nsec = static_cast<long>(deadline_ns % kNsPerS);
    timeout = &abs;
  }
  // FUTEX_WAIT_BITSET takes an absolute timeout on CLOCK_MONOTONIC.
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word),
          FUTEX_WAIT_BITSET | FUTEX_PRIVATE_FLAG, expected, timeout, nullptr,
          FUTEX_BITSET_MATCH_ANY);
}

void futex_wake_all(std::atomic<std::uint32_t>& word) {
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE | FUTEX_PRIVATE_FLAG,
          0x7fffffff, nullptr, nullptr, 0);
}

}  // namespace

MockGpioEdgeInput::MockGpioEdgeInput(std::span<const GpioLineConfig> lines, TimeMode mode,
                                     std::size_t event_buffer_size)
    : mode_(mode) {
  if (lines.empty() || lines.size() > kMaxLines) {
    config_error_ = "MockGpioEdgeInput: request 1..16 lines";
    return;
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (lines[j].line == lines[i].line) {
        config_error_ = "MockGpioEdgeInput: a line is requested twice";
        return;
      }
    }
    lines_[i].config = lines[i];
  }
  line_count_ = lines.size();
  buffer_size_ = event_buffer_size == 0 ? kDefaultEventsPerLine * line_count_ : event_buffer_size;
  if (buffer_size_ > kMaxEventBuffer) {
    config_error_ = "MockGpioEdgeInput: event buffer larger than 256 events";
    buffer_size_ = 0;
  }
}

MockGpioEdgeInput::LineState* MockGpioEdgeInput::find_line(std::uint32_t line) {
  for (std::size_t i = 0; i < line_count_; ++i) {
    if (lines_[i].config.line == line) return &lines_[i];
  }
  return nullptr;
}

bool MockGpioEdgeInput::push(const Record& record) {
  // The producer's view of the fill level can only overestimate it (the
  // consumer only removes), so the limit is never exceeded.
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  if (head - tail_.load(std::memory_order_acquire) >= buffer_size_) {
    ++counters_.events_dropped;
    return false;
  }
  slots_[head % kMaxEventBuffer] = record;
  head_.store(head + 1, std::memory_order_release);
  ++counters_.events_queued;
  wake_consumer();
  return true;
}

void MockGpioEdgeInput::wake_consumer() {
  futex_word_.fetch_add(1, std::memory_order_seq_cst);
  if (mode_ == TimeMode::kRealTime && waiters_.load(std::memory_order_seq_cst) != 0) {
    futex_wake_all(futex_word_);
  }
}

bool MockGpioEdgeInput::inject_edge(std::int64_t t_ns, std::uint32_t line, hal::Edge edge) {
  if (!valid()) return false;
  LineState* state = find_line(line);
  if (state == nullptr) {
    ++counters_.unrequested_lines;
    return false;
  }
  if (!detects(state->config.detection, edge)) {
    ++counters_.edges_not_detected;
    return false;
  }
  Record record;
  record.event.t_ns = t_ns;
  record.event.line = line;
  record.event.edge = edge;
  record.event.seqno = ++seqno_;                  // assigned at the "interrupt",
  record.event.line_seqno = ++state->line_seqno;  // before the FIFO
  return push(record);
}

bool MockGpioEdgeInput::inject_exposure(const hal::TriggerEvent& exposure,
                                        hal::Edge active_edge) {
  return inject_edge(exposure.t_ns, exposure.line, active_edge);
}

void MockGpioEdgeInput::inject_glitch(std::int64_t t_ns, std::uint32_t line, std::int64_t width_ns,
                                      hal::Edge first_edge) {
  inject_edge(t_ns, line, first_edge);
  inject_edge(t_ns + width_ns, line, opposite(first_edge));
}

bool MockGpioEdgeInput::inject_malformed_record() {
  if (!valid()) return false;
  Record record;
  record.malformed = true;
  return push(record);
}

bool MockGpioEdgeInput::try_pop(hal::EdgeEvent& event, hal::Status& status) {
  const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  if (tail == head_.load(std::memory_order_acquire)) return false;
  const Record record = slots_[tail % kMaxEventBuffer];
  tail_.store(tail + 1, std::memory_order_release);
  if (record.malformed) {
    status = hal::Status::failure(hal::Errc::kMalformed, "gpio line event: short read");
  } else {
    event = record.event;
    status = hal::Status::success();
  }
  return true;
}

hal::Status MockGpioEdgeInput::wait_edge(std::int64_t timeout_ns, hal::EdgeEvent& event) {
  if (!valid()) return hal::Status::failure(hal::Errc::kClosed, "gpio line request: invalid");
  hal::Status status;
  if (try_pop(event, status)) return status;
  if (mode_ == TimeMode::kVirtual || timeout_ns == 0) {
    return hal::Status::failure(hal::Errc::kTimeout, "gpio wait_edge");
  }
  const std::int64_t deadline_ns = timeout_ns < 0 ? -1 : monotonic_now_ns() + timeout_ns;
  for (;;) {
    const std::uint32_t seen = futex_word_.load(std::memory_order_seq_cst);
    waiters_.fetch_add(1, std::memory_order_seq_cst);
    // Re-check after announcing ourselves: an event pushed before the
    // announcement is seen here, one pushed after it wakes the futex.
    if (try_pop(event, status)) {
      waiters_.fetch_sub(1, std::memory_order_seq_cst);
      return status;
    }
    futex_wait_until(futex_word_, seen, deadline_ns);
    waiters_.fetch_sub(1, std::memory_order_seq_cst);
    if (try_pop(event, status)) return status;
    if (deadline_ns >= 0 && monotonic_now_ns() >= deadline_ns) {
      return hal::Status::failure(hal::Errc::kTimeout, "gpio wait_edge");
    }
  }
}

}  // namespace navbox::mock
