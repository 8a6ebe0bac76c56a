// A simulated classic-CAN segment with several endpoints; each endpoint is a
// hal::CanBus, so a real driver and a simulated device (the autopilot) talk
// over it frame by frame.
//
// Like SocketCAN: a frame sent by one endpoint reaches every other connected
// endpoint (not the sender: CAN_RAW_RECV_OWN_MSGS is off by default) whose
// acceptance filters accept it ((id & mask) == (filter.id & mask), same
// identifier kind; a frame matching several filters is delivered once; an
// empty filter list accepts all, as the hal::CanBus contract says). Each
// endpoint has a bounded RX queue (the socket buffer); a frame that finds it
// full is dropped and counted in rx_overflows.
//
// Fault injection per endpoint: error frames (raise the receive error
// counter: warning at 96, error-passive at 128), error-passive, bus-off (send
// refused with kBusOff, nothing received, recover() restarts it unless the
// fault is persistent), lost frames (the next n frames addressed to it
// vanish), disconnect (link loss: its frames reach nobody — no ACK, so its
// transmit error counter climbs to error-passive — and it receives nothing).
//
// Threads: any endpoint may be used from its own thread. The segment is
// guarded by one mutex and each endpoint has a condition variable for
// blocking receives (TimeMode::kRealTime). A lock is acceptable here because
// this is the mock: it stands in for the kernel's socket queues, which have
// their own locks, and the critical sections are a few frame copies. In
// TimeMode::kVirtual receive never blocks.
#pragma once

#include <array>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <span>

#include "hal/interfaces/can_bus.hpp"
#include "hal/mock/clock/time_mode.hpp"
#include "hal/common/fixed_ring.hpp"

namespace navbox::mock {

struct MockCanBusOptions {
  TimeMode mode = TimeMode::kVirtual;
  std::size_t rx_queue_depth = 64;  ///< frames per endpoint, 1..kMaxRxQueue
};

struct MockCanEndpointCounters {
  std::uint64_t sent = 0;            ///< frames put on the bus
  std::uint64_t received = 0;        ///< frames handed to receive()
  std::uint64_t filtered_out = 0;    ///< frames its filters refused
  std::uint64_t lost_injected = 0;   ///< frames removed by lose_next_frames()
  std::uint64_t unacknowledged = 0;  ///< frames sent while disconnected
};

class MockCanBus;

/// One node on the segment.
class MockCanEndpoint final : public hal::CanBus {
 public:
  hal::Status set_filters(std::span<const hal::CanFilter> filters) override;
  hal::Status send(const hal::CanFrame& frame, std::int64_t timeout_ns) override;
  hal::Status receive(hal::CanFrame& frame, std::int64_t timeout_ns) override;
  [[nodiscard]] hal::CanStatus status() const override;
  hal::Status recover() override;

 private:
  friend class MockCanBus;
  [[nodiscard]] bool accepts(const hal::CanFrame& frame) const;
  void update_state();  ///< error state from the error counters (lock held)

  MockCanBus* bus_ = nullptr;
  std::array<hal::CanFilter, kMaxFilters> filters_{};
  std::size_t filter_count_ = 0;
  FixedRing<hal::CanFrame, 256> rx_;
  std::condition_variable rx_ready_;
  hal::CanStatus status_{};
  int tx_errors_ = 0;  ///< fault-confinement counters (TEC/REC), unclamped
  int rx_errors_ = 0;
  bool connected_ = true;
  bool persistent_bus_off_ = false;
  std::uint32_t lose_next_ = 0;
  MockCanEndpointCounters counters_{};
};

class MockCanBus {
 public:
  static constexpr std::size_t kMaxEndpoints = 8;
  static constexpr std::size_t kMaxRxQueue = 256;

  /// endpoints: 2..kMaxEndpoints. Check configuration_error() (nullptr when
  /// valid); on an invalid segment every call of an endpoint fails kClosed.
  MockCanBus(std::size_t endpoints, const MockCanBusOptions& options = {});
  MockCanBus(const MockCanBus&) = delete;
  MockCanBus& operator=(const MockCanBus&) = delete;

  [[nodiscard]] const char* configuration_error() const { return config_error_; }
  [[nodiscard]] std::size_t endpoint_count() const { return endpoint_count_; }
  /// Endpoint i (i < endpoint_count()).
  MockCanEndpoint& endpoint(std::size_t i) { return endpoints_[i]; }

  // --- fault injection (any thread) ---
  /// n error frames seen by endpoint i (receive error counter +8 each).
  void inject_error_frames(std::size_t i, std::uint32_t n);
  /// Drives endpoint i error-passive (true) or back to error-active (false).
  void set_error_passive(std::size_t i, bool passive);
  /// Drives endpoint i bus-off; persistent: recover() fails until cleared.
  void force_bus_off(std::size_t i, bool persistent = false);
  void clear_persistent_bus_off(std::size_t i);
  /// The next n frames that endpoint i would receive vanish.
  void lose_next_frames(std::size_t i, std::uint32_t n);
  /// Disconnects (false) or reconnects (true) endpoint i.
  void set_connected(std::size_t i, bool connected);

  [[nodiscard]] MockCanEndpointCounters counters(std::size_t i) const;

 private:
  friend class MockCanEndpoint;
  hal::Status deliver(MockCanEndpoint& from, const hal::CanFrame& frame);

  const char* config_error_ = nullptr;
  MockCanBusOptions options_;
  std::size_t endpoint_count_ = 0;
  mutable std::mutex mutex_;
  std::array<MockCanEndpoint, kMaxEndpoints> endpoints_{};
};

}  // namespace navbox::mock
