// Fixed-capacity FIFO of measurements waiting for their release time (the
// end of the sensor's processing delay). Releases are in insertion order, so
// a sensor with a constant delay releases in time order. When full, the
// oldest entry is dropped and counted. No allocation.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

namespace navbox::sim {

template <typename T, std::size_t N>
class ReleaseQueue {
 public:
  void push(std::int64_t release_ns, const T& value) {
    if (size_ == N) {
      head_ = (head_ + 1) % N;
      --size_;
      ++dropped_;
    }
    Entry& e = entries_[(head_ + size_) % N];
    e.release_ns = release_ns;
    e.value = value;
    ++size_;
  }

  /// The oldest entry if its release time is ≤ t_ns.
  std::optional<T> pop_ready(std::int64_t t_ns) {
    if (size_ == 0 || entries_[head_].release_ns > t_ns) return std::nullopt;
    std::optional<T> out(entries_[head_].value);
    head_ = (head_ + 1) % N;
    --size_;
    return out;
  }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::uint64_t dropped() const { return dropped_; }
  /// Release time of the oldest entry (queue must not be empty).
  std::int64_t next_release_ns() const { return entries_[head_].release_ns; }

 private:
  struct Entry {
    std::int64_t release_ns = 0;
    T value{};
  };
  std::array<Entry, N> entries_{};
  std::size_t head_ = 0, size_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace navbox::sim
