// MockCanBus: simulated CAN segment (see mock_can_bus.hpp).
#include "hal/mock/can/mock_can_bus.hpp"

#include <algorithm>
#include <chrono>

namespace navbox::mock {
namespace {

constexpr int kErrorWarning = 96;
constexpr int kErrorPassive = 128;
constexpr int kBusOff = 256;

hal::Status closed() {
  return hal::Status::failure(hal::Errc::kClosed, "mock CAN: invalid segment");
}

bool valid_frame(const hal::CanFrame& frame) {
  if (frame.dlc > 8) return false;
  return frame.extended ? frame.id <= 0x1FFF'FFFFU : frame.id <= 0x7FFU;
}

}  // namespace

MockCanBus::MockCanBus(std::size_t endpoints, const MockCanBusOptions& options)
    : options_(options) {
  if (endpoints < 2 || endpoints > kMaxEndpoints) {
    config_error_ = "mock CAN: a segment has 2..8 endpoints";
    return;
  }
  if (options.rx_queue_depth == 0 || options.rx_queue_depth > kMaxRxQueue) {
    config_error_ = "mock CAN: rx_queue_depth must be 1..256 frames";
    return;
  }
  endpoint_count_ = endpoints;
  for (std::size_t i = 0; i < endpoints; ++i) endpoints_[i].bus_ = this;
}

// ---------------------------------------------------------------- endpoint

void MockCanEndpoint::update_state() {
  const hal::CanState before = status_.state;
  if (tx_errors_ >= kBusOff) {
    status_.state = hal::CanState::kBusOff;
  } else if (tx_errors_ >= kErrorPassive || rx_errors_ >= kErrorPassive) {
    status_.state = hal::CanState::kErrorPassive;
  } else if (tx_errors_ >= kErrorWarning || rx_errors_ >= kErrorWarning) {
    status_.state = hal::CanState::kErrorWarning;
  } else {
    status_.state = hal::CanState::kErrorActive;
  }
  if (status_.state == hal::CanState::kBusOff && before != hal::CanState::kBusOff) {
    ++status_.bus_off_count;
  }
  status_.tx_error_counter = static_cast<std::uint8_t>(std::min(tx_errors_, 255));
  status_.rx_error_counter = static_cast<std::uint8_t>(std::min(rx_errors_, 255));
}

bool MockCanEndpoint::accepts(const hal::CanFrame& frame) const {
  if (filter_count_ == 0) return true;
  for (std::size_t i = 0; i < filter_count_; ++i) {
    const hal::CanFilter& f = filters_[i];
    if (f.extended == frame.extended && (frame.id & f.mask) == (f.id & f.mask)) return true;
  }
  return false;
}

hal::Status MockCanEndpoint::set_filters(std::span<const hal::CanFilter> filters) {
  if (bus_ == nullptr) return closed();
  if (filters.size() > kMaxFilters) {
    return hal::Status::failure(hal::Errc::kInvalidArgument, "mock CAN: more than 16 filters");
  }
  std::lock_guard lock(bus_->mutex_);
  std::copy(filters.begin(), filters.end(), filters_.begin());
  filter_count_ = filters.size();
  return hal::Status::success();
}

hal::Status MockCanEndpoint::send(const hal::CanFrame& frame, std::int64_t /*timeout_ns*/) {
  if (bus_ == nullptr) return closed();
  if (!valid_frame(frame)) {
    return hal::Status::failure(hal::Errc::kInvalidArgument, "mock CAN send: bad id or dlc");
  }
  return bus_->deliver(*this, frame);
}

hal::Status MockCanEndpoint::receive(hal::CanFrame& frame, std::int64_t timeout_ns) {
  if (bus_ == nullptr) return closed();
  std::unique_lock lock(bus_->mutex_);
  if (rx_.empty() && bus_->options_.mode == TimeMode::kRealTime && timeout_ns != 0) {
    if (timeout_ns < 0) {
      rx_ready_.wait(lock, [this] { return !rx_.empty(); });
    } else {
      rx_ready_.wait_for(lock, std::chrono::nanoseconds(timeout_ns),
                         [this] { return !rx_.empty(); });
    }
  }
  if (rx_.empty()) return hal::Status::failure(hal::Errc::kTimeout, "mock CAN receive");
  frame = rx_.front();
  rx_.pop();
  ++counters_.received;
  if (rx_errors_ > 0) {  // fault confinement: a good reception lowers REC
    --rx_errors_;
    update_state();
  }
  return hal::Status::success();
}

hal::CanStatus MockCanEndpoint::status() const {
  if (bus_ == nullptr) return status_;
  std::lock_guard lock(bus_->mutex_);
  return status_;
}

hal::Status MockCanEndpoint::recover() {
  if (bus_ == nullptr) return closed();
  std::lock_guard lock(bus_->mutex_);
  if (status_.state != hal::CanState::kBusOff) return hal::Status::success();
  if (persistent_bus_off_) {
    return hal::Status::failure(hal::Errc::kBusOff, "mock CAN recover: fault persists");
  }
  tx_errors_ = 0;
  rx_errors_ = 0;
  update_state();
  return hal::Status::success();
}

// ---------------------------------------------------------------- segment

hal::Status MockCanBus::deliver(MockCanEndpoint& from, const hal::CanFrame& frame) {
  std::lock_guard lock(mutex_);
  if (from.status_.state == hal::CanState::kBusOff) {
    return hal::Status::failure(hal::Errc::kBusOff, "mock CAN send: bus-off");
  }
  if (!from.connected_) {
    // Nobody acknowledges: TEC +8 per frame, but an ACK error alone never
    // takes a node beyond error-passive (ISO 11898-1 exception).
    ++from.counters_.unacknowledged;
    from.tx_errors_ = std::min(from.tx_errors_ + 8, kErrorPassive);
    from.update_state();
    return hal::Status::success();
  }
  ++from.counters_.sent;
  if (from.tx_errors_ > 0) {
    --from.tx_errors_;
    from.update_state();
  }
  for (std::size_t i = 0; i < endpoint_count_; ++i) {
    MockCanEndpoint& to = endpoints_[i];
    if (&to == &from || !to.connected_ || to.status_.state == hal::CanState::kBusOff) continue;
    if (!to.accepts(frame)) {
      ++to.counters_.filtered_out;
      continue;
    }
    if (to.lose_next_ > 0) {
      --to.lose_next_;
      ++to.counters_.lost_injected;
      continue;
    }
    if (to.rx_.size() >= options_.rx_queue_depth) {
      ++to.status_.rx_overflows;
      continue;
    }
    to.rx_.push(frame);
    to.rx_ready_.notify_one();
  }
  return hal::Status::success();
}

void MockCanBus::inject_error_frames(std::size_t i, std::uint32_t n) {
  if (i >= endpoint_count_) return;
  std::lock_guard lock(mutex_);
  MockCanEndpoint& ep = endpoints_[i];
  ep.status_.error_frames += n;
  ep.rx_errors_ =
      std::min<int>(ep.rx_errors_ + 8 * static_cast<int>(std::min<std::uint32_t>(n, 64)), 255);
  ep.update_state();
}

void MockCanBus::set_error_passive(std::size_t i, bool passive) {
  if (i >= endpoint_count_) return;
  std::lock_guard lock(mutex_);
  MockCanEndpoint& ep = endpoints_[i];
  if (ep.status_.state == hal::CanState::kBusOff) return;
  ep.tx_errors_ = passive ? kErrorPassive : 0;
  ep.rx_errors_ = passive ? ep.rx_errors_ : 0;
  ep.update_state();
}

void MockCanBus::force_bus_off(std::size_t i, bool persistent) {
  if (i >= endpoint_count_) return;
  std::lock_guard lock(mutex_);
  MockCanEndpoint& ep = endpoints_[i];
  ep.tx_errors_ = kBusOff;
  ep.persistent_bus_off_ = persistent;
  ep.rx_.clear();  // a restarted controller starts with empty buffers
  ep.update_state();
}

void MockCanBus::clear_persistent_bus_off(std::size_t i) {
  if (i >= endpoint_count_) return;
  std::lock_guard lock(mutex_);
  endpoints_[i].persistent_bus_off_ = false;
}

void MockCanBus::lose_next_frames(std::size_t i, std::uint32_t n) {
  if (i >= endpoint_count_) return;
  std::lock_guard lock(mutex_);
  endpoints_[i].lose_next_ += n;
}

void MockCanBus::set_connected(std::size_t i, bool connected) {
  if (i >= endpoint_count_) return;
  std::lock_guard lock(mutex_);
  endpoints_[i].connected_ = connected;
}

MockCanEndpointCounters MockCanBus::counters(std::size_t i) const {
  if (i >= endpoint_count_) return {};
  std::lock_guard lock(mutex_);
  return endpoints_[i].counters_;
}

}  // namespace navbox::mock
